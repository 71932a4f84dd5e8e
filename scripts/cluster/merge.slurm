#!/bin/bash
# SPDX-License-Identifier: MIT
# Joins the shards of sweep-array.slurm (any order; merge checks that 1..N are all there once).
#SBATCH --job-name=tapdyn-merge
#SBATCH --ntasks=1
#SBATCH --time=00:05:00
set -euo pipefail
tapdyn merge -o sweep.dat part*.dat
