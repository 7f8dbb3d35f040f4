#!/usr/bin/env bash
# A one-node SLURM on this machine, for trying the SLURM profile without a cluster.
#
#   workflow/profiles/slurm/local-cluster.sh start    # munged, slurmctld, slurmd; waits until the node is idle
#   workflow/profiles/slurm/local-cluster.sh status   # the daemons' pids and `sinfo`
#   workflow/profiles/slurm/local-cluster.sh stop     # cancels jobs, stops every process it started
#
# Needs root (slurmd starts job steps as the submitting user) and the distribution's packages, on Debian
# `apt-get install slurm-wlm munge`. Everything lives in one private directory, $QSUSP_SLURM_DIR (default
# /tmp/qsusp-slurm): a fresh munge key, a slurm.conf written from `nproc` and the memory, the daemons' state,
# spool, pid and log files; a system munge is left alone. One file outside it: SLURM's default configuration
# path, /etc/slurm/slurm.conf, becomes a link to the private slurm.conf while the cluster runs (`start` refuses
# if a file is there already, `stop` removes the link). The link is needed because the job-step plugin that
# runs each job drops SLURM_CONF from the environment of the `srun` it calls inside the job, so that srun only
# finds a configuration at the default path. Client commands outside jobs can use either:
#
#   export SLURM_CONF=/tmp/qsusp-slurm/slurm.conf
#
# The cluster has no job accounting (AccountingStorageType=accounting_storage/none), so `sacct` does not work;
# run the profile with `--slurm-status-command squeue` (the profile sets it). QSUSP_SLURM_PORT (default 6817)
# sets slurmctld's port, slurmd takes the next one.
set -euo pipefail

DIR=${QSUSP_SLURM_DIR:-/tmp/qsusp-slurm}
PORT=${QSUSP_SLURM_PORT:-6817}
CONF=$DIR/slurm.conf
SYSTEM_CONF=/etc/slurm/slurm.conf
NODE=$(hostname -s)
PARTITION=local
export SLURM_CONF=$CONF

die() { echo "local-cluster: $*" >&2; exit 1; }

alive() {  # alive PIDFILE: the pid in the file, if that process runs
    local pid
    [[ -s $1 ]] || return 1
    pid=$(<"$1")
    kill -0 "$pid" 2>/dev/null && echo "$pid"
}

