#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job, the column-to-map chain: the 20-sphere DEM column (d = 0.2 cm, e = 0.9, half-sine
# taps of 0.05 s at 10 Hz) swept over the tap amplitude, its orbit diagram beside the reduced
# maps' (the com-map with the published conversion, Holmes, the exact tap maps, and the fitted
# ones), with the first period doubling located in each (tapdyn validate, docs/validation.md).
# Second: the centre-of-mass map's own orbit diagram over gamma at the paper's defaults
# (rho = e = 0.9, P = 2 pi) with the largest Lyapunov exponent. Data and PNGs under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
# The ci preset's tool (-O2, asserts on, warnings as errors): the same build test.sh uses, so the
# two README commands build the libraries once. Its numbers equal a release build's (no
# -ffast-math, ISO C++ so no FMA contraction; asserts do not change values).
bash scripts/build.sh ci --target tapdyn
tapdyn=build/ci/tools/tapdyn
mkdir -p out

# The chain: DEM sweep over the amplitude (parallel over values), the models' diagrams, flips by
# period detection + refinement (DEM) and continuation/bisection (models), one-step errors,
# lambda1 against twin-run divergence. A few minutes on 2 cores (reduced from the 51-amplitude,
# 200-tap validation of docs/validation.md).
"$tapdyn" validate --case data/cases/fig5.toml --param amplitude=0.1:0.6:26 --taps 120 --transient 40 \
  -o out/validate --plot

# gamma = 2 omega^2 a (1 + e) N / g: 45.9 for the paper's Fig. 5 taps (a = 0.75 d, N = 20)
# and 61.2 for a = d; the sweep covers both. Four initial conditions per value show
# coexisting attractors (including the column at rest, v = 0).
"$tapdyn" sweep --system com-map --param gamma=0:65:1300 \
  --ic 1,0.5 --random-ics 3 --seed 1 --transient 5000 --record 100 \
  --lyapunov --lyapunov-iterations 5000 \
  -o out/com_map_sweep.dat --orbits out/com_map_orbits.dat --plot out/com_map_sweep.png

# A closer look at the first bifurcations, and the paper's tapping case itself.
"$tapdyn" sweep --system com-map --param gamma=0:12:1200 \
  --ic 1,0.5 --random-ics 3 --seed 2 --transient 5000 --record 100 \
  --lyapunov --lyapunov-iterations 5000 \
  -o out/com_map_sweep_low.dat --plot out/com_map_sweep_low.png
"$tapdyn" lyapunov --system com-map --set a=0.0015 --set N=20 --set e=0.9 --iterations 1e6 \
  -o out/com_map_lyapunov.dat --plot out/com_map_lyapunov.png
"$tapdyn" orbit --system com-map --set a=0.0015 --set N=20 --set e=0.9 --transient 1000 --record 20000 \
  -o out/com_map_orbit.dat --plot out/com_map_orbit.png

# Two-parameter scan: largest exponent and period over (gamma, rho).
"$tapdyn" scan2d --system com-map --param gamma=0:12:160 --param2 rho=0.5:1:100 \
  --transient 2000 --record 64 --lyapunov-iterations 2000 \
  -o out/com_map_scan.dat --plot out/com_map_scan.png

echo
echo "demo outputs:"
for f in out/validate/validation.png out/validate/report.md out/validate/summary.dat \
         out/com_map_sweep.dat out/com_map_sweep.png out/com_map_sweep_low.dat out/com_map_sweep_low.png \
         out/com_map_lyapunov.dat out/com_map_lyapunov.png out/com_map_orbit.dat out/com_map_orbit.png \
         out/com_map_scan.dat out/com_map_scan.png out/com_map_orbits.dat; do
  echo "  $(pwd)/$f"
done
