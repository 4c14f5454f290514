#!/usr/bin/env bash
# A single-node Slurm on this machine, from Debian's slurm-wlm and munge, for testing
# `lnslab eval --slurm` for real. Needs root (slurmd runs jobs as their submitters).
#   scripts/slurm-local.sh start   munged (as user munge, the packaged key), slurmctld and slurmd
#                                  on 127.0.0.1, no accounting; prints the SLURM_CONF to export
#   scripts/slurm-local.sh stop    stops the daemons it started (by their pid files)
# Everything (configuration, state, spool, sockets, logs) lives in $LNSLAB_SLURM_DIR (default
# /tmp/lnslab-slurm); the daemons listen on free ports, so a system Slurm is left alone.
set -euo pipefail

dir="${LNSLAB_SLURM_DIR:-/tmp/lnslab-slurm}"

# The pids in the daemons' pid files, one per line.
started_pids() {
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -s "$f" ] && cat "$f"
  done
  return 0
}

stop() {
  local pid
  for pid in $(started_pids); do
    kill "$pid" 2>/dev/null || true
  done
  for pid in $(started_pids); do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -f "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"
}

# A TCP port on 127.0.0.1 nobody listens on, from $1 upwards.
free_port() {
  local port="$1"
  while (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; do port=$((port + 1)); done
  echo "$port"
}

start() {
  if [ "$(id -u)" -ne 0 ]; then echo "slurm-local: needs root" >&2; exit 1; fi
  for tool in munged slurmctld slurmd sbatch scontrol; do
    command -v "$tool" >/dev/null || { echo "slurm-local: $tool missing (scripts/install-deps.sh slurm)" >&2; exit 1; }
  done
  [ -r /etc/munge/munge.key ] || { echo "slurm-local: /etc/munge/munge.key missing" >&2; exit 1; }
  stop
  rm -rf "$dir"
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
  chown munge:munge "$dir/munge"
  chmod 0755 "$dir" "$dir/munge"
  runuser -u munge -- test -w "$dir/munge" ||
    { echo "slurm-local: user munge cannot reach $dir (a parent folder is private?)" >&2; exit 1; }
  runuser -u munge -- munged --socket="$dir/munge/munge.socket" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" --key-file=/etc/munge/munge.key

  local ctld_port node
  ctld_port="$(free_port 16817)"
  node="$(slurmd -C | head -1)"
  cat >"$dir/slurm.conf" <<EOF
ClusterName=lnslab
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$(free_port $((ctld_port + 1)))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld
  slurmd
  # Ready once the node accepts jobs.
  for _ in $(seq 100); do
    if sinfo -h -o '%t' 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then
      echo "export SLURM_CONF=$SLURM_CONF"
      return 0
    fi
    sleep 0.2
  done
  echo "slurm-local: the node did not come up; logs in $dir" >&2
  sinfo >&2 || true
  stop
  exit 1
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  *) echo "usage: $0 start|stop" >&2; exit 2 ;;
esac
