#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Install the Debian 12 packages tapdyn needs, and only those that are missing.
# Idempotent: when everything is present it only runs dpkg-query (well under a second).
# `--peers` also installs the benchmark-only peer codes: SciPy for Debian's /usr/bin/python3 and
# XPPAUT (scripts/bench-flows.sh), LAMMPS (scripts/peers/lammps-column.sh). The CI path (scripts/test.sh) never asks for them.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev      # Eigen 3.4: small fixed-size linear algebra, QR
  libgsl-dev         # GSL 2.7: root bracketing (bouncing-ball impacts), minimisers
  libboost-dev       # Boost 1.74 headers incl. Odeint
  libcgal-dev        # CGAL 5.5: kd-tree range counting (dimensions)
  catch2             # Catch2 2.13 (v2) test framework
  libcli11-dev       # CLI11: command line
  libtomlplusplus-dev # toml++: case files
  libginac-dev        # GiNaC: symbolic Jacobians of user equation files (lib/usersys)
  gnuplot-nox        # --plot pictures (pngcairo terminal)
  clang              # libFuzzer targets (fuzz/, preset fuzz; clang 14 ships libFuzzer)
  libbenchmark-dev   # Google Benchmark (benchmarks only)
  auto-07p gfortran  # AUTO-07p continuation peer check (it compiles Fortran equation files)
  libopenmpi-dev openmpi-bin  # Open MPI 4.1: mpirun sweeps and scans over ranks (docs/scaling.md)
)

if [ "${1:-}" = "--peers" ]; then
  packages+=(
    python3-scipy      # SciPy solve_ivp peer (scripts/peers/scipy_lorenz.py)
    xppaut             # XPPAUT batch-mode peer (scripts/peers/xppaut-lorenz.sh)
    lammps             # LAMMPS granular peer of the DEM (scripts/peers/lammps-column.sh, docs/performance.md)
  )
elif [ $# -gt 0 ]; then
  echo "setup-deps: unknown option '$1'; allowed: --peers" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup-deps: done"
