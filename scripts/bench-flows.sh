#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Flows benchmark (issue 5): in one run, the Lorenz (10, 28, 8/3) z = 27 section (crossings
# with dz/dt > 0) and the Lorenz Lyapunov spectrum, by tapdyn (lib/flows driven directly by
# scripts/bench/flows_bench.cpp), SciPy's solve_ivp with events (scripts/peers/scipy_lorenz.py)
# and XPPAUT in batch mode (scripts/peers/xppaut-lorenz.sh). Figures: docs/performance.md ("Flows").
#
# 1. Crossings per second: from (1, 1, 1), transient to t = 100, every crossing up to
#    t = BENCH_TEND (default 7600: about 10^4 crossings); slow configurations run to
#    BENCH_TEND_SLOW (default 1100: about 1.3·10^3). BENCH_REPEAT runs of each (default 3),
#    interleaved with tapdyn stepping the same span with no section (the section's own cost);
#    median and minimum wall time of the job.
# 2. Accuracy per crossing: BENCH_IMAGES (default 200) points of the section, taken from a
#    tapdyn rkf78 orbit at rtol = atol = 1e-13, are each mapped one crossing forward by every
#    configuration and compared with the reference image (tapdyn rkf78 at 1e-13, itself
#    checked against rkf78 at 1e-14 and SciPy DOP853 at 1e-13). One-step images measure the
#    error of one crossing without the chaotic divergence that makes long orbits incomparable.
# 3. Spectrum "to 1e-3": Benettin, QR every 1 time unit, transient 100, averaging time
#    BENCH_SPECTRUM_TIME (default 40000, which gives a standard error of λ1 from 20 block means
#    below 1e-3), integrator rtol = atol = 1e-10. SciPy runs once for BENCH_SCIPY_SPECTRUM_TIME
#    (default 4000) and its time is extrapolated linearly in the number of QR intervals (set it
#    to 40000 for the full job). XPPAUT has no Lyapunov spectrum in batch mode.
#
# Usage: scripts/bench-flows.sh   Environment: the BENCH_* above; BENCH_SKIP_BUILD=1 reuses
# build/bench; PYTHON (an interpreter with SciPy; default: python3, else /usr/bin/python3).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

repeat="${BENCH_REPEAT:-3}"
t_end="${BENCH_TEND:-7600}"
t_slow="${BENCH_TEND_SLOW:-1100}"
n_images="${BENCH_IMAGES:-200}"
spec_time="${BENCH_SPECTRUM_TIME:-40000}"
scipy_spec_time="${BENCH_SCIPY_SPECTRUM_TIME:-4000}"
tol=1e-10

if [ "${BENCH_SKIP_BUILD:-0}" != 1 ]; then
  bash scripts/setup-deps.sh --peers
  cmake --preset bench >/dev/null
  cmake --build --preset bench --target flows_bench
fi
bench="$root/build/bench/scripts/bench/flows_bench"
[ -x "$bench" ] || { echo "bench-flows: $bench is missing; build the bench preset" >&2; exit 2; }
python=""
for p in ${PYTHON:-} python3 /usr/bin/python3; do
  if "$p" -c "import scipy" 2>/dev/null; then python="$p"; break; fi
