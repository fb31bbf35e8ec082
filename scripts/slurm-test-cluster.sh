#!/usr/bin/env bash
# A throwaway single-node Slurm cluster for the `elastocap slurm` test (and for trying the
# command by hand): munged as the munge user, then slurmctld and slurmd on this host, with the
# settings that work on our machines (Slurm 22.05: proctrack/linuxproc, task/none,
# SlurmUser=root, no cgroup.conf). Everything it writes lives in DIR.
#
#   scripts/slurm-test-cluster.sh start DIR   # prints `export SLURM_CONF=DIR/slurm.conf`
#   scripts/slurm-test-cluster.sh stop DIR    # stops the daemons it started (by their pid files)
#   scripts/slurm-test-cluster.sh install     # apt-get install slurm-wlm munge (root)
#
# Needs root (slurmd runs jobs as their user; munged must run as `munge`). Fails loudly when
# something is missing; it never pretends a cluster is up.
set -euo pipefail

cmd=${1:-}
# The daemons live in sbin, which a non-login shell may lack.
export PATH=$PATH:/usr/sbin:/sbin
die() { echo "slurm-test-cluster: $*" >&2; exit 1; }

case "$cmd" in
install)
    [ "$(id -u)" = 0 ] || die "install needs root (apt-get)"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq slurm-wlm munge >/dev/null
    exit 0
    ;;
start | stop) ;;
*) die "usage: $0 start|stop DIR | install" ;;
esac

dir=${2:-}
[ -n "$dir" ] || die "usage: $0 $cmd DIR"
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
conf=$dir/slurm.conf

stop_pid() { # name pidfile
    if [ -f "$2" ]; then
        local pid
        pid=$(cat "$2")
        if kill -0 "$pid" 2>/dev/null; then
            kill "$pid" 2>/dev/null || true
            for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
            kill -9 "$pid" 2>/dev/null || true
        fi
        rm -f "$2"
    fi
}

if [ "$cmd" = stop ]; then
    stop_pid slurmd "$dir/slurmd.pid"
    stop_pid slurmctld "$dir/slurmctld.pid"
    stop_pid munged "$dir/munge/munged.pid"
    exit 0
fi

[ "$(id -u)" = 0 ] || die "start needs root (slurmd, munged as the munge user)"
for b in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
    command -v "$b" >/dev/null || die "$b not found: install slurm-wlm and munge ($0 install)"
done
id munge >/dev/null 2>&1 || die "no munge user: install munge"
if [ ! -f /etc/munge/munge.key ]; then
    # Some installs leave the key to the administrator.
    mkdir -p /etc/munge
    if command -v mungekey >/dev/null; then
        mungekey --create --keyfile=/etc/munge/munge.key
    else
        dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    fi
    chown munge: /etc/munge/munge.key
    chmod 0400 /etc/munge/munge.key
fi

host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
chown munge: "$dir/munge"
chmod 0700 "$dir/munge"
# munged refuses group/world-writable parents of its socket; give it its own directory.
socket=$dir/munge/munge.socket

cat >"$conf" <<CONF
ClusterName=elastocaptest
# Addresses pinned to loopback: the host name need not resolve.
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

runuser -u munge -- munged --socket="$socket" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" --force \
    || die "munged did not start (see $dir/munge/munged.log)"
export SLURM_CONF=$conf
slurmctld -f "$conf" || die "slurmctld did not start (see $dir/slurmctld.log)"
slurmd -f "$conf" || die "slurmd did not start (see $dir/slurmd.log)"
for _ in $(seq 100); do
    if sinfo -h -o '%T' 2>/dev/null | grep -q '^idle'; then
        echo "export SLURM_CONF=$conf"
        exit 0
    fi
    sleep 0.2
done
sinfo >&2 || true
tail -n 20 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
"$0" stop "$dir"
die "the node did not become idle within 20 s"
