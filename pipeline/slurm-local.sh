#!/usr/bin/env bash
# slurm-local.sh start [DIR] | stop [DIR] | env [DIR] — a one-node SLURM
# cluster on localhost, for the tests and for trying SLURM=1 on one machine.
#
#   eval "$(pipeline/slurm-local.sh start)"     # prints export SLURM_CONF=DIR/slurm.conf
#   make SCENE=tiny SLURM=1 -j4 figures
#   pipeline/slurm-local.sh stop                # DIR from $SLURM_CONF
#
# start writes DIR/slurm.conf (DIR: a new folder under $TMPDIR unless
# given), starts slurmctld and slurmd as this user's daemons (auth/none:
# nothing but this machine can reach them; no munge, no cgroups, no
# accounting), and waits until `sinfo` shows the node idle.  Run again on
# the same DIR, it starts whichever of the two is not running (a stopped
# controller, say).  stop ends exactly the daemons whose pid files are in
# DIR, and removes DIR.  Installs nothing: `WITH_SLURM=1
# pipeline/install-deps.sh` does (Debian: slurmctld slurmd slurm-client).
# Ports: the first free pair from 16817/16818 up (SLURM_LOCAL_PORT sets the
# first).  CPUs: SLURM_LOCAL_CPUS (default: nproc).
# Exit: 0 ok, 2 usage, 3 SLURM not installed, 1 a daemon did not come up
# (the last lines of its log are printed).
set -u
me=slurm-local.sh
marker=.jamfric-slurm-local
usage() { echo "usage: pipeline/slurm-local.sh start [DIR] | stop [DIR] | env [DIR]" >&2; exit 2; }
[ $# -ge 1 ] || usage
cmd=$1 dir=${2:-}

# The folder: given, else that of $SLURM_CONF (stop, env), else new (start).
if [ -z "$dir" ] && [ -n "${SLURM_CONF:-}" ] && [ -f "$(dirname "$SLURM_CONF")/$marker" ]; then
  dir=$(dirname "$SLURM_CONF")
fi

# alive PIDFILE NAME: the pid in PIDFILE is a running NAME (not a reused pid).
# (/proc/PID/stat: "PID (COMM) STATE ..."; a zombie, Z, is not running.)
alive() {
  local pid st comm state
  pid=$(cat "$1" 2>/dev/null) || return 1
  [ -n "$pid" ] && read -r st < "/proc/$pid/stat" 2>/dev/null || return 1
  comm=${st#*(} comm=${comm%%)*} state=${st##*) } state=${state%% *}
  [ "$state" != Z ] || return 1
  case $comm in "$2"*) return 0 ;; *) return 1 ;; esac
}
# port_free N: nothing listens on 127.0.0.1:N.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
tail_log() { [ -f "$1" ] && { echo "--- last lines of $1:"; tail -n 15 "$1"; } >&2; }

stop_daemon() {   # stop_daemon NAME: TERM, then KILL after 10 s
  local pf=$dir/$1.pid pid k
  alive "$pf" "$1" || { rm -f "$pf"; return 0; }
  pid=$(cat "$pf")
  kill -TERM "$pid" 2>/dev/null
  for ((k = 0; k < 100; k++)); do
    alive "$pf" "$1" || break
    sleep 0.1
  done
  if alive "$pf" "$1"; then
    echo "$me: $1 (pid $pid) did not stop on TERM within 10 s: KILL" >&2
    kill -KILL "$pid" 2>/dev/null
    sleep 0.2
  fi
  rm -f "$pf"
}

case $cmd in
start)
  for prog in slurmctld slurmd sinfo sbatch; do
    command -v "$prog" > /dev/null || {
      echo "$me: $prog not found: install SLURM with WITH_SLURM=1 bash pipeline/install-deps.sh" \
           "(Debian: slurmctld slurmd slurm-client)" >&2
      exit 3
    }
  done
  if [ -z "$dir" ]; then
    dir=$(mktemp -d "${TMPDIR:-/tmp}/slurm-local.XXXXXX") || exit 1
  fi
  mkdir -p "$dir/ctld" "$dir/d" || exit 1
  dir=$(cd "$dir" && pwd)
  touch "$dir/$marker"
  conf=$dir/slurm.conf
  if [ ! -f "$conf" ]; then
    port=${SLURM_LOCAL_PORT:-16817}
    while ! port_free "$port" || ! port_free $((port + 1)); do port=$((port + 2)); done
    user=$(id -un)
    cpus=${SLURM_LOCAL_CPUS:-$(nproc)}
    cat > "$conf" <<EOF
# written by pipeline/slurm-local.sh: a one-node cluster on localhost
ClusterName=jamfriclocal
SlurmctldHost=localhost
AuthType=auth/none
CredType=cred/none
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/ctld
SlurmdSpoolDir=$dir/d
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
MinJobAge=4
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
KillWait=10
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  fi
  export SLURM_CONF=$conf
  if ! alive "$dir/slurmctld.pid" slurmctld; then
    slurmctld -f "$conf" || { echo "$me: slurmctld did not start" >&2; tail_log "$dir/slurmctld.log"; exit 1; }
  fi
  if ! alive "$dir/slurmd.pid" slurmd; then
    slurmd -f "$conf" -N localhost || { echo "$me: slurmd did not start" >&2; tail_log "$dir/slurmd.log"; exit 1; }
  fi
  # until the node is idle (30 s at most); a node that was down is resumed
  state=
  for ((k = 0; k < 300; k++)); do
    state=$(sinfo -h -n localhost -o %T 2>/dev/null | head -1)
    case $state in
      idle|mixed|allocated) break ;;
      down*|drain*) scontrol update NodeName=localhost State=RESUME > /dev/null 2>&1 ;;
    esac
    sleep 0.1
  done
  case $state in
    idle|mixed|allocated) ;;
    *) echo "$me: the node did not become idle within 30 s (sinfo: '${state:-no answer}')" >&2
       tail_log "$dir/slurmctld.log"; tail_log "$dir/slurmd.log"; exit 1 ;;
  esac
  echo "export SLURM_CONF=$conf"
  ;;
stop)
  [ -n "$dir" ] && [ -f "$dir/$marker" ] || {
    echo "$me: stop: no cluster folder (give DIR, or set SLURM_CONF to DIR/slurm.conf)" >&2
    exit 2
  }
  stop_daemon slurmd
  stop_daemon slurmctld
  rm -rf "$dir"
  ;;
env)
  [ -n "$dir" ] && [ -f "$dir/slurm.conf" ] || { echo "$me: env: no cluster folder" >&2; exit 2; }
  echo "export SLURM_CONF=$dir/slurm.conf"
  ;;
*) usage ;;
esac
