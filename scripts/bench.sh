#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sweep benchmark: times, in one run, `tapdyn sweep` of the com-map on one thread, the same
# loop written by hand (scripts/bench/com_map_baseline.cpp) and `tapdyn sweep` on two
# threads; prints the medians and minima, the ratio tapdyn/baseline (target <= 1.3) and the
# 1 -> 2 thread speed-up (target >= 1.8), and checks that tapdyn's data rows are
# byte-identical to the baseline's. As a ceiling for the speed-up it also times two copies
# of the baseline run at once (nothing shared but the machine): their throughput gain
# 2·T(one)/T(two at once) is what the two cores give to two independent jobs.
# Figures and discussion: docs/performance.md.
#
# Usage: scripts/bench.sh            (from any directory)
# Environment: BENCH_REPEAT (runs of each program, default 7, at least 5),
#              BENCH_COUNT, BENCH_TRANSIENT, BENCH_RECORD (default 2000, 5000, 100),
#              BENCH_SKIP_BUILD=1 to reuse an existing build/bench.
# Exit status: 0 when the rows agree (the targets are reported, not enforced), 1 otherwise.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

repeat="${BENCH_REPEAT:-7}"
count="${BENCH_COUNT:-2000}"
transient="${BENCH_TRANSIENT:-5000}"
record="${BENCH_RECORD:-100}"
from=0
to=60
if [ "$repeat" -lt 5 ]; then
  echo "bench: BENCH_REPEAT = $repeat; must be >= 5" >&2
  exit 2
fi

if [ "${BENCH_SKIP_BUILD:-0}" != 1 ]; then
  bash scripts/setup-deps.sh
  bash scripts/build.sh bench
fi
tapdyn="$root/build/bench/tools/tapdyn"
baseline="$root/build/bench/scripts/bench/com_map_baseline"
for exe in "$tapdyn" "$baseline"; do
  [ -x "$exe" ] || { echo "bench: $exe is missing; build the bench preset" >&2; exit 2; }
done

tmp="$(mktemp -d "${TMPDIR:-/tmp}/tapdyn-bench.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

sweep_args=(sweep --system com-map --param "gamma=$from:$to:$count" --transient "$transient" --record "$record")

# Wall time of one command in seconds (stdout and stderr go to files in $tmp), read from bash's
# $EPOCHREALTIME: `$(date +%s.%N)` forks and execs a process for each reading, which added ~6 ms
# to every measurement on the test VM (/bin/true: 9.2-10.1 ms by date, 3.2-3.7 ms by
# EPOCHREALTIME) and so biased the ratio towards 1 and the speed-up downwards.
export LC_ALL=C  # EPOCHREALTIME uses the locale's decimal point
if [ -z "${EPOCHREALTIME:-}" ]; then
  echo "bench: needs bash >= 5 (EPOCHREALTIME)" >&2
  exit 2
fi
wall() {
  local t0 t1
  t0=$EPOCHREALTIME
  "$@" >"$tmp/last.out" 2>"$tmp/last.err" || { cat "$tmp/last.err" >&2; echo "bench: '$*' failed" >&2; exit 1; }
  t1=$EPOCHREALTIME
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f\n", b - a }'
}

# Two copies of the baseline at once.
baseline_twice() {
  "$baseline" "$from" "$to" "$count" "$transient" "$record" "$tmp/copy1.txt" &
  local pid=$!
  "$baseline" "$from" "$to" "$count" "$transient" "$record" "$tmp/copy2.txt"
  wait "$pid"
}

# "min median" of the numbers in a file, one a line.
stats() {
  sort -g "$1" | awk '{ v[NR] = $1 } END {
    m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
    printf "%.4f %.4f\n", v[1], m }'
}

echo "bench: com-map, gamma = $from:$to:$count, $transient transient + $record recorded iterations, $repeat runs each"
cxx="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' build/bench/CMakeCache.txt)"
echo "bench: machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//');" \
  "compiler: $("${cxx:-c++}" --version | head -n 1)"
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "bench: load average before: $load_before"
if awk -v l="${load_before%% *}" -v n="$(nproc)" 'BEGIN { exit !(l > 0.25 * n) }'; then
  echo "bench: warning: the machine is busy; the thread speed-up in particular will be noisy"
