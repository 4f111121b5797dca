#!/usr/bin/env bash
# A private Slurm cluster for the tests: one node on 127.0.0.1, munge with a key of its own,
# slurmctld and slurmd on free ports, as root or as a plain user.
#
#   scripts/slurm-cluster.sh start DIR   # writes DIR/env (SLURM_CONF=...), waits for the node
#   scripts/slurm-cluster.sh stop DIR    # cancels every job, waits for an empty queue, stops
#                                        # the daemons and removes DIR
#   scripts/slurm-cluster.sh programs    # exit 1 (and why on stderr) when a program is missing
#
# Config, key and logs are in DIR; the spool and state are in a short folder under /tmp named
# in DIR/root, because slurmd's unix sockets live in the spool and their paths may not exceed
# 108 bytes (a build folder can be deeper than that). Clients find the cluster through
# SLURM_CONF in DIR/env. Without the programs start exits 3, or with
# PAIRLAB_SLURM_ALLOW_MISSING=1 writes the reason to DIR/env as PAIRLAB_TEST_SLURM_UNAVAILABLE
# and exits 0, so the tests that need the cluster skip saying why.
set -euo pipefail

readonly daemons=(slurmctld slurmd munged)
readonly clients=(sbatch squeue scancel sinfo)

missing_program() {
  local p
  for p in "${daemons[@]}" "${clients[@]}"; do
    if ! command -v "$p" >/dev/null && [[ ! -x "/usr/sbin/$p" ]]; then
      echo "$p"
      return 0
    fi
  done
  return 1
}

program() {
  command -v "$1" 2>/dev/null || echo "/usr/sbin/$1"
}

# A free port other than $1 (the one already chosen, not listening yet).
free_port() {
  local port
  for _ in $(seq 1 200); do
    port=$((20000 + RANDOM % 40000))
    if [[ "$port" != "${1:-}" ]] && ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return 0
    fi
  done
  echo "slurm-cluster: no free port found on 127.0.0.1" >&2
  return 1
}

# Waits up to $1 seconds for the command after it to succeed.
wait_until() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < deadline)) || return 1
    sleep 0.1
  done
}

node_is_idle() {
  [[ "$(sinfo -h -N -o %t 2>/dev/null)" == idle ]]
}

queue_is_empty() {
  local jobs
  jobs=$(squeue -h -o %i) || return 1
  [[ -z "$jobs" ]]
}

pid_is_gone() {
  ! kill -0 "$1" 2>/dev/null
}

