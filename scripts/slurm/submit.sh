#!/bin/bash
# Submits a sweep to Slurm: an array of N shard tasks, then a merge job that
# runs once every task has ended. Prints the two job ids.
#   scripts/slurm/submit.sh SWEEP.json OUT N [merge flags]
# Environment: HALLWAY (the binary, default `hallway` on PATH),
# HALLWAY_SWEEP_TIMEOUT (seconds per case, default 120), SBATCH_FLAGS
# (extra sbatch flags for both jobs, e.g. "--partition=cpu --cpus-per-task=4").
set -euo pipefail
if [ $# -lt 3 ]; then echo "usage: submit.sh SWEEP.json OUT N [merge flags]" >&2; exit 2; fi
here=$(cd "$(dirname "$0")" && pwd)
sweep=$(realpath "$1")
mkdir -p "$2"
out=$(realpath "$2")
n=$3
shift 3
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_FLAGS:-} --chdir="$out" --export=ALL --array=0-$((n - 1)) "$here/sweep.sbatch" "$sweep" "$out")
array=${array%%;*}
# afterany: the merge runs even when a task failed; its summary counts the
# cases it found ("cases"), so a missing shard shows (rerun it: it resumes).
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_FLAGS:-} --chdir="$out" --export=ALL --dependency=afterany:"$array" "$here/merge.sbatch" "$out" "$@")
merge=${merge%%;*}
echo "$array $merge"
