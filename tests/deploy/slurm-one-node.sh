#!/usr/bin/env bash
# A private one-node Slurm cluster on this machine, for trying
# deploy/slurm/neuroaction.sbatch without a real cluster (the Slurm test uses it).
#
#   tests/deploy/slurm-one-node.sh start DIR CTLD_PORT SLURMD_PORT
#   SLURM_CONF=DIR/slurm.conf sbatch ...
#   tests/deploy/slurm-one-node.sh stop DIR
#
# No systemd: start puts a munged with its own key and socket, slurmctld and
# slurmd in DIR (configuration, state, spool, logs, PIDs in DIR/pids), the node
# line from `slurmd -C` with NodeAddr=127.0.0.1, and returns once the node is
# idle. stop cancels every job, then stops each daemon start started, by its
# PID. Needs root (slurmd launches jobs as their user; munged runs as munge).
set -euo pipefail

usage() { echo "usage: $0 start DIR CTLD_PORT SLURMD_PORT | stop DIR" >&2; exit 2; }
[ $# -ge 2 ] || usage
action=$1
dir=$(realpath -m "$2")

# Starts a daemon in the foreground of its own session and records its PID.
spawn() {
  local name=$1; shift
  setsid "$@" >>"$dir/log/$name.out" 2>&1 </dev/null &
  echo "$name $!" >>"$dir/pids"
}

# A PID names a live process (a zombie waiting for its reaper is not).
alive() {
  local state
  state=$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null) || return 1
  [ -n "$state" ] && [ "$state" != Z ]
}

start() {
  local ctld_port=$1 slurmd_port=$2
  for tool in munged slurmctld slurmd sinfo setpriv; do
    command -v "$tool" >/dev/null || { echo "$0: $tool is not installed (deploy/install-deps.sh)" >&2; exit 1; }
  done
  # A Unix socket's path has at most 107 bytes.
  if [ ${#dir} -gt 80 ]; then
    echo "$0: DIR $dir is too long for munged's socket path (at most 80 characters)" >&2
    exit 2
  fi
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 755 "$dir"
  : >"$dir/pids"
  # munged insists: key readable by munge alone, socket folder not writable by others.
  head -c 1024 /dev/urandom >"$dir/munge/munge.key"
  chown -R munge:munge "$dir/munge"
  chmod 755 "$dir/munge"
  chmod 400 "$dir/munge/munge.key"
  spawn munged setpriv --reuid munge --regid munge --clear-groups \
    munged --foreground --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --log-file="$dir/munge/munged.log" --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed"
  for _ in $(seq 100); do [ -S "$dir/munge/munge.socket" ] && break; sleep 0.05; done
  [ -S "$dir/munge/munge.socket" ] || { echo "$0: munged did not start, see $dir/log/munged.out" >&2; exit 1; }

  local node
  node=$(slurmd -C | head -n 1)
  cat >"$dir/slurm.conf" <<CONF
ClusterName=neuroaction-test
SlurmctldHost=$(hostname)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerParameters=bf_interval=1
MpiDefault=none
ReturnToService=2
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  spawn slurmctld slurmctld -D -i -f "$dir/slurm.conf"
  spawn slurmd slurmd -D -f "$dir/slurm.conf"
  for _ in $(seq 200); do
    if SLURM_CONF=$dir/slurm.conf sinfo -h -o %T 2>/dev/null | grep -qx idle; then return 0; fi
    sleep 0.05
  done
  echo "$0: the node did not become idle in 10 s, see $dir/log/" >&2
  exit 1
}

stop() {
  [ -f "$dir/pids" ] || return 0
  if [ -f "$dir/slurm.conf" ]; then
    export SLURM_CONF=$dir/slurm.conf
    scancel --full --quiet --user=root 2>/dev/null || true
    for _ in $(seq 100); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  # All at once (each takes 1-2 s to shut down), then wait for every one.
  local name pid
  while read -r name pid; do kill -TERM "$pid" 2>/dev/null || true; done <"$dir/pids"
  while read -r name pid; do
    for _ in $(seq 100); do alive "$pid" || break; sleep 0.05; done
    if alive "$pid"; then
      echo "$0: $name (pid $pid) ignored SIGTERM for 5 s, killing it" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  done <"$dir/pids"
  rm -f "$dir/pids"
}

case $action in
  start) [ $# -eq 4 ] || usage; start "$3" "$4" ;;
  stop) [ $# -eq 2 ] || usage; stop ;;
  *) usage ;;
esac
