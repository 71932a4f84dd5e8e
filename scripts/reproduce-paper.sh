#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates every figure of Blackmore, Rosato, Sen & Wu, "Simulation, modeling and dynamical
# analysis of multibody flows" (shared/paper.md) that tapdyn can make, plus the validation of the
# reduced map against the DEM column (docs/validation.md). Writes under out/paper/ (or $1):
#   fig2/   Fig. 2: 20 spheres, e = 0.9, one tap a = d (DEM trajectories)
#   fig4/   Fig. 4: 10 spheres, e = 0.98, one tap a = d: DEM against BSR, S(t) (eq. 10)
#   fig5/   Fig. 5: 20 spheres, periodic taps a = 0.75 d from t = 0.4 s: DEM against BSR
#   fig6/   Fig. 6: 20 spheres, one tap a = d at t = 0.4 s: normalised KE, DEM against BSR
#   com_map/  Sect. 3.5: orbit diagram and λ1 of the centre-of-mass map over γ (ρ = e = 0.9, P = 2π)
#   magnets/  Sect. 4.2, eq. (11) (no figure in the paper): five point magnets on a line in a harmonic
#             trap, gauss4 (symplectic), with the invariant check; and the bi-Hamiltonian checks of
#             Theorem 2 on the Toda lattice
#   validation/  the column-to-map chain: DEM orbit diagram over the tap amplitude beside the models'
# Each data file's header says how to reproduce it. Takes about 10-20 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
bash scripts/setup-deps.sh
bash scripts/build.sh ci --target tapdyn
tapdyn=build/ci/tools/tapdyn
mkdir -p "$out"
step() { echo; echo "== $*"; }

step "Fig. 2 (DEM, 20 spheres, one tap a = d)"
"$tapdyn" dem --case data/cases/fig2.toml -o "$out/fig2" --plot

# Figs. 4-6: the paper's Eulerian BSR scheme (kernel closure, derived m0) against the DEM.
for f in 4 5 6; do
  step "Fig. $f (DEM against BSR)"
  "$tapdyn" compare --case "data/cases/fig$f.toml" -o "$out/fig$f" --plot
done

step "Sect. 3.5: com-map orbit diagram over gamma"
mkdir -p "$out/com_map"
"$tapdyn" sweep --system com-map --param gamma=0:65:1300 \
  --ic 1,0.5 --random-ics 3 --seed 1 --transient 5000 --record 100 \
  --lyapunov --lyapunov-iterations 5000 \
  -o "$out/com_map/sweep.dat" --plot "$out/com_map/sweep.png"

step "Sect. 4.2: point magnets in a trap (gauss4), invariants; Theorem 2 checks (Toda)"
mkdir -p "$out/magnets"
"$tapdyn" hamiltonian --system magnets --config line:5 --trap 1 --dt 1e-3 --steps 20000 --record-every 20 \
  -o "$out/magnets/run.tsv" --plot "$out/magnets/run.png"
"$tapdyn" invariants --system magnets --config line:5 --trap 1 --dt 1e-3 --steps 20000 \
  -o "$out/magnets/invariants.tsv"
"$tapdyn" bihamiltonian --system toda --n 6 --samples 20 -o "$out/magnets/toda_bihamiltonian.tsv"

echo
echo "paper figures under $out:"
find "$out" -name '*.png' | sort | sed 's/^/  /'