done
[ -n "$python" ] || { echo "bench-flows: no python3 with SciPy (scripts/setup-deps.sh --peers)" >&2; exit 2; }
command -v xppaut >/dev/null || { echo "bench-flows: xppaut is missing (scripts/setup-deps.sh --peers)" >&2; exit 2; }
compare() { "$python" scripts/bench/flows_compare.py "$@"; }
scipy_run() { "$python" scripts/peers/scipy_lorenz.py "$@"; }
xpp() { bash scripts/peers/xppaut-lorenz.sh "$@"; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/tapdyn-bench-flows.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

echo "# machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); $(date -u '+%F %H:%M UTC')"
echo "# load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# SciPy $("$python" -c 'import scipy; print(scipy.__version__)') ($python), XPPAUT $(dpkg-query -W -f='${Version}' xppaut 2>/dev/null || echo '?')"

# Configurations: label | code | method | tolerance | XPP output step | span (long/short).
configs=(
  "tapdyn dopri5|tapdyn|dopri5|$tol|-|long"
  "tapdyn dopri5 1e-11|tapdyn|dopri5|1e-11|-|long"
  "tapdyn rkf78|tapdyn|rkf78|$tol|-|long"
  "tapdyn dopri5 1e-8|tapdyn|dopri5|1e-8|-|long"
  "SciPy DOP853|scipy|DOP853|$tol|-|long"
  "SciPy RK45|scipy|RK45|$tol|-|short"
  "XPPAUT 83dp dt=0.01|xpp|83dp|$tol|0.01|long"
  "XPPAUT 83dp dt=0.001|xpp|83dp|$tol|0.001|long"
  "XPPAUT 83dp dt=0.0001|xpp|83dp|$tol|0.0001|short"
)
field() { echo "$1" | cut -d'|' -f"$2"; }

# run_config INDEX MODE ARGS...: the configuration's code in MODE (section T_END OUT | images IN OUT).
run_config() {
  local c="${configs[$1]}" mode=$2
  shift 2
  local code method t dt
  code=$(field "$c" 2) method=$(field "$c" 3) t=$(field "$c" 4) dt=$(field "$c" 5)
  case "$code" in
    tapdyn) "$bench" "$mode" "$method" "$t" "$t" "$@" ;;
    scipy) scipy_run "$mode" "$method" "$t" "$t" "$@" ;;
    xpp) xpp "$mode" "$method" "$t" "$t" "$dt" "$@" ;;
  esac
}

# 1. Crossings per second, interleaved.
for ((r = 1; r <= repeat; r++)); do
  for i in "${!configs[@]}"; do
    span=$t_end
    [ "$(field "${configs[$i]}" 6)" = short ] && span=$t_slow
    out=$(run_config "$i" section "$span" "$tmp/sec$i.dat")
    echo "$out" | awk '{ print $4 }' >>"$tmp/sec$i.s"
    echo "$out" | awk '{ print $2 }' >"$tmp/sec$i.n"
  done
  # The same span stepped with no section, for the cost of the section itself.
  for method in dopri5 rkf78; do
    "$bench" integrate "$method" "$tol" "$tol" "$t_end" >"$tmp/int.out"
    awk '{ print $4 }' "$tmp/int.out" >>"$tmp/int-$method.s"
    awk '{ print $2 }' "$tmp/int.out" >"$tmp/int-$method.n"
  done
  echo "# section run $r of $repeat done (load $(cut -d' ' -f1 /proc/loadavg))"
done

# 2. Reference points and images.
"$bench" section rkf78 1e-13 1e-13 $((100 + n_images)) "$tmp/refsec.dat" >/dev/null
head -n "$n_images" "$tmp/refsec.dat" | awk '{ printf "%.17g %.17g %.17g\n", $2, $3, $4 }' >"$tmp/starts.txt"
[ "$(wc -l <"$tmp/starts.txt")" -eq "$n_images" ] || { echo "bench-flows: too few reference points" >&2; exit 1; }
"$bench" images rkf78 1e-13 1e-13 "$tmp/starts.txt" "$tmp/ref.dat" >/dev/null
"$bench" images rkf78 1e-14 1e-14 "$tmp/starts.txt" "$tmp/ref14.dat" >/dev/null
scipy_run images DOP853 1e-13 1e-13 "$tmp/starts.txt" "$tmp/refscipy.dat" >/dev/null
for i in "${!configs[@]}"; do
  run_config "$i" images "$tmp/starts.txt" "$tmp/img$i.dat" >/dev/null
done

