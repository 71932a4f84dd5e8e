#!/bin/bash
# SPDX-License-Identifier: MIT
# One MPI job: the demo's com-map sweep over 4 nodes x 32 ranks, 1 OpenMP thread per rank.
# Rank 0 writes sweep.dat, byte-identical to the single-process run (docs/scaling.md).
# Resubmit the same script with RESUME=1 after a node failure or time limit: the finished
# chunks in sweep.dat.chunks/ are verified and reused.
#SBATCH --job-name=tapdyn-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
set -euo pipefail
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
resume=()
if [ "${RESUME:-0}" = 1 ]; then resume=(--resume); fi
# mpirun reads the allocation from Slurm; `srun --mpi=pmix tapdyn ...` works the same way.
mpirun --bind-to core tapdyn sweep --system com-map --param gamma=0:65:1300 --ic 1,0.5 --random-ics 3 --seed 1 \
  --transient 5000 --record 100 --lyapunov --lyapunov-iterations 5000 --threads "$OMP_NUM_THREADS" \
  -o sweep.dat "${resume[@]}"
