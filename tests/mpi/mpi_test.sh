#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# MPI runs (docs/scaling.md): mpirun -np 1..4 (oversubscribed) writes the bytes of the plain
# executable for a sweep and a scan, and -np 1..3 for a DEM column sweep (a tiny case); a
# rank killed mid-run makes the run exit non-zero naming the lost chunk, and --resume
# completes it to the same bytes (map and DEM sweeps); a rank that throws ends the run with
# exit 1 and one line naming the chunk; a checkpoint of another command is refused; with a
# window of 2 chunks rank 0 never holds more than 2 unwritten chunks, and the bytes are the same.
# Usage: mpi_test.sh TAPDYN_EXE. Prints "SKIPPED:" (ctest skips) when mpirun is absent.
set -euo pipefail
exe=$(realpath "$1")
if ! command -v mpirun >/dev/null 2>&1; then
  echo "SKIPPED: mpirun not found; scripts/setup-deps.sh installs openmpi-bin"
  exit 0
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# No network interfaces needed: shared memory and loopback only (CI containers).
export OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
mpi() { mpirun --oversubscribe --allow-run-as-root -np "$@"; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# Every run writes out.dat in its own directory: the command line (provenance) is the same.
sweep="sweep --system com-map --param gamma=0:65:160 --ic 1,0.5 --random-ics 3 --seed 1 --transient 300 --record 10 --lyapunov --lyapunov-iterations 300 --threads 1 --orbits orb.dat"
scan="scan2d --system henon --param a=0.9:1.4:16 --param2 b=0:0.35:12 --threads 1"
run_in() { local d=$1; shift; mkdir -p "$work/$d"; (cd "$work/$d" && "$@"); }

run_in plain "$exe" $sweep -o out.dat 2>/dev/null
run_in plain_scan "$exe" $scan -o out.dat 2>/dev/null
for k in 1 2 3 4; do
  run_in "np$k" mpi "$k" "$exe" $sweep -o out.dat 2>"$work/np$k.err" || { cat "$work/np$k.err"; fail "sweep -np $k exited non-zero"; }
  cmp "$work/plain/out.dat" "$work/np$k/out.dat" || fail "sweep -np $k: points file differs from the plain run"
  cmp "$work/plain/orb.dat" "$work/np$k/orb.dat" || fail "sweep -np $k: orbit table differs from the plain run"
  [ ! -e "$work/np$k/out.dat.chunks" ] || fail "sweep -np $k: checkpoint left after a complete run"
  if [ "$k" -gt 1 ]; then
    grep -q "busy max/mean" "$work/np$k.err" || fail "sweep -np $k: no imbalance line in the summary"
  fi
  run_in "scan$k" mpi "$k" "$exe" $scan -o out.dat 2>/dev/null || fail "scan2d -np $k exited non-zero"
  cmp "$work/plain_scan/out.dat" "$work/scan$k/out.dat" || fail "scan2d -np $k differs from the plain run"
done
echo "ok: sweep and scan2d byte-identical for the plain executable and -np 1, 2, 3, 4"

# killed DIR K ARGS...: 2 ranks, rank 1 killed (SIGKILL, the test hook of mpi_engine.cpp) at its
# K-th chunk; the run must exit non-zero, name rank 1's lost chunk, leave no output but a checkpoint.
killed() {
  local d=$1 k=$2 rc=0
  shift 2
  run_in "$d" env TAPDYN_FAULT="kill:1:$k" mpirun --oversubscribe --allow-run-as-root -np 2 "$exe" "$@" -o out.dat \
    2>"$work/$d.err" || rc=$?
  [ "$rc" -ne 0 ] || fail "$d: killed rank: the run exited 0"
  grep -q "on rank 1" "$work/$d.err" || { cat "$work/$d.err"; fail "$d: killed rank: the lost chunk of rank 1 is not named"; }
  [ ! -e "$work/$d/out.dat" ] || fail "$d: killed rank: a partial out.dat was presented"
  [ -f "$work/$d/out.dat.chunks/manifest" ] || fail "$d: killed rank: no checkpoint manifest"
}
killed kill 3 $sweep
ls "$work/kill/" | grep -q "tmp" && echo "note: a temporary was left by the killed job: $(ls "$work/kill")"
# Without --resume the checkpoint is not overwritten.
rc=0
run_in kill mpi 2 "$exe" $sweep -o out.dat 2>"$work/again.err" || rc=$?
[ "$rc" -eq 2 ] || fail "existing checkpoint without --resume: exit $rc, expected 2"
grep -q -- "--resume" "$work/again.err" || fail "existing checkpoint without --resume: message does not say --resume"
run_in kill mpi 2 "$exe" $sweep -o out.dat --resume 2>"$work/resume.err" || { cat "$work/resume.err"; fail "--resume exited non-zero"; }
grep -Eq "\([1-9][0-9]* resumed\)" "$work/resume.err" || { cat "$work/resume.err"; fail "--resume reused no chunk"; }
cmp "$work/plain/out.dat" "$work/kill/out.dat" || fail "--resume: points file differs from the uninterrupted run"
cmp "$work/plain/orb.dat" "$work/kill/orb.dat" || fail "--resume: orbit table differs from the uninterrupted run"
[ ! -e "$work/kill/out.dat.chunks" ] || fail "--resume: checkpoint left after completion"
echo "ok: killed rank named its lost chunk, --resume completed to the same bytes"

# A rank that throws: exit 1, one line naming the chunk and the error, no output file.
rc=0
run_in throw env TAPDYN_FAULT=throw:1:3 mpirun --oversubscribe --allow-run-as-root -np 2 "$exe" $sweep -o out.dat \
  2>"$work/throw.err" || rc=$?
[ "$rc" -eq 1 ] || { cat "$work/throw.err"; fail "throwing rank: exit $rc, expected 1"; }
[ "$(grep -c '^tapdyn sweep: error: chunk .* on rank 1: injected fault' "$work/throw.err")" -eq 1 ] ||
  { cat "$work/throw.err"; fail "throwing rank: not one line naming the chunk and the error"; }
[ ! -e "$work/throw/out.dat" ] || fail "throwing rank: an output file was presented"
# The plain executable resumes the checkpoint too (one rank), to the same bytes.
run_in throw "$exe" $sweep -o out.dat --resume 2>/dev/null || fail "plain --resume exited non-zero"
cmp "$work/plain/out.dat" "$work/throw/out.dat" || fail "plain --resume: differs from the uninterrupted run"
echo "ok: a throwing rank ends the run with exit 1 and one line; plain --resume completes it"

# A checkpoint made by another command is refused (exit 2), not merged.
rc=0
run_in other env TAPDYN_FAULT=throw:0:2 "$exe" $sweep -o out.dat --resume 2>/dev/null || rc=$?
[ "$rc" -eq 1 ] || fail "plain run with a throwing position: exit $rc, expected 1"
rc=0
run_in other "$exe" ${sweep/--seed 1/--seed 2} -o out.dat --resume 2>"$work/other.err" || rc=$?
[ "$rc" -eq 2 ] || { cat "$work/other.err"; fail "checkpoint of another command: exit $rc, expected 2"; }
grep -q "different command" "$work/other.err" || fail "checkpoint of another command: message"
echo "ok: a checkpoint of another command is refused"

# The window (mpi_engine.hpp chunk_window): 3 ranks, chunks handed out at most 2 ahead of the
# next one written; the summary reports the most chunks rank 0 held, which must be <= 2.
run_in window env TAPDYN_MPI_WINDOW=2 mpirun --oversubscribe --allow-run-as-root -np 3 "$exe" $sweep -o out.dat \
  2>"$work/window.err" || { cat "$work/window.err"; fail "window 2: exited non-zero"; }
cmp "$work/plain/out.dat" "$work/window/out.dat" || fail "window 2: points file differs from the plain run"
held=$(grep -o 'held <= [0-9]* unwritten chunks (window 2)' "$work/window.err" | grep -o '[0-9]*' | head -1)
[ -n "$held" ] || { cat "$work/window.err"; fail "window 2: no 'held <= N unwritten chunks (window 2)' in the summary"; }
[ "$held" -le 2 ] || fail "window 2: rank 0 held $held unwritten chunks"
echo "ok: with a window of 2 chunks, rank 0 held at most $held unwritten chunks; same bytes"

# The DEM column sweep (tapdyn sweep --system dem-column): a 3-sphere column, 7 amplitudes,
# 6 taps each, one value per chunk; the case file's absolute path keeps the command line equal.
cat >"$work/tiny.toml" <<'EOF'
kind = "dem"
title = "tiny column for the MPI test"
n_spheres = 3
diameter = 0.2
density = 2.5
k1 = 1e7
restitution = 0.9
floor = "periodic"
amplitude = 0.15
tap_duration = 0.05
tap_start = 0.1
frequency = 10.0
duration = 1.0
output_interval = 5e-3
EOF
dem="sweep --system dem-column --case $work/tiny.toml --param amplitude=0.1:0.3:7 --taps 6 --transient 2 --threads 1"
run_in dem_plain "$exe" $dem -o out.dat 2>"$work/dem_plain.err" || { cat "$work/dem_plain.err"; fail "dem sweep: plain run exited non-zero"; }
[ "$(grep -vc '^#' "$work/dem_plain/out.dat")" -eq 42 ] || fail "dem sweep: expected 7 values x 6 taps = 42 rows"
for k in 1 2 3; do
  run_in "dem$k" mpi "$k" "$exe" $dem -o out.dat 2>"$work/dem$k.err" || { cat "$work/dem$k.err"; fail "dem sweep -np $k exited non-zero"; }
  cmp "$work/dem_plain/out.dat" "$work/dem$k/out.dat" || fail "dem sweep -np $k differs from the plain run"
  [ "$(grep -o '[0-9]* particle-steps' "$work/dem$k.err")" = "$(grep -o '[0-9]* particle-steps' "$work/dem_plain.err")" ] ||
    { cat "$work/dem$k.err"; fail "dem sweep -np $k: particle-steps differ from the plain run's"; }
done
killed dem_kill 1 $dem  # one value per chunk and rank 0 computes too: rank 1 may get only one
run_in dem_kill mpi 3 "$exe" $dem -o out.dat --resume 2>"$work/dem_resume.err" ||
  { cat "$work/dem_resume.err"; fail "dem sweep --resume exited non-zero"; }
grep -Eq "\([1-9][0-9]* resumed\)" "$work/dem_resume.err" || { cat "$work/dem_resume.err"; fail "dem sweep --resume reused no chunk"; }
cmp "$work/dem_plain/out.dat" "$work/dem_kill/out.dat" || fail "dem sweep --resume differs from the uninterrupted run"
echo "ok: dem-column sweep byte-identical for the plain executable and -np 1, 2, 3; killed rank + --resume (3 ranks): same bytes"
