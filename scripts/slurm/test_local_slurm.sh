#!/bin/bash
# The Slurm scripts for real, on this machine only: installs Debian's
# slurm-wlm and munge if missing, starts munged, slurmctld and slurmd on
# 127.0.0.1 with a configuration of its own (a scratch folder, its own
# ports and munge socket; nothing under /etc is changed), submits the small
# example sweep as 4 shards plus the merge job (submit.sh), waits, checks
# that the merged summary equals the single-process run's, and stops every
# daemon it started.
#   scripts/slurm/test_local_slurm.sh path/to/hallway [SWEEP.json]
# Registered as the CTest slow-slurm.local_sweep. Needs root (apt-get and
# the daemons); exits 0 when the summaries are identical.
set -euo pipefail
if [ $# -lt 1 ]; then echo "usage: test_local_slurm.sh HALLWAY [SWEEP.json]" >&2; exit 2; fi
hallway=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
sweep=$(realpath "${2:-$here/../../tools/sweep/examples/small.json}")
ctld_port=${HALLWAY_SLURMCTLD_PORT:-16817}
slurmd_port=${HALLWAY_SLURMD_PORT:-16818}
say() { echo "test_local_slurm: $*" >&2; }

if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
  say "installing slurm-wlm and munge (Debian packages)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y --no-install-recommends slurm-wlm munge >/dev/null || { apt-get update >/dev/null && apt-get install -y --no-install-recommends slurm-wlm munge >/dev/null; }
fi

work=$(mktemp -d /tmp/hallway-slurm.XXXXXX)
chmod 755 "$work"
pids=()
cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  if [ "$status" -eq 0 ]; then rm -rf "$work"; else say "kept $work (logs in $work/log)"; fi
  exit "$status"
}
trap cleanup EXIT INT TERM

mkdir -p "$work"/{log,state,spool,run,munge,out}
chmod 700 "$work/munge"
# munge: our own key and socket.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --foreground --force --socket="$work/munge/munge.sock" --key-file="$work/munge/munge.key" \
  --pid-file="$work/run/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/munge/munge.seed" \
  >"$work/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$work/munge/munge.sock" ] && break; sleep 0.1; done
[ -S "$work/munge/munge.sock" ] || { say "munged did not start"; cat "$work/log/munged.log" >&2; exit 1; }

cpus=$(nproc)
cat > "$work/slurm.conf" <<CONF
ClusterName=hallwaytest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
CONF
export SLURM_CONF="$work/slurm.conf"

slurmctld -D -c -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 120); do
  state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
if [ "${state:-}" != "idle" ]; then
  say "the node did not come up (state '${state:-}')"
  tail -n 20 "$work"/log/slurm*.log "$work"/log/*.out >&2 || true
  exit 1
fi
say "slurmctld and slurmd up on 127.0.0.1:$ctld_port/$slurmd_port"

# The sweep as 4 shards and the dependent merge.
read -r array merge < <(HALLWAY="$hallway" HALLWAY_SWEEP_TIMEOUT=60 "$here/submit.sh" "$sweep" "$work/out/slurm" 4 --no-timing)
say "submitted array job $array and merge job $merge"
for _ in $(seq 1200); do
  if ! squeue -h -j "$array,$merge" 2>/dev/null | grep -q .; then break; fi
  sleep 0.5
done
if squeue -h -j "$array,$merge" 2>/dev/null | grep -q .; then say "jobs still queued or running after 10 minutes"; squeue >&2; exit 1; fi
[ -f "$work/out/slurm/summary.json" ] || { say "the merge job wrote no summary"; cat "$work"/out/slurm/*.out >&2 || true; exit 1; }
for k in 0 1 2 3; do [ -s "$work/out/slurm/shard-$k/results.jsonl" ] || { say "shard $k wrote no results"; exit 1; }; done

# The same sweep in one process.
"$hallway" sweep "$sweep" --out "$work/out/single" --timeout 60 >/dev/null
"$hallway" sweep merge "$work/out/single" --out "$work/out/single-summary.json" --no-timing >/dev/null
if cmp "$work/out/slurm/summary.json" "$work/out/single-summary.json"; then
  say "PASS: the 4-shard Slurm summary equals the single-process run's: $(head -n 1 "$work/out/slurm/summary.txt")"
  cat "$work/out/slurm/summary.txt"
else
  say "FAIL: summaries differ"
  diff "$work/out/slurm/summary.json" "$work/out/single-summary.json" >&2 || true
  exit 1
fi
