#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Times `tapdyn continue` on the issue's two jobs (median of 5 runs, Release build):
#   1. the logistic period-doubling cascade followed to period 256;
#   2. the Henon fixed-point branch over its whole range, a in [-0.5, 1.4], both directions.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh >/dev/null
bash scripts/build.sh release >/dev/null
tapdyn=build/release/tools/tapdyn
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
export LC_ALL=C  # EPOCHREALTIME uses the locale's decimal point
if [ -z "${EPOCHREALTIME:-}" ]; then
  echo "bench-continuation: needs bash >= 5 (EPOCHREALTIME)" >&2
  exit 2
fi
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
time_it() {
  for _ in 1 2 3 4 5; do
    local t0 t1
    t0=$EPOCHREALTIME  # bash >= 5; $(date) would add a fork+exec (~6 ms here) to each reading
    "$@" >/dev/null 2>"$tmp/err" || true
    t1=$EPOCHREALTIME
    printf "%.4f\n" "$(echo "$t1 - $t0" | bc -l)"
  done | median
}
cascade=(continue --system logistic --param r=2.8:3.56995 --ic 0.6 --max-period 256 -o "$tmp/c.dat")
henon=(continue --system henon --param a=-0.5:1.4 --start 0.2 --ic 0.9,0.27 --direction both -o "$tmp/h.dat")
echo "logistic cascade to period 256: $(time_it "$tapdyn" "${cascade[@]}") s (median of 5)"
"$tapdyn" "${cascade[@]}" 2>&1 | grep -E "flip [0-9]+ " || true
echo "Henon fixed-point branch, whole range: $(time_it "$tapdyn" "${henon[@]}") s (median of 5)"
"$tapdyn" "${henon[@]}" 2>&1 | grep -E "^  (LP|PD)" || true
