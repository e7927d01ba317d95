#!/bin/bash
# The summary of every shard of a sweep: run after the array job (submit.sh
# makes it depend on it). Writes OUT/summary.json and OUT/summary.txt; extra
# arguments go to `hallway sweep merge` (e.g. --no-timing).
#SBATCH --job-name=hallway-sweep-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=hallway-sweep-merge-%j.out
set -euo pipefail
if [ $# -lt 1 ]; then echo "usage: sbatch merge.sbatch OUT [merge flags]" >&2; exit 2; fi
out=$1
shift
hallway=${HALLWAY:-hallway}
exec "$hallway" sweep merge "$out"/shard-* --out "$out/summary.json" "$@"