write_config() {
  local dir=$1 root=$2 user=$3 ctld_port=$4 slurmd_port=$5 cpus
  cpus=$(nproc)
  cat >"$dir/slurm.conf" <<EOF
# Written by scripts/slurm-cluster.sh for the tests: one node on 127.0.0.1.
ClusterName=pairlab
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$root/munge.socket
StateSaveLocation=$root/state
SlurmdSpoolDir=$root/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# Without these the daemons listen on every address of the machine.
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
# No mail server, no cgroups, no accounting on a test machine.
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
# One task per core, so an array's tasks run side by side.
SchedulerType=sched/backfill
# Look for work every second, not every 30-60 s: a test waits on each free core.
SchedulerParameters=bf_interval=1,sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
MinJobAge=2
SlurmdParameters=config_overrides
NodeName=pairlab-node NodeAddr=127.0.0.1 NodeHostname=$(hostname -s) Sockets=1 CoresPerSocket=$cpus ThreadsPerCore=1 State=UNKNOWN
PartitionName=pairlab Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
  local dir=$1 missing
  if missing=$(missing_program); then
    local reason="the Slurm and munge programs are not installed ($missing is missing; scripts/install-deps.sh installs slurm-wlm and munge)"
    echo "slurm-cluster: $reason" >&2
    if [[ "${PAIRLAB_SLURM_ALLOW_MISSING:-0}" == "1" ]]; then
      mkdir -p "$dir"
      echo "PAIRLAB_TEST_SLURM_UNAVAILABLE=$reason" >"$dir/env"
      exit 0
    fi
    exit 3
  fi
  if [[ -d "$dir" ]]; then stop "$dir" >/dev/null 2>&1 || true; fi
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  local root user
  root=$(mktemp -d /tmp/pls.XXXXXX)
  echo "$root" >"$dir/root"
  user=$(id -un)
  mkdir -p "$root/state" "$root/spool" "$root/munge"
  chmod 700 "$root/munge"

  # munge: a key of our own, its socket in the short folder; --force because as root it
  # would refuse a key and folders it does not consider its own.
  head -c 1024 /dev/urandom >"$dir/munge.key"
  chmod 400 "$dir/munge.key"
  "$(program munged)" --force --key-file="$dir/munge.key" --socket="$root/munge.socket" \
    --pid-file="$dir/munged.pid" --seed-file="$root/munge/seed" --log-file="$dir/munged.log" \
    >>"$dir/start.log" 2>&1 || {
    cat "$dir/munged.log" "$dir/start.log" >&2 2>/dev/null
    exit 1
  }

  local ctld_port slurmd_port
  ctld_port=$(free_port)
  slurmd_port=$(free_port "$ctld_port")
  write_config "$dir" "$root" "$user" "$ctld_port" "$slurmd_port"
  export SLURM_CONF="$dir/slurm.conf"
  # -c: a fresh cluster, no state from an earlier one.
  "$(program slurmctld)" -c >>"$dir/start.log" 2>&1
  "$(program slurmd)" -N pairlab-node >>"$dir/start.log" 2>&1
  if ! wait_until 60 node_is_idle; then
    echo "slurm-cluster: the node did not come up within 60 s" >&2
    tail -n 20 "$dir/slurmctld.log" "$dir/slurmd.log" "$dir/start.log" >&2 2>/dev/null || true
    exit 1
  fi
  echo "SLURM_CONF=$dir/slurm.conf" >"$dir/env"
  echo "SLURM_CONF=$dir/slurm.conf"
}

# Each daemon takes a second or two to stop: signal all of them, then wait for each.
stop_daemons() {
  local dir=$1 pidfile pid pids=()
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"; do
    pid=$(cat "$pidfile" 2>/dev/null || true)
    [[ -n "$pid" ]] && kill -TERM "$pid" 2>/dev/null && pids+=("$pid")
  done
  for pid in "${pids[@]}"; do
    wait_until 30 pid_is_gone "$pid" || kill -KILL "$pid" 2>/dev/null || true
  done
}

stop() {
  local dir=$1 root
  [[ -d "$dir" ]] || return 0
  root=$(cat "$dir/root" 2>/dev/null || true)
  if [[ -f "$dir/slurm.conf" && -f "$dir/slurmctld.pid" ]]; then
    export SLURM_CONF="$dir/slurm.conf"
    # Running jobs outlive the daemons: cancel them and wait for their end first.
    local jobs
    jobs=$(squeue -h -o %i 2>/dev/null || true)
    if [[ -n "$jobs" ]]; then
      # shellcheck disable=SC2086
      scancel $jobs 2>/dev/null || true
      wait_until 60 queue_is_empty || echo "slurm-cluster: jobs still queued at stop" >&2
    fi
  fi
  stop_daemons "$dir"
  [[ -n "$root" && "$root" == /tmp/pls.* ]] && rm -rf "$root"
  rm -rf "$dir"
}

case "${1:-}" in
  start) start "${2:?usage: slurm-cluster.sh start DIR}" ;;
  stop) stop "${2:?usage: slurm-cluster.sh stop DIR}" ;;
  programs)
    if missing=$(missing_program); then
      echo "slurm-cluster: $missing is not installed" >&2
      exit 1
    fi
    ;;
  *)
    echo "usage: slurm-cluster.sh start|stop DIR, or slurm-cluster.sh programs" >&2
    exit 2
    ;;
esac