fi

# One warm-up of each (page cache, CPU frequency), then the runs interleaved so that a
# change in the machine's load affects the four measurements alike.
"$tapdyn" "${sweep_args[@]}" --threads 1 -o "$tmp/tapdyn1.txt" 2>/dev/null
"$baseline" "$from" "$to" "$count" "$transient" "$record" "$tmp/baseline.txt" 2>/dev/null
: >"$tmp/t1" ; : >"$tmp/b" ; : >"$tmp/t2" ; : >"$tmp/b2"
for ((i = 1; i <= repeat; ++i)); do
  wall "$tapdyn" "${sweep_args[@]}" --threads 1 -o "$tmp/tapdyn1.txt" >>"$tmp/t1"
  wall "$baseline" "$from" "$to" "$count" "$transient" "$record" "$tmp/baseline.txt" >>"$tmp/b"
  wall "$tapdyn" "${sweep_args[@]}" --threads 2 -o "$tmp/tapdyn2.txt" >>"$tmp/t2"
  wall baseline_twice >>"$tmp/b2"
done
echo "bench: load average after: $(cut -d' ' -f1-3 /proc/loadavg)"

read -r t1_min t1_med < <(stats "$tmp/t1")
read -r b_min b_med < <(stats "$tmp/b")
read -r t2_min t2_med < <(stats "$tmp/t2")
read -r b2_min b2_med < <(stats "$tmp/b2")
printf '%-28s %10s %10s\n' "wall time (s)" min median
printf '%-28s %10s %10s\n' "tapdyn sweep --threads 1" "$t1_min" "$t1_med"
printf '%-28s %10s %10s\n' "com_map_baseline" "$b_min" "$b_med"
printf '%-28s %10s %10s\n' "tapdyn sweep --threads 2" "$t2_min" "$t2_med"
printf '%-28s %10s %10s\n' "2 baselines at once" "$b2_min" "$b2_med"
awk -v t="$t1_med" -v b="$b_med" -v tm="$t1_min" -v bm="$b_min" \
  'BEGIN { printf "ratio tapdyn/baseline (1 thread): %.3f median, %.3f min  (target <= 1.3: %s)\n",
           t / b, tm / bm, (t / b <= 1.3) ? "met" : "NOT met" }'
awk -v t1="$t1_med" -v t2="$t2_med" -v m1="$t1_min" -v m2="$t2_min" \
  'BEGIN { printf "speed-up 1 -> 2 threads: %.3f median, %.3f min  (target >= 1.8: %s)\n",
           t1 / t2, m1 / m2, (t1 / t2 >= 1.8) ? "met" : "NOT met" }'
awk -v b="$b_med" -v b2="$b2_med" -v m="$b_min" -v m2="$b2_min" \
  'BEGIN { printf "machine ceiling, throughput of 2 baselines at once: %.3f median, %.3f min\n", 2 * b / b2, 2 * m / m2 }'

# The data rows (everything but the '#' provenance and column lines) must agree byte for byte.
grep -v '^#' "$tmp/tapdyn1.txt" >"$tmp/tapdyn1.rows"
grep -v '^#' "$tmp/tapdyn2.txt" >"$tmp/tapdyn2.rows"
grep -v '^#' "$tmp/baseline.txt" >"$tmp/baseline.rows"
status=0
if cmp -s "$tmp/tapdyn1.rows" "$tmp/baseline.rows"; then
  echo "rows: tapdyn (1 thread) and baseline identical ($(wc -l <"$tmp/baseline.rows") rows)"
else
  echo "rows: tapdyn (1 thread) and baseline DIFFER; first differences:"
  diff "$tmp/tapdyn1.rows" "$tmp/baseline.rows" | head -n 10 || true
  status=1
fi
if cmp -s "$tmp/tapdyn1.rows" "$tmp/tapdyn2.rows"; then
  echo "rows: tapdyn 1 and 2 threads identical"
else
  echo "rows: tapdyn 1 and 2 threads DIFFER"
  status=1
fi
exit "$status"
