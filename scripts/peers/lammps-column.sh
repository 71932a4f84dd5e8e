#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Peer comparison: the same tapped column in LAMMPS (Debian package `lammps`, GRANULAR package),
# with a linear spring-dashpot (gran/hooke; LAMMPS has no Walton-Braun law) tuned to the same
# restitution e and the same contact duration t_c = (pi/2) sqrt(m*/K1) (1 + e), sphere-sphere
# (m* = m/2) and sphere-floor (m* = m) separately; the floor is a plane region moved by
# fix wall/gran/region. Compares the centre of mass's maximum rise after one tap (20 spheres) and
# the particle-steps per second on one core (1000 spheres) with `tapdyn dem`.
# Results and discussion: docs/validation.md, docs/performance.md.
#
# Usage: scripts/peers/lammps-column.sh         (from any directory; needs build/ci/tools/tapdyn)
# Environment: TAPDYN (path of the tapdyn binary), N_RISE (20), N_SPEED (1000), K1 (1e8), E (0.9),
#              A (0.2 cm), KEEP=1 to keep the work directory.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
tapdyn="${TAPDYN:-$root/build/ci/tools/tapdyn}"
n_rise="${N_RISE:-20}"
n_speed="${N_SPEED:-1000}"
k1="${K1:-1e8}"
e="${E:-0.9}"
amp="${A:-0.2}"
[ -x "$tapdyn" ] || { echo "lammps-column: no tapdyn binary at $tapdyn (build the ci preset first)" >&2; exit 2; }
if ! command -v lmp >/dev/null 2>&1; then
  echo "lammps-column: installing the Debian package lammps" >&2
  if [ "$(id -u)" = 0 ]; then apt-get install -y -q lammps >&2; else sudo apt-get install -y -q lammps >&2; fi
fi
lmp -h 2>/dev/null | grep GRANULAR >/dev/null || { echo "lammps-column: this lmp has no GRANULAR package" >&2; exit 2; }

work="$(mktemp -d)"
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT

# Column: glass, d = 0.2 cm, tau = 0.05 s, tap at t0 = 0.1 s (LAMMPS needs the time to settle from
# touching spheres; tapdyn starts at rest on the loading branch and just waits).
d=0.2; rho=2.5; tau=0.05; t0=0.1; g=981
# Spring-dashpot constants: omega_d = pi / t_c, gamma_n = -2 ln(e) / t_c, k_n = m*(omega_d^2 + gamma_n^2/4).
read -r dt kn_pp gn_pp kn_pw gn_pw < <(python3 - "$k1" "$e" "$d" "$rho" <<'PY'
import math, sys
k1, e, d, rho = map(float, sys.argv[1:])
m = rho * math.pi * d**3 / 6
def tune(mstar):
    tc = 0.5 * math.pi * math.sqrt(mstar / k1) * (1 + e)
    wd = math.pi / tc
    gn = -2 * math.log(e) / tc
    return tc, mstar * (wd * wd + gn * gn / 4), gn
tc_pp, kn_pp, gn_pp = tune(m / 2)
tc_pw, kn_pw, gn_pw = tune(m)
print(tc_pp / 50, kn_pp, gn_pp, kn_pw, gn_pw)   # the same dt as tapdyn's rule (50 steps per contact)
PY
)

lammps_input() {  # $1 = N, $2 = run time (s), $3 = COM output file
  local n="$1" runtime="$2" out="$3" zhi
  zhi=$(python3 -c "print($n * $d + 5)")
  cat <<IN
units cgs
atom_style sphere
dimension 3
boundary p p f
newton off
comm_modify vel yes
region box block -0.5 0.5 -0.5 0.5 -0.1 $zhi units box
create_box 1 box
variable k loop $n
label make
variable z equal ($d/2)+($d)*(v_k-1)
create_atoms 1 single 0 0 \${z} units box
next k
jump SELF make
set type 1 diameter $d
set type 1 density $rho
neighbor 0.02 bin
neigh_modify delay 0 every 1 check yes
pair_style gran/hooke $kn_pp 0.0 $gn_pp 0.0 0.0 0
pair_coeff * *
timestep $dt
fix grav all gravity $g vector 0 0 -1
variable zf equal "(time>=$t0)*(time<=$t0+$tau)*$amp*sin(PI*(time-$t0)/$tau)"
region floor plane 0 0 0 0 0 1 move NULL NULL v_zf units box
fix floor all wall/gran/region hooke $kn_pw 0.0 $gn_pw 0.0 0.0 0 region floor
fix move all nve/sphere
compute com all com
variable comz equal c_com[3]
fix out all ave/time 20 1 20 v_comz file $out format " %.12g"
thermo 100000
run $(python3 -c "import math; print(math.ceil($runtime / $dt))")
IN
}

