#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Timing of the issue-13 validation target: 51 amplitudes of the 20-sphere Fig. 5 column, 200 taps
# each, on 2 threads (docs/performance.md, "tapdyn validate"). Usage: scripts/bench-validate.sh [BUILD_DIR]
# Prints wall time and the DEM's particle-steps per second (particle-steps / wall).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
exe=$build/tools/tapdyn
[ -x "$exe" ] || { echo "bench-validate: no $exe (build the tapdyn target first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
start=$(date +%s.%N)
"$exe" validate --case "$root/data/cases/fig5.toml" --param amplitude=0.1:0.6:51 --taps 200 --transient 50 \
  --threads 2 -o "$out/v" 2> "$out/err" > "$out/table"
end=$(date +%s.%N)
wall=$(echo "$end - $start" | bc -l)
ps=$(sed -n 's/.* DEM runs, \([0-9]*\) particle-steps.*/\1/p' "$out/err")
runs=$(sed -n 's/.*: \([0-9]*\) DEM runs.*/\1/p' "$out/err")
echo "host: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "wall: $wall s; DEM runs: $runs; particle-steps: $ps; particle-steps/s (wall): $(echo "$ps / $wall" | bc -l)"
cat "$out/table"
