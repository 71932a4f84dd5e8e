#!/bin/bash
# SPDX-License-Identifier: MIT
# The same sweep as a Slurm job array of 16 independent single-process shards (no MPI), then
# one dependent job that merges them into the file one run would write (docs/scaling.md):
#   jid=$(sbatch --parsable scripts/cluster/sweep-array.slurm)
#   sbatch --dependency=afterok:$jid scripts/cluster/merge.slurm
# A failed shard is rerun alone: sbatch --array=7 scripts/cluster/sweep-array.slurm
#SBATCH --job-name=tapdyn-shard
#SBATCH --array=1-16
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=00:30:00
set -euo pipefail
n=${SLURM_ARRAY_TASK_COUNT:-16}
tapdyn sweep --system com-map --param gamma=0:65:1300 --ic 1,0.5 --random-ics 3 --seed 1 \
  --transient 5000 --record 100 --lyapunov --lyapunov-iterations 5000 --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$n" -o "part$SLURM_ARRAY_TASK_ID.dat"