echo "# lammps-column: K1 = $k1 dyn/cm, e = $e, a = $amp cm, dt = $dt s" >&2
echo "# spring-dashpot: sphere-sphere kn = $kn_pp dyn/cm gamma_n = $gn_pp 1/s; floor kn = $kn_pw gamma_n = $gn_pw" >&2

# 1. Rise of the centre of mass after one tap (N_RISE spheres).
lammps_input "$n_rise" 0.25 "$work/lmp_com.dat" > "$work/rise.in"
(cd "$work" && lmp -in rise.in -log rise.log -screen none)
dt_steps_t0=$(python3 -c "import math; print(math.floor($t0 / $dt))")
lmp_rise=$(python3 - "$work/lmp_com.dat" "$dt_steps_t0" <<'PY'
import sys
rows = [tuple(map(float, l.split())) for l in open(sys.argv[1]) if l.strip() and not l.startswith('#')]
t0 = int(sys.argv[2])
before = [z for s, z in rows if s <= t0]
after = [z for s, z in rows if s > t0]
print(max(after) - before[-1])
PY
)
"$tapdyn" dem --set n_spheres="$n_rise" --set k1="$k1" --set restitution="$e" --set amplitude="$amp" \
  --set floor=single_tap --set tap_start="$t0" --set duration=0.25 --set output_interval=1e-5 --set dt="$dt" \
  --set write_trajectories=false --set write_energy=false --set write_taps=false -o "$work/tapdyn_rise" >/dev/null 2>&1
tap_rise=$(python3 - "$work/tapdyn_rise/com.dat" "$t0" <<'PY'
import sys
rows = [tuple(map(float, l.split())) for l in open(sys.argv[1]) if l.strip() and not l.startswith('#')]
t0 = float(sys.argv[2])
before = [r[3] for r in rows if r[0] <= t0]
after = [r[3] for r in rows if r[0] > t0]
print(max(after) - before[-1])
PY
)

# 2. Speed on N_SPEED spheres, one core (the run includes the tap).
lammps_input "$n_speed" 0.12 "$work/lmp_speed_com.dat" > "$work/speed.in"
(cd "$work" && OMP_NUM_THREADS=1 lmp -in speed.in -log speed.log -screen none)
lmp_rate=$(awk '/^Loop time of/ {steps=$9; atoms=$12; t=$4} END {printf "%.4g", steps*atoms/t}' "$work/speed.log")
tap_rate=$("$tapdyn" dem --set n_spheres="$n_speed" --set k1="$k1" --set restitution="$e" --set amplitude="$amp" \
  --set floor=single_tap --set tap_start="$t0" --set duration=0.12 --set dt="$dt" --set output_interval=0.01 \
  --set write_trajectories=false --set write_com=false --set write_energy=false --set write_taps=false \
  -o "$work/tapdyn_speed" 2>/dev/null | awk -F'[()]' '/^steps:/ {split($2, a, " "); printf "%.4g", a[1]}')

echo "quantity                          tapdyn (Walton-Braun)   LAMMPS (gran/hooke)"
printf "COM max rise after one tap (cm)   %-22s  %s\n" "$tap_rise" "$lmp_rise"
printf "relative difference               %s\n" "$(python3 -c "print(f'{abs($tap_rise-$lmp_rise)/$tap_rise:.3g}')")"
printf "particle-steps/s, N = %-10s  %-22s  %s\n" "$n_speed" "$tap_rate" "$lmp_rate"
printf "speed ratio tapdyn / LAMMPS       %s\n" "$(python3 -c "print(f'{$tap_rate/$lmp_rate:.3g}')")"
