#!/usr/bin/env bash
# A one-node Slurm cluster on localhost, for tests and for trying
# `soccerbiped-eval run --launcher slurm` on one machine:
#   local-cluster.sh start DIR   # munged, slurmctld, slurmd; waits until the node is idle
#   local-cluster.sh stop DIR    # stops them (by the PIDs in DIR), leaves DIR
# then `export SLURM_CONF=DIR/slurm.conf` for sbatch, squeue, sinfo.
# Everything lives in DIR (the munge key and socket in a /tmp directory DIR
# names): its own key and socket, state, spool, logs and ports (PORT_BASE,
# default 16817 and 16818), so it cannot clash with a system munged or slurmd. Needs root and Debian's slurmctld, slurmd, slurm-client, munge.
# No cgroups (containers rarely have them): linuxproc process tracking, no task plugin.
set -euo pipefail

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
action=$1
mkdir -p "$2"
dir=$(cd "$2" && pwd)
conf=$dir/slurm.conf
port_base=${PORT_BASE:-16817}

need() { command -v "$1" >/dev/null || { echo "$0: $1 not found (install Debian's slurmctld slurmd slurm-client munge)" >&2; exit 2; }; }

write_conf() {
  # The node's hardware as slurmd sees it, without its name and memory (set below).
  local hw mem_kib
  hw=$(slurmd -C | head -n1 | tr ' ' '\n' | grep -Ev '^(NodeName|RealMemory)=' | tr '\n' ' ')
  mem_kib=$(awk '/^MemTotal:/ {print $2}' /proc/meminfo)
  cat > "$conf" <<CONF
ClusterName=soccerbiped
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_dir/munge.socket
SlurmctldPort=$port_base
SlurmdPort=$((port_base + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0
MailProg=/bin/true
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 $hw RealMemory=$((mem_kib / 1024 * 9 / 10))
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
}

# munged refuses a socket unless every directory above it lets all users in,
# which DIR's parents need not (mktemp -d makes 0700): its files live in a
# directory of their own under /tmp, named in DIR/munge-dir.
start_munge() {
  local m
  m=$(mktemp -d /tmp/soccerbiped-munge.XXXXXX)
  chmod 0711 "$m"
  echo "$m" > "$dir/munge-dir"
  head -c 1024 /dev/urandom > "$m/munge.key"
  chmod 0400 "$m/munge.key"
  munged --key-file="$m/munge.key" --socket="$m/munge.socket" \
    --pid-file="$m/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$m/munged.seed"
}

wait_idle() {
  local state
  for _ in $(seq 1 300); do
    state=$(SLURM_CONF=$conf sinfo -h -n localhost -o %T 2>/dev/null || true)
    case $state in idle*) return 0 ;; esac
    sleep 0.1
  done
  echo "$0: the node did not become idle in 30 s (state '${state:-none}'); logs in $dir/log" >&2
  exit 1
}

stop_pid_file() {
  local file=$1 pid
  [ -f "$file" ] || return 0
  pid=$(cat "$file")
  if [ -n "$pid" ] && kill "$pid" 2>/dev/null; then
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  fi
  rm -f "$file"
}

case $action in
  start)
    for c in munged slurmctld slurmd sinfo sbatch squeue; do need "$c"; done
    mkdir -p "$dir/state" "$dir/spool" "$dir/log"
    start_munge
    munge_dir=$(cat "$dir/munge-dir")
    write_conf
    slurmctld -f "$conf"
    slurmd -f "$conf" -N localhost
    wait_idle
    echo "local Slurm cluster up: export SLURM_CONF=$conf"
    ;;
  stop)
    stop_pid_file "$dir/slurmd.pid"
    stop_pid_file "$dir/slurmctld.pid"
    if [ -f "$dir/munge-dir" ]; then
      munge_dir=$(cat "$dir/munge-dir")
      stop_pid_file "$munge_dir/munged.pid"
      case $munge_dir in /tmp/soccerbiped-munge.*) rm -rf "$munge_dir" ;; esac
      rm -f "$dir/munge-dir"
    fi
    ;;
  *) usage ;;
esac
