#!/usr/bin/env bash
# The two cluster modes through a real Slurm (docs/protocol.md "Campaigns on
# a cluster"): a one-node cluster on this machine (munged, slurmctld and
# slurmd on localhost from a private slurm.conf in DIR; proctrack/linuxproc,
# no cgroups), started here and stopped on exit, and the project's own batch
# scripts run through it on the tiny campaign:
#   1. validation/cluster/campaign-array.sbatch as `sbatch --array`, then the
#      gather;
#   2. validation/cluster/campaign-mpi.sbatch (srun --mpi=pmix, 2 ranks);
# each with every replica's files byte for byte those of one process.
# Needs root (the daemons) and Debian's slurm-wlm and munge (ci/install-deps):
# without them it exits 77, which ctest reports as skipped.
#   bash campaign_slurm.sh GRANREF SOURCE_DIR DIR
set -euo pipefail
G="$1"
S="$2"
D="$3"
if [ "$(id -u)" -ne 0 ] || ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
  echo "SKIP: a one-node Slurm needs root and slurm-wlm and munge installed"
  exit 77
fi
source "$(dirname "$0")/campaign_common.sh"
C="$D/slurm"
mkdir -p "$C/state" "$C/spool"
host=$(hostname)
cat > "$C/slurm.conf" <<CONF
ClusterName=granref-test
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$C/state
SlurmdSpoolDir=$C/spool
SlurmctldPidFile=$C/slurmctld.pid
SlurmdPidFile=$C/slurmd.pid
SlurmctldLogFile=$C/slurmctld.log
SlurmdLogFile=$C/slurmd.log
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=2 RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$C/slurm.conf"
started_munge=""
stop() {  # every daemon this script started, each waited for (a cluster left running would hold the ports)
  local pids=()
  for f in "$C/slurmd.pid" "$C/slurmctld.pid"; do [ -e "$f" ] && pids+=("$(cat "$f")"); done
  [ -z "$started_munge" ] || pids+=("$started_munge")
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for _ in $(seq 100); do
    local alive=0
    for p in "${pids[@]}"; do [ -d "/proc/$p" ] && [ "$(cut -d' ' -f3 "/proc/$p/stat" 2>/dev/null)" != Z ] && alive=1; done
    [ $alive = 0 ] && return 0
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
}
trap stop EXIT
logs() { tail -n 20 "$C"/slurmctld.log "$C"/slurmd.log 2>/dev/null || true; }
if ! munge -n > /dev/null 2>&1; then
  mkdir -p /run/munge && chown munge:munge /run/munge
  runuser -u munge -- /usr/sbin/munged
  started_munge=$(pgrep -n -u munge munged)
fi
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 300); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.1
done
sinfo -h -o %T 2>/dev/null | grep -q idle || { logs; fail "the one-node Slurm did not come up"; }

R="$D/run"
"$G" campaign "$D/case.toml" -o "$R" > "$D/one.log"
mv "$R" "$D/one"

# 1. the job array
"$G" campaign "$D/case.toml" -o "$R" --plan > /dev/null
n=$(wc -l < "$R/tasks.txt")
sbatch --wait --quiet --array=0-$((n - 1)) -o "$D/array-%a.out" "$S/validation/cluster/campaign-array.sbatch" "$R" ||
  { cat "$D"/array-*.out; logs; fail "the array job failed"; }
"$G" campaign "$D/case.toml" -o "$R" > "$D/gather.log"
grep -q "0 run now, $n already done" "$D/gather.log" || fail "the gather after the array: $(cat "$D/gather.log")"
same_replicas "$D/one" "$R"
same_runs "$D/one/manifest.json" "$R/manifest.json"
rm -rf "$R"

# 2. MPI ranks started by srun (only with a granref built with MPI)
if "$G" --version 2>/dev/null | grep -q "MPI campaigns: on"; then
  PATH="$(dirname "$G"):$PATH" sbatch --wait --quiet --ntasks=2 -o "$D/mpi.out" "$S/validation/cluster/campaign-mpi.sbatch" \
    "$D/case.toml" "$R" || { cat "$D/mpi.out"; logs; fail "the MPI job failed"; }
  grep -q "campaign over 2 ranks: 1 slips, 3 replicas (3 run now on the ranks" "$D/mpi.out" || fail "srun: $(cat "$D/mpi.out")"
  same_replicas "$D/one" "$R"
  same_runs "$D/one/manifest.json" "$R/manifest.json"
  echo "a one-node Slurm: the array and srun's MPI ranks give the same bytes as one process"
else
  echo "a one-node Slurm: the array gives the same bytes as one process (granref built without MPI: no srun test)"
fi
