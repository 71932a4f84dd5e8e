#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# XPPAUT peer of scripts/bench/flows_bench.cpp (issue 5 benchmark, docs/performance.md "Flows"):
# the Lorenz (10, 28, 8/3) z = 27 section, crossings with dz/dt > 0, run in batch mode
# (`xppaut FILE.ode -silent`, Debian package xppaut 6.11) with XPP's own Poincaré map options
# (@ poimap=section, poivar=z, poipln=27, poisgn=1).
#
#   xppaut-lorenz.sh section METH TOL ATOL DT T_END OUT
#       from (1, 1, 1), transient 100 (@ trans=100), crossings up to T_END; OUT: "t x y z".
#       Prints "crossings N seconds S", S = wall time of the whole xppaut process.
#   xppaut-lorenz.sh images METH TOL ATOL DT IN OUT
#       for each point "x y z" of IN (on z = 27), one xppaut run from it (-icfile) for 5 time
#       units; its first crossing with t > 1e-3 (XPP also reports the start point, at t ≈ 1e-15)
#       is the one-step image. OUT: "t x y z" per point.
# METH: an XPP method name (83dp = Dormand–Prince 8(5,3), 5dp = Dormand–Prince 5(4), ...);
# TOL, ATOL: XPP's TOLER (relative for the Dormand–Prince methods) and ATOLER; DT: XPP's output
# step. XPP finds a section point by linear interpolation between two consecutive output points
# (integrate.c), so DT, not TOL, bounds its accuracy; it stores and writes data as single
# precision floats (8 significant digits).
set -euo pipefail

usage() {
  echo "usage: xppaut-lorenz.sh section METH TOL ATOL DT T_END OUT | images METH TOL ATOL DT IN OUT" >&2
  exit 2
}
[ $# -eq 7 ] || usage
mode=$1 meth=$2 tol=$3 atol=$4 dt=$5
command -v xppaut >/dev/null || { echo "xppaut-lorenz: xppaut is not installed (scripts/setup-deps.sh --peers)" >&2; exit 2; }
tmp="$(mktemp -d "${TMPDIR:-/tmp}/tapdyn-xpp.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

# write_ode TOTAL TRANS: the ODE file; XPP writes its output to out.dat in the working directory.
write_ode() {
  cat >"$tmp/lorenz.ode" <<EOF
# Lorenz (10, 28, 8/3)
par sigma=10, rho=28, beta=2.6666666666666667
init x=1, y=1, z=1
x'=sigma*(y-x)
y'=x*(rho-z)-y
z'=x*y-beta*z
@ meth=$meth, tol=$tol, atoler=$atol, dt=$dt, total=$1, trans=$2, maxstor=2000000, bound=1000
@ poimap=section, poivar=z, poipln=27, poisgn=1
@ output=out.dat
done
EOF
}

case "$mode" in
  section)
    t_end=$6 out=$7
    write_ode "$t_end" 100
    t0=$(date +%s.%N)
    (cd "$tmp" && xppaut lorenz.ode -silent >log.txt 2>&1) || { cat "$tmp/log.txt" >&2; exit 1; }
    t1=$(date +%s.%N)
    awk '$1 > 100 { print $1, $2, $3, $4 }' "$tmp/out.dat" >"$out"
    printf "crossings %d seconds %.6f\n" "$(wc -l <"$out")" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')"
    ;;
  images)
    in=$6 out=$7
    write_ode 5 0
    : >"$out"
    n=0
    while read -r x y z; do
      printf "%s\n%s\n%s\n" "$x" "$y" "$z" >"$tmp/ic.txt"
      (cd "$tmp" && xppaut lorenz.ode -silent -icfile ic.txt >log.txt 2>&1) || { cat "$tmp/log.txt" >&2; exit 1; }
      line=$(awk '$1 > 1e-3 { print $1, $2, $3, $4; exit }' "$tmp/out.dat")
      [ -n "$line" ] || { echo "xppaut-lorenz: no image of ($x, $y, $z)" >&2; exit 1; }
      echo "$line" >>"$out"
      n=$((n + 1))
    done <"$in"
    echo "images $n"
    ;;
  *) usage ;;
esac
