#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Wall time and particle-steps/s of a DEM column sweep (issue 13): the 20-sphere Fig. 5 column,
# COUNT amplitudes from 0.1 to 0.6 cm, TAPS taps each, on THREADS threads.
# Usage: scripts/bench-dem-sweep.sh [COUNT=51] [TAPS=200] [THREADS=2] [TAPDYN=build/release/tools/tapdyn]
set -euo pipefail
count=${1:-51}
taps=${2:-200}
threads=${3:-2}
exe=${4:-build/release/tools/tapdyn}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
t0=$EPOCHREALTIME
"$exe" sweep --system dem-column --case data/cases/fig5.toml --param "amplitude=0.1:0.6:$count" \
  --taps "$taps" --transient $((taps / 4)) --threads "$threads" -o "$out/d.dat" 2> "$out/log"
t1=$EPOCHREALTIME
wall=$(echo "$t1 - $t0" | bc -l)
psteps=$(grep -o '[0-9]* particle-steps' "$out/log" | cut -d' ' -f1)
echo "values $count, taps $taps, threads $threads: wall ${wall} s, particle-steps $psteps," \
  "$(echo "$psteps / $wall" | bc -l | xargs printf '%.3g') particle-steps/s"
