#!/usr/bin/env bash
# scripts/slurm/local_cluster.sh start|stop DIR — a private one-node Slurm on this machine (munged,
# slurmctld and slurmd on 127.0.0.1, free ports), to try the job-array recipe of docs/cluster.md without
# a cluster; the test suite starts one (tests/slurm_test.sh). The daemons' files live in a short directory
# under /tmp (socket paths are limited to 108 bytes), named in DIR/rundir; `stop` copies their logs into
# DIR and removes it.
# `start` prints the line to source (export SLURM_CONF=RUNDIR/slurm.conf) once the node accepts jobs, or exits
# 77 with the reason when Slurm cannot start here (packages slurm-wlm and munge missing, daemons refused).
# Runs as root or as an ordinary user (the daemons then run as that user).
set -euo pipefail
cmd=${1:?usage: local_cluster.sh start|stop DIR} dir=${2:?usage: local_cluster.sh start|stop DIR}
skip() { echo "local_cluster.sh: cannot start Slurm here: $*" >&2; exit 77; }

home=$(mkdir -p "$dir" && cd "$dir" && pwd)
stop() {  # SIGTERM to each daemon, then wait for it to go (they remove their pid files before exiting)
  local pids=() p run=$home
  [[ -s $home/rundir ]] && run=$(cat "$home/rundir")
  for p in slurmd slurmctld munged; do
    [[ -s $run/$p.pid ]] && pids+=("$(cat "$run/$p.pid")") && kill "${pids[-1]}" 2>/dev/null || true
  done
  for p in "${pids[@]}"; do
    for _ in $(seq 100); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$p" 2>/dev/null || true
  done
  rm -f "$run"/{slurmd,slurmctld,munged}.pid
  if [[ $run != "$home" && -d $run ]]; then
    cp "$run"/*.log "$home"/ 2>/dev/null || true
    rm -rf "$run" "$home/rundir"
  fi
}
if [[ $cmd == stop ]]; then stop; exit 0; fi
[[ $cmd == start ]] || { echo "local_cluster.sh: unknown command '$cmd' (start or stop)" >&2; exit 2; }

for b in munged slurmctld slurmd sbatch sinfo; do
  command -v "$b" >/dev/null || PATH=$PATH:/usr/sbin command -v "$b" >/dev/null || skip "$b is missing (apt-get install slurm-wlm munge)"
done
export PATH=$PATH:/usr/sbin
# The daemons' sockets (munge's, slurmd's) must have paths under 108 bytes: the run files go to a short
# directory of their own under /tmp, named in DIR/rundir (where `stop` and the logs are found).
if [[ -s $home/rundir && -d $(cat "$home/rundir") ]]; then dir=$(cat "$home/rundir"); else dir=$(mktemp -d /tmp/wsan-slurm.XXXXXX); echo "$dir" >"$home/rundir"; fi
mkdir -p "$dir"/{state,spool,munge}
chmod 700 "$dir/munge"
user=$(id -un) host=$(hostname -s)
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(free_port) d_port=$(free_port)
while [[ $d_port == "$ctld_port" ]]; do d_port=$(free_port); done
mem=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)

# munge: its own key and socket, so it neither needs nor disturbs a system munged
[[ -s $dir/munge/munge.key ]] || { head -c 1024 /dev/urandom >"$dir/munge/munge.key"; chmod 400 "$dir/munge/munge.key"; }
munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge/munge.seed" \
  || { why=$(tail -n 2 "$dir/munged.log" 2>/dev/null | tr '\n' ' '); stop; skip "munged refused to start ($why)"; }

cat >"$dir/slurm.conf" <<CONF
ClusterName=wsanlocal
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=$user
SlurmdUser=$user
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
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -i || { why=$(tail -n 3 "$dir/slurmctld.log" 2>/dev/null | tr '\n' ' '); stop; skip "slurmctld refused to start: $why"; }
slurmd || { why=$(tail -n 3 "$dir/slurmd.log" 2>/dev/null | tr '\n' ' '); stop; skip "slurmd refused to start: $why"; }
for _ in $(seq 120); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  [[ $state == idle* || $state == mix* ]] && { echo "export SLURM_CONF=$dir/slurm.conf"; exit 0; }
  sleep 0.5
done
stop
skip "the node did not become idle in 60 s (state '${state:-none}'; logs in $home)"