# Every daemon this script starts carries QSUSP_SLURM_DAEMONS=$DIR in its environment (slurmstepd inherits it
# from slurmd), so `stop` finds them without matching the names of other processes.
ours() {
    local p
    for p in /proc/[0-9]*; do
        [[ ${p#/proc/} == "$$" ]] && continue
        if tr '\0' '\n' 2>/dev/null <"$p/environ" | grep -qxF "QSUSP_SLURM_DAEMONS=$DIR"; then
            echo "${p#/proc/}"
        fi
    done
}

write_conf() {
    local cpus mem_mb
    cpus=$(nproc)
    # declare 90 % of the memory, so that slurmd never finds less than configured
    mem_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
    cat >"$CONF" <<EOF
# written by local-cluster.sh: a one-node cluster in $DIR
ClusterName=qsusp-local
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$DIR/munge/munge.socket
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# no cgroups, no accounting: what a container or a laptop offers
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/log/jobcomp.txt
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
DefMemPerCPU=1000
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
ReturnToService=2
# finished jobs stay visible to squeue for 5 minutes: the executor plugin's squeue status checks need that
MinJobAge=300
KillWait=5
InactiveLimit=0
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=$PARTITION Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
    [[ $(id -u) == 0 ]] || die "needs root (slurmd runs job steps as the submitting user)"
    local tool
    for tool in munged slurmctld slurmd sinfo sbatch; do
        command -v "$tool" >/dev/null || die "$tool not found; install the packages (Debian: apt-get install slurm-wlm munge)"
    done
    if alive "$DIR/run/slurmctld.pid" >/dev/null || alive "$DIR/munge/munged.pid" >/dev/null; then
        die "already running in $DIR; run '$0 stop' first"
    fi
    if [[ -e $SYSTEM_CONF || -L $SYSTEM_CONF ]] && [[ $(readlink "$SYSTEM_CONF") != "$CONF" ]]; then
        die "$SYSTEM_CONF exists: this machine has a SLURM configuration of its own; use that cluster"
    fi
    mkdir -p "$DIR"/{munge,state,spool,run,log}
    chmod 700 "$DIR" "$DIR/munge"
    rm -f "$DIR/munge/munge.key"
    if command -v mungekey >/dev/null; then
        mungekey --create --keyfile="$DIR/munge/munge.key"
    else
        dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 status=none
    fi
    chmod 400 "$DIR/munge/munge.key"
    write_conf
    mkdir -p "$(dirname "$SYSTEM_CONF")"
    ln -sfn "$CONF" "$SYSTEM_CONF"

    local mark=QSUSP_SLURM_DAEMONS=$DIR
    env "$mark" munged --force --key-file="$DIR/munge/munge.key" --socket="$DIR/munge/munge.socket" \
        --pid-file="$DIR/munge/munged.pid" --log-file="$DIR/log/munged.log" --seed-file="$DIR/munge/munged.seed"
    env "$mark" slurmctld -c -f "$CONF"   # -c: a fresh cluster, no jobs recovered from an earlier start
    env "$mark" slurmd -f "$CONF" -N "$NODE"

    local i state
    for i in $(seq 60); do
        state=$(sinfo -h -N -n "$NODE" -o %T 2>/dev/null || true)
        if [[ $state == idle ]]; then
            echo "local-cluster: node $NODE idle in partition $PARTITION ($(nproc) CPUs); export SLURM_CONF=$CONF"
            return 0
        fi
        sleep 1
    done
    echo "local-cluster: node $NODE is '${state:-not reported}' after 60 s; logs in $DIR/log:" >&2
    tail -n 20 "$DIR"/log/slurm*.log >&2 || true
    stop >&2
    exit 1
}

stop() {
    local pid i left
    if alive "$DIR/run/slurmctld.pid" >/dev/null; then
        # cancel what is queued or running, and give the job steps a moment to end
        squeue -h -o %i 2>/dev/null | xargs -r scancel 2>/dev/null || true
        for i in $(seq 20); do
            [[ -z $(squeue -h -t PD,R,CG -o %i 2>/dev/null) ]] && break
            sleep 1
        done
    fi
    for name in slurmd slurmctld; do
        pid=$(alive "$DIR/run/$name.pid") && kill -TERM "$pid"
    done
    pid=$(alive "$DIR/munge/munged.pid") && kill -TERM "$pid"
    for i in $(seq 15); do
        [[ -z $(ours) ]] && break
        sleep 1
    done
    left=$(ours)
    if [[ -n $left ]]; then
        echo "local-cluster: killing what did not stop: $(echo $left)" >&2
        kill -KILL $left 2>/dev/null || true
        sleep 1
    fi
    if [[ -L $SYSTEM_CONF && $(readlink "$SYSTEM_CONF") == "$CONF" ]]; then
        rm -f "$SYSTEM_CONF"
    fi
    left=$(ours)
    if [[ -n $left ]]; then
        ps -o pid,user,args -p "$(echo $left | tr ' ' ,)" >&2 || true
        die "processes of $DIR still run"
    fi
    echo "local-cluster: stopped; nothing of $DIR runs"
}

status() {
    local name pid
    for name in run/slurmctld run/slurmd munge/munged; do
        if pid=$(alive "$DIR/$name.pid"); then echo "${name#*/}: $pid"; else echo "${name#*/}: not running"; fi
    done
    if alive "$DIR/run/slurmctld.pid" >/dev/null; then sinfo; fi
}

case ${1:-} in
    start) start ;;
    stop) stop ;;
    status) status ;;
    *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
