#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Strong scaling of MPI runs (docs/scaling.md, docs/performance.md): the demo's com-map sweep
# as the plain executable (1 thread), mpirun -np 1 and -np 2 (1 thread per rank), and -np 4
# oversubscribed (correctness only, on a 2-core machine), interleaved, BENCH_REPEAT runs each
# (default 3). Prints min and median wall times, the speed-up 1 -> 2 ranks, the imbalance line
# of each MPI run, the load average before and after, and checks every output against the
# plain run byte for byte.
# Then the same for a 20-amplitude DEM column sweep (data/cases/fig5.toml, BENCH_TAPS taps,
# default 50) as plain, -np 1 and -np 2. Last, one ready-to-paste table row per sweep for
# docs/performance.md and docs/scaling.md.
# Baseline of the machine itself, in the same run: "pair" runs the two halves of the grid as two
# independent plain processes at once (--shard 1/2 and 2/2, pinned to cores 0 and 1, no MPI): what
# two cores give two processes at that moment (on a shared VM it varies, from 2x down to 1.5x, so
# the ratio -np 2 / pair says what the MPI engine itself costs).
# Knobs: TAPDYN (executable; default build/ci/tools/tapdyn), BENCH_REPEAT, BENCH_COUNT (grid
# values, default 1300 as in the demo), BENCH_TAPS, BENCH_DEM=0 (skip the DEM sweep).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${TAPDYN:-$here/build/ci/tools/tapdyn}")
repeat=${BENCH_REPEAT:-3}
count=${BENCH_COUNT:-1300}
command -v mpirun >/dev/null || { echo "bench-mpi: mpirun not found (scripts/setup-deps.sh)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
taps=${BENCH_TAPS:-50}
case_file="$here/data/cases/fig5.toml"
args="sweep --system com-map --param gamma=0:65:$count --ic 1,0.5 --random-ics 3 --seed 1 --transient 5000 --record 100 --lyapunov --lyapunov-iterations 5000 --threads 1 -o out.dat"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "bench-mpi: $exe $args"
echo "bench-mpi: load before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) CPUs"
declare -A times
one() {  # name, command...
  local name=$1; shift
  mkdir -p "$work/$name"
  local t0 t1
  t0=$EPOCHREALTIME
  (cd "$work/$name" && "$@" $args 2>"$work/$name.err")
  t1=$EPOCHREALTIME
  times[$name]+="$(echo "$t1 - $t0" | bc) "
  if [ "$name" != plain ]; then
    cmp -s "$work/plain/out.dat" "$work/$name/out.dat" || { echo "bench-mpi: $name output differs from the plain run" >&2; exit 1; }
  fi
}
pair() {  # two plain processes, one half of the grid each, on cores 0 and 1 at once
  mkdir -p "$work/pair"; : >"$work/pair.err"
  local t0 t1 a1=${args/-o out.dat/-o s1.dat --shard 1\/2} a2=${args/-o out.dat/-o s2.dat --shard 2\/2}
  t0=$EPOCHREALTIME
  (cd "$work/pair" && { taskset -c 0 "$exe" $a1 2>>"$work/pair.err" & p=$!
    taskset -c 1 "$exe" $a2 2>>"$work/pair.err" && wait "$p"; }) ||
    { echo "bench-mpi: a shard of the pair failed:" >&2; cat "$work/pair.err" >&2; exit 1; }
  t1=$EPOCHREALTIME
  times[pair]+="$(echo "$t1 - $t0" | bc) "
  # The two shards together are the plain run's rows (the header differs by the command line).
  "$exe" merge "$work/pair/s1.dat" "$work/pair/s2.dat" -o "$work/pair/merged.dat" 2>>"$work/pair.err"
  cmp -s <(grep -v '^#' "$work/plain/out.dat") <(grep -v '^#' "$work/pair/merged.dat") ||
    { echo "bench-mpi: the pair's merged shards differ from the plain run" >&2; exit 1; }
}
for ((i = 0; i < repeat; ++i)); do
  one plain "$exe"
  pair
  one np1 mpirun --bind-to core -np 1 "$exe"
  one np2 mpirun --bind-to core -np 2 "$exe"
  one np4 mpirun --oversubscribe --bind-to none -np 4 "$exe"
done
stat() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{a[NR]=$1} END {printf "%.3f %.3f", a[1], a[int((NR+1)/2)]}'; }
for n in plain pair np1 np2 np4; do
  read -r mn md <<<"$(stat "${times[$n]}")"
  printf "bench-mpi: %-5s min %s s  median %s s   %s\n" "$n" "$mn" "$md" "$(grep -o '[0-9]* ranks\? x.*' "$work/$n.err" | head -1)"
  eval "min_$n=$mn; med_$n=$md"
done
echo "bench-mpi: speed-up plain -> 2 ranks (median): $(echo "scale=3; $med_plain / $med_np2" | bc)  (min: $(echo "scale=3; $min_plain / $min_np2" | bc))"
echo "bench-mpi: speed-up 1 -> 2 ranks (median): $(echo "scale=3; $med_np1 / $med_np2" | bc)  (min: $(echo "scale=3; $min_np1 / $min_np2" | bc))"
echo "bench-mpi: machine: plain -> pair of shards (median): $(echo "scale=3; $med_plain / $med_pair" | bc)  (min: $(echo "scale=3; $min_plain / $min_pair" | bc)); -np 2 / pair (median): $(echo "scale=3; $med_np2 / $med_pair" | bc)"
echo "bench-mpi: all outputs byte-identical to the plain run"
row_com="| com-map demo sweep ($count values) | $min_plain | $min_pair | $min_np1 | $min_np2 | $(echo "scale=2; $min_np1 / $min_np2" | bc) | $(echo "scale=2; $min_plain / $min_np2" | bc) | $(echo "scale=2; $min_plain / $min_pair" | bc) | $(cut -d' ' -f1 /proc/loadavg) |"

if [ "${BENCH_DEM:-1}" != 0 ]; then
  args="sweep --system dem-column --case $case_file --param amplitude=0.1:0.6:20 --taps $taps --transient $((taps / 4)) --threads 1 -o out.dat"
  echo "bench-mpi: $exe $args"
  for n in plain pair np1 np2; do times[$n]=""; done
  for ((i = 0; i < repeat; ++i)); do
    one plain "$exe"
    pair
    one np1 mpirun --bind-to core -np 1 "$exe"
    one np2 mpirun --bind-to core -np 2 "$exe"
  done
  for n in plain pair np1 np2; do
    read -r mn md <<<"$(stat "${times[$n]}")"
    printf "bench-mpi: dem %-5s min %s s  median %s s   %s\n" "$n" "$mn" "$md" "$(grep -o '[0-9]* ranks\? x.*' "$work/$n.err" | head -1)"
    eval "min_$n=$mn; med_$n=$md"
  done
  echo "bench-mpi: dem speed-up 1 -> 2 ranks (median): $(echo "scale=3; $med_np1 / $med_np2" | bc)  (min: $(echo "scale=3; $min_np1 / $min_np2" | bc))"
  echo "bench-mpi: dem machine: plain -> pair of shards (median): $(echo "scale=3; $med_plain / $med_pair" | bc)  (min: $(echo "scale=3; $min_plain / $min_pair" | bc)); -np 2 / pair (median): $(echo "scale=3; $med_np2 / $med_pair" | bc)"
  row_dem="| DEM fig5 sweep (20 amplitudes, $taps taps) | $min_plain | $min_pair | $min_np1 | $min_np2 | $(echo "scale=2; $min_np1 / $min_np2" | bc) | $(echo "scale=2; $min_plain / $min_np2" | bc) | $(echo "scale=2; $min_plain / $min_pair" | bc) | $(cut -d' ' -f1 /proc/loadavg) |"
fi
echo "bench-mpi: load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "bench-mpi: table rows (min of $repeat interleaved runs, s; $(date -u '+%F %H:%M UTC'), $(nproc) CPUs):"
echo "| sweep | plain | pair of shards | -np 1 | -np 2 x 1 thread | speed-up 1 -> 2 ranks | plain / -np 2 | plain / pair | load after |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
echo "$row_com"
[ -z "${row_dem:-}" ] || echo "$row_dem"
