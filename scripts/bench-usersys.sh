#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# User systems benchmark (issue 17), figures in docs/performance.md ("User systems"): the same
# tapdyn runs with a built-in system and with its equation file from data/systems/, compiled
# and interpreted, interleaved in one job, BENCH_REPEAT times each (default 5); median and
# minimum wall time of the whole process. Also the first-use compile time (an empty cache)
# against a cached second run.
#
#   1. poincare: Lorenz (10, 28, 8/3) z = 27, BENCH_CROSSINGS crossings (default 20000).
#   2. sweep: Hénon a = 1:1.4:BENCH_POINTS (default 2000), transient 1000, record 200, with λ1.
#
# Usage: scripts/bench-usersys.sh [TAPDYN]   (default build/release/tools/tapdyn, else build/ci/tools/tapdyn)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
exe="${1:-}"
if [ -z "$exe" ]; then
  for c in build/release/tools/tapdyn build/ci/tools/tapdyn; do
    if [ -x "$c" ]; then exe="$c"; break; fi
  done
fi
[ -x "$exe" ] || { echo "bench-usersys: no tapdyn binary (build the release preset)" >&2; exit 2; }
# An older tapdyn has no --system-file (scripts/bench/usersys_bench.cpp measures the loops in-process).
"$exe" orbit --help 2>/dev/null | grep -q -- --system-file ||
  { echo "bench-usersys: this tapdyn has no --system-file (use build/bench/scripts/bench/usersys_bench)" >&2; exit 2; }
[ "${BASH_VERSINFO[0]}" -ge 5 ] || { echo "bench-usersys: needs bash >= 5 (EPOCHREALTIME)" >&2; exit 2; }
repeat="${BENCH_REPEAT:-5}"
crossings="${BENCH_CROSSINGS:-20000}"
points="${BENCH_POINTS:-2000}"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/tapdyn-bench-usersys.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
export TAPDYN_CACHE_DIR="$tmp/cache"

echo "# machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); $(date -u '+%F %H:%M UTC')"
echo "# load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# binary: $exe ($("$exe" --version))"

# time_one LABEL CMD...: wall seconds of one run, appended to $tmp/LABEL.
time_one() {
  local label=$1
  shift
  local t0=$EPOCHREALTIME
  "$@" >/dev/null 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
  local t1=$EPOCHREALTIME
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f\n", b - a }' >>"$tmp/$label"
}
stats() {  # median and minimum of the file's numbers
  sort -g "$tmp/$1" | awk '{ v[NR] = $1 } END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.4f %.4f", m, v[1] }'
}

# First use: compile into the empty cache, then the cached run.
for f in lorenz henon; do
  "$exe" systems --system-file "data/systems/$f.toml" >/dev/null 2>"$tmp/first_$f"
  "$exe" systems --system-file "data/systems/$f.toml" >/dev/null 2>"$tmp/second_$f"
  echo "first use $f: $(grep -o 'compiled[^(]*' "$tmp/first_$f" | head -1)| second: $(grep -o 'compiled (cached' "$tmp/second_$f" | head -1))"
done

poincare=(poincare --plane z=27 --crossings "$crossings" --ic 1,1,1 -o "$tmp/p.dat")
sweep=(sweep --param "a=1:1.4:$points" --ic 0.1,0.1 --transient 1000 --record 200 --lyapunov --threads 1 -o "$tmp/s.dat")
for ((r = 0; r < repeat; r++)); do
  time_one p_builtin "$exe" "${poincare[@]}" --system lorenz
  time_one p_compiled "$exe" "${poincare[@]}" --system-file data/systems/lorenz.toml
  time_one p_interp env TAPDYN_USERSYS_BACKEND=interpreted "$exe" "${poincare[@]}" --system-file data/systems/lorenz.toml
  time_one s_builtin "$exe" "${sweep[@]}" --system henon
  time_one s_compiled "$exe" "${sweep[@]}" --system-file data/systems/henon.toml
  time_one s_interp env TAPDYN_USERSYS_BACKEND=interpreted "$exe" "${sweep[@]}" --system-file data/systems/henon.toml
done
echo "# run                          median_s  min_s   ratio_to_builtin(median)"
for g in p s; do
  base=$(stats "${g}_builtin" | cut -d' ' -f1)
  for v in builtin compiled interp; do
    read -r med mn <<<"$(stats "${g}_$v")"
    name=$([ "$g" = p ] && echo "poincare lorenz ($crossings)" || echo "sweep henon ($points)")
    printf "%-22s %-9s %8s %7s  %.3f\n" "$name" "$v" "$med" "$mn" "$(awk -v a="$med" -v b="$base" 'BEGIN { print a / b }')"
  done
done
