#!/bin/bash
# One shard of a hallway sweep per array task. Submit with submit.sh, or:
#   sbatch --array=0-7 scripts/slurm/sweep.sbatch SWEEP.json OUT
# Task K of N runs `hallway sweep SWEEP.json --out OUT/shard-K --shard K/N`,
# using the task's CPUs for its cases. OUT must be on a filesystem every
# node shares. A shard that is cut short (time limit, preemption) resumes
# where it stopped when the same array task runs again.
#SBATCH --job-name=hallway-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=hallway-sweep-%A_%a.out
set -euo pipefail
if [ $# -ne 2 ]; then echo "usage: sbatch --array=0-(N-1) sweep.sbatch SWEEP.json OUT" >&2; exit 2; fi
sweep=$1
out=$2
hallway=${HALLWAY:-hallway}
: "${SLURM_ARRAY_TASK_ID:?run as a job array (sbatch --array=0-(N-1))}"
shards=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
mkdir -p "$out"
exec "$hallway" sweep "$sweep" --out "$out/shard-$SLURM_ARRAY_TASK_ID" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --timeout "${HALLWAY_SWEEP_TIMEOUT:-120}"
