#!/usr/bin/env bash
# A real one-node SLURM cluster on this machine, from Debian's packages (slurm-wlm, munge):
# munged, slurmctld and slurmd with a private configuration and state under $BED_IMPACT_SLURM_DIR
# (default /tmp/bed-impact-slurm). Clients (sbatch, squeue, srun, and Snakemake's SLURM executor)
# find it through SLURM_CONF; the job steps inside a job do not see SLURM_CONF (slurmd starts them
# with a clean one), so /etc/slurm/slurm.conf points at it too while the cluster runs, unless a
# configuration of its own is there (then this script refuses to start).
#
#   bash profiles/slurm/local_cluster.sh start    # installs the packages if missing (as root), starts
#                                                 # the daemons, waits for the node; prints the SLURM_CONF line
#   bash profiles/slurm/local_cluster.sh status
#   bash profiles/slurm/local_cluster.sh stop     # stops the daemons, removes the state
#
# One partition, `local`, with every core of this machine; no accounting database (Snakemake asks
# squeue for job states: profiles/slurm/config.yaml), MinJobAge 600 s so finished jobs stay visible;
# srun starts MPI ranks through PMIx (MpiDefault=pmix: Debian's OpenMPI and slurm-wlm both have it).
set -euo pipefail
base=${BED_IMPACT_SLURM_DIR:-/tmp/bed-impact-slurm}
conf=$base/slurm.conf
host=$(hostname -s)
ctld_port=${BED_IMPACT_SLURM_PORT:-16817}

say() { echo "[slurm] $*" >&2; }

install_packages() {
  local missing=()
  for cmd in slurmctld slurmd sbatch munged; do command -v "$cmd" > /dev/null || missing+=("$cmd"); done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" != 0 ]; then
    say "missing ${missing[*]}: install the Debian packages slurm-wlm and munge (as root)"; return 1
  fi
  say "installing Debian's slurm-wlm and munge"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    slurm-wlm munge > "$base/apt.log" 2>&1 || { tail -20 "$base/apt.log" >&2; return 1; }
  # the packages' own services (systemd, if there is one) are not used: this script runs its own
  for svc in slurmctld slurmd munge; do (command -v systemctl > /dev/null && systemctl stop "$svc") > /dev/null 2>&1 || true; done
}

write_config() {
  local cpus mem
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ {printf "%d", $2 / 1024 * 0.8}' /proc/meminfo)
  cat > "$conf" <<CONF
# written by profiles/slurm/local_cluster.sh
ClusterName=bedimpact
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$base/munge/munge.socket
StateSaveLocation=$base/state
SlurmdSpoolDir=$base/spool
SlurmctldPidFile=$base/slurmctld.pid
SlurmdPidFile=$base/slurmd.pid
SlurmctldLogFile=$base/log/slurmctld.log
SlurmdLogFile=$base/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=pmix
ReturnToService=2
MinJobAge=600
KillWait=5
InactiveLimit=0
SlurmdTimeout=60
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  mkdir -p "$base"/{state,spool,log,munge}
  install_packages
  if [ -f "$base/slurmctld.pid" ] && kill -0 "$(cat "$base/slurmctld.pid")" 2> /dev/null; then
    say "already running ($conf)"; echo "export SLURM_CONF=$conf"; return 0
  fi
  write_config
  if [ ! -f "$base/munge/munge.key" ]; then
    dd if=/dev/urandom of="$base/munge/munge.key" bs=1 count=1024 status=none
    chmod 0400 "$base/munge/munge.key"
  fi
  munged --force --key-file="$base/munge/munge.key" --socket="$base/munge/munge.socket" \
    --pid-file="$base/munge/munged.pid" --log-file="$base/log/munged.log" --seed-file="$base/munge/munge.seed"
  mkdir -p /etc/slurm
  # (a link left by a cluster of this script that is gone, its target missing, is replaced)
  if [ -e /etc/slurm/slurm.conf ] && [ "$(readlink /etc/slurm/slurm.conf)" != "$conf" ]; then
    say "/etc/slurm/slurm.conf exists and is not this cluster's: a real SLURM installation? not starting"
    return 1
  fi
  ln -sfn "$conf" /etc/slurm/slurm.conf
  export SLURM_CONF=$conf
  slurmctld -f "$conf"
  slurmd -f "$conf"
  for _ in $(seq 1 60); do
    state=$(sinfo -h -N -o %t 2> /dev/null | head -1 || true)
    case "$state" in idle|mix|alloc) say "node $host $state, partition local ($conf)"; echo "export SLURM_CONF=$conf"; return 0;;
      down*|drain*) scontrol update nodename="$host" state=resume > /dev/null 2>&1 || true;; esac
    sleep 1
  done
  say "the node did not come up; logs in $base/log"; tail -5 "$base"/log/*.log >&2 || true
  return 1
}

stop() {
  for pid in "$base/slurmd.pid" "$base/slurmctld.pid" "$base/munge/munged.pid"; do
    if [ -f "$pid" ]; then kill "$(cat "$pid")" 2> /dev/null || true; fi
  done
  sleep 1
  for pid in "$base/slurmd.pid" "$base/slurmctld.pid" "$base/munge/munged.pid"; do
    if [ -f "$pid" ] && kill -0 "$(cat "$pid")" 2> /dev/null; then kill -9 "$(cat "$pid")" 2> /dev/null || true; fi
  done
  [ "$(readlink /etc/slurm/slurm.conf 2> /dev/null)" = "$conf" ] && rm -f /etc/slurm/slurm.conf
  rm -rf "$base"
  say "stopped"
}

status() {
  export SLURM_CONF=$conf
  sinfo && squeue
}

case "${1:-}" in
  start) start;;
  stop) stop;;
  status) status;;
  *) echo "usage: $0 start|stop|status" >&2; exit 2;;
esac