stats() { sort -g "$1" | awk '{ a[NR] = $1 } END { printf "%.3f %.3f\n", a[int((NR + 1) / 2)], a[1] }'; }
echo
echo "Lorenz z = 27 section, dz/dt > 0; rtol = atol as listed; $repeat runs each; accuracy over $n_images one-step images"
echo "reference (tapdyn rkf78 1e-13) against rkf78 1e-14: $(compare images "$tmp/ref14.dat" "$tmp/ref.dat" | awk '{ print "position max " $1 ", time max " $3 }')"
echo "reference against SciPy DOP853 1e-13:            $(compare images "$tmp/refscipy.dat" "$tmp/ref.dat" | awk '{ print "position max " $1 ", time max " $3 }')"
printf "%-24s %6s %9s %12s %12s %9s %9s %9s %9s %8s\n" code tol crossings "median s" "min s" crossings/s \
  "pos max" "pos med" "t max" "|z-27|"
for i in "${!configs[@]}"; do
  c="${configs[$i]}"
  read -r med min < <(stats "$tmp/sec$i.s")
  n=$(cat "$tmp/sec$i.n")
  read -r pmax pmed tmax _ < <(compare images "$tmp/ref.dat" "$tmp/img$i.dat")
  printf "%-24s %6s %9d %12s %12s %9.0f %9s %9s %9s %8s\n" "$(field "$c" 1)" "$(field "$c" 4)" "$n" "$med" "$min" \
    "$(awk -v n="$n" -v s="$med" 'BEGIN { print n / s }')" "$pmax" "$pmed" "$tmax" "$(compare residual "$tmp/sec$i.dat")"
done
for method in dopri5 rkf78; do
  read -r med min < <(stats "$tmp/int-$method.s")
  echo "tapdyn $method $tol, the same span stepped with no section: median $med s, min $min s, $(cat "$tmp/int-$method.n") steps"
done
xpp_start=$(xpp section 83dp "$tol" "$tol" 0.01 0.01 "$tmp/start.dat" | awk '{ print $4 }')
echo "XPPAUT process start-up alone (total = 0.01): $xpp_start s, included in its times above"
echo "(XPPAUT: wall time of the whole process; its section points are linear interpolants between output"
echo " points written with 8 significant digits, so |z-27| is 0 by construction and says nothing.)"

# 3. Spectrum.
echo
echo "Lorenz Lyapunov spectrum: QR every 1, transient 100, averaging time $spec_time, rtol = atol = $tol"
printf "%-24s %12s %12s %10s %10s %10s %10s %14s\n" code "median s" "min s" l1 l2 l3 "se(l1)" "sum+41/3"
for method in dopri5 rkf78; do
  : >"$tmp/spec.s"
  for ((r = 1; r <= repeat; r++)); do
    "$bench" spectrum "$method" "$tol" "$tol" "$spec_time" 1 >"$tmp/spec.out"
    awk '{ print $2 }' "$tmp/spec.out" >>"$tmp/spec.s"
  done
  read -r med min < <(stats "$tmp/spec.s")
  read -r _ _ l1 l2 l3 se1 _ _ sum <"$tmp/spec.out"
  printf "%-24s %12s %12s %10s %10s %10s %10s %14.2e\n" "tapdyn $method" "$med" "$min" "$l1" "$l2" "$l3" "$se1" \
    "$(awk -v s="$sum" 'BEGIN { print s + 41.0 / 3.0 }')"
done
scipy_run spectrum DOP853 "$tol" "$tol" "$scipy_spec_time" 1 >"$tmp/spec.out"
read -r _ s l1 l2 l3 se1 _ _ sum <"$tmp/spec.out"
printf "%-24s %12s %12s %10s %10s %10s %10s %14.2e\n" "SciPy DOP853 (T=$scipy_spec_time)" "$s" "-" "$l1" "$l2" "$l3" "$se1" \
  "$(awk -v s="$sum" 'BEGIN { print s + 41.0 / 3.0 }')"
printf "%-24s %12.1f   (extrapolated to T = %s: x (%s + 100)/(%s + 100) QR intervals)\n" "SciPy DOP853 (T=$spec_time)" \
  "$(awk -v s="$s" -v a="$spec_time" -v b="$scipy_spec_time" 'BEGIN { print s * (a + 100) / (b + 100) }')" \
  "$spec_time" "$spec_time" "$scipy_spec_time"
echo "XPPAUT                   not available in batch mode (only the maximal exponent, from the GUI)"
echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
