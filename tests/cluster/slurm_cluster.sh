#!/usr/bin/env bash
# A real single-node Slurm cluster in a private directory, for the study tests: munged (its own
# key and socket), slurmctld and one slurmd with 2 CPUs, all bound to 127.0.0.1 on free ports,
# run as the calling user, with no cgroups, accounting or systemd. Sourced, it defines
#   slurm_cluster_start DIR   start the daemons, wait until the node is idle, export SLURM_CONF
#   slurm_cluster_stop DIR    cancel every job, stop the daemons, wait until they are gone
# The daemons' logs are DIR/log/*.log.

slurmFreePort() {  # a TCP port on 127.0.0.1 nobody listens on, from a range away from the defaults
  local p
  for _ in $(seq 200); do
    p=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then echo "$p"; return 0; fi
  done
  return 1
}

slurm_cluster_start() {
  local dir="$1" user ctldPort dPort
  user="$(id -un)"
  mkdir -p -m 700 "$dir"
  mkdir -p -m 700 "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
  chmod 711 "$dir" "$dir/munge"  # munged: others need execute on the socket's folder
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --log-file="$dir/log/munged.log" --pid-file="$dir/munge/munged.pid" \
    --seed-file="$dir/munge/munged.seed" || return 1
  ctldPort="$(slurmFreePort)" && dPort="$(slurmFreePort)" || return 1
  cat >"$dir/slurm.conf" <<CONF
ClusterName=heavelab-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctldPort
SlurmdPort=$dPort
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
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
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerParameters=sched_interval=1
ReturnToService=2
MinJobAge=600
NodeName=heavelab1 NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=study Nodes=heavelab1 Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF" -i || return 1
  slurmd -f "$SLURM_CONF" -N heavelab1 || return 1
  local state=""
  for _ in $(seq 60); do
    state="$(sinfo -h -N -o %T 2>/dev/null || true)"
    [ "$state" = idle ] && return 0
    sleep 0.5
  done
  echo "slurm cluster: node state '$state' after 30 s; logs in $dir/log" >&2
  return 1
}

slurm_cluster_stop() {
  local dir="$1" pid f
  [ -n "${SLURM_CONF:-}" ] && scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -s "$f" ] || continue
    pid="$(cat "$f")"
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
