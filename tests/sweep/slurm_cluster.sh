#!/usr/bin/env bash
# A throw-away one-node Slurm cluster for tests (Slurm 22.05 + MUNGE as packaged by Debian 12).
#
#   slurm_cluster.sh start DIR   start munged, slurmctld and slurmd with everything under DIR (created; must be
#                                empty) and print exactly one line on stdout: export SLURM_CONF=DIR/slurm.conf
#   slurm_cluster.sh stop DIR    cancel all jobs, wait for the queue to drain, shut the daemons down by pid;
#                                safe to repeat and on a half-started cluster
#   slurm_cluster.sh available   exit 0 if the Slurm and MUNGE programs are installed, else 1 and say which are not
#
# Usage from a test:  eval "$(tests/sweep/slurm_cluster.sh start "$tmp/slurm")"
#                     trap 'tests/sweep/slurm_cluster.sh stop "$tmp/slurm"' EXIT
#
# Environment (all optional):
#   SLURM_TEST_PORT_BASE     first port tried for slurmctld (default 16817); the script takes the first pair
#                            (P, P+1), P = base, base+2, ..., that nothing on this host uses
#   SLURM_TEST_START_TIMEOUT seconds to wait for the node to be idle (default 20)
#   SLURM_TEST_STOP_TIMEOUT  seconds to wait for the queue to drain and for each daemon to exit (default 20)
#   SLURM_TEST_EXTRA_CONF    lines appended to slurm.conf, e.g. $'MaxArraySize=5\nMinJobAge=5'
#
# Must run as root (the daemons run as root and so do the jobs). Apart from DIR the script only touches a lock
# file in ${TMPDIR:-/tmp}, which serialises port choice between concurrent starts. See tests/sweep/README.md and
# docs/sweeps.md for why the configuration is as it is.
set -euo pipefail

prog=${0##*/}
# slurmctld, slurmd and munged live in /usr/sbin, which is not on an ordinary user's PATH.
case ":$PATH:" in *:/usr/sbin:*) ;; *) PATH=$PATH:/usr/sbin ;; esac
case ":$PATH:" in *:/sbin:*) ;; *) PATH=$PATH:/sbin ;; esac

log() { printf '%s: %s\n' "$prog" "$*" >&2; }
die() { log "error: $*"; exit 1; }
usage() { echo "usage: $prog start DIR | stop DIR | available" >&2; exit 2; }

start_timeout=${SLURM_TEST_START_TIMEOUT:-20}
stop_timeout=${SLURM_TEST_STOP_TIMEOUT:-20}
required=(slurmctld slurmd sbatch squeue sinfo scontrol scancel munged)

# ---------------------------------------------------------------------------------------------------------------
# Small helpers

# Seconds since the epoch with microseconds; the time elapsed since such a value; whether LIMIT seconds have.
now() { echo "${EPOCHREALTIME/,/.}"; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
past() { awk -v a="$1" -v b="$(now)" -v l="$2" 'BEGIN { exit !(b - a >= l) }'; }

# Set the paths of everything under DIR (made absolute; DIR must exist).
set_paths() {
    dir=$(cd "$1" && pwd -P)
    conf=$dir/slurm.conf
    munge_dir=$dir/munge            # key, socket, pid, seed (socket dir must be 0755)
    key=$munge_dir/munge.key
    socket=$munge_dir/munge.socket
    munge_pidfile=$munge_dir/munged.pid
    run_dir=$dir/run                # slurmctld.pid, slurmd.pid
    log_dir=$dir/log                # daemon logs and their stdout/stderr
    export SLURM_CONF=$conf         # for every client command this script runs
}

# True if PID is alive (not a zombie); with a second argument, only if one of its command-line arguments is
# exactly that string (the daemons of this DIR are started with -f DIR/slurm.conf or --key-file=DIR/...), which
# guards against a stale pid file whose pid now belongs to someone else.
alive() {
    local pid=$1 state
    [[ $pid =~ ^[0-9]+$ ]] || return 1
    state=$(awk '{ print $3 }' "/proc/$pid/stat" 2>/dev/null) || return 1
    [[ -n $state && $state != Z && $state != X ]] || return 1
    [[ -z ${2:-} ]] || tr '\0' '\n' <"/proc/$pid/cmdline" 2>/dev/null | grep -qxF -- "$2"
}

# Print the pid in pid file FILE if it is a live process with argument MARK, else nothing.
pid_from() {
    local pid
    [[ -r $1 ]] || return 0
    pid=$(tr -dc 0-9 <"$1" 2>/dev/null || true)
    if alive "$pid" "$2"; then echo "$pid"; fi
}
# Print the pids of live processes named NAME with argument MARK: the daemons of this DIR whose pid file is
# missing (a start interrupted between a daemon's fork and its pid file) or stale.
pids_named() {
    local f pid
    grep -lzxF -- "$2" /proc/[0-9]*/cmdline 2>/dev/null | while read -r f; do
        pid=${f#/proc/} pid=${pid%/cmdline}
        if [[ $(cat "/proc/$pid/comm" 2>/dev/null) == "$1" ]] && alive "$pid"; then echo "$pid"; fi
    done || true
}
ctld_pid() { pid_from "$run_dir/slurmctld.pid" "$conf"; }
slurmd_pid() { pid_from "$run_dir/slurmd.pid" "$conf"; }
munged_pid() { pid_from "$munge_pidfile" "--key-file=$key"; }

# Wait up to SECONDS for every listed pid to exit; true if they all did.
wait_gone() {
    local t0 limit=$1 pid left
    t0=$(now); shift
    while :; do
        left=0
        for pid in "$@"; do alive "$pid" && left=1; done
        ((left)) || return 0
        past "$t0" "$limit" && return 1
        sleep 0.1
    done
}

# SIGTERM the daemon NAME with pid PID, wait, and SIGKILL it if it does not exit in time.
terminate() {
    local name=$1 pid=$2
    alive "$pid" || return 0
    kill -TERM "$pid" 2>/dev/null || true
    wait_gone "$stop_timeout" "$pid" && return 0
    log "$name (pid $pid) ignored SIGTERM for ${stop_timeout}s; sending SIGKILL"
    kill -KILL "$pid" 2>/dev/null || true
    wait_gone 5 "$pid" || log "$name (pid $pid) still alive after SIGKILL"
}

# True if a TCP socket on this host (IPv4 or IPv6) has local port PORT, in any state but TIME_WAIT (06), which
# does not stop the daemons from binding and would otherwise move every rerun to new ports. With LISTEN as second
# argument, only a listening socket (0A) counts.
port_used() {
    local hex states='^(0[1-57-9A-F])$'
    hex=$(printf '%04X' "$1")
    [[ ${2:-} != LISTEN ]] || states='^0A$'
    cat /proc/net/tcp /proc/net/tcp6 2>/dev/null |
        awk -v p=":$hex" -v s="$states" '$4 ~ s && substr($2, length($2) - 4) == p { f = 1 } END { exit !f }'
}

# The value of KEY=value in the NodeName line of slurmd -C.
node_field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<" $node_line"; }

# Print the last lines of every log under DIR on stderr (for failure messages).
show_logs() {
    local f
    for f in "$log_dir"/*; do
        [[ -s $f ]] || continue
        echo "----- tail of $f" >&2
        tail -n 15 "$f" >&2
    done
}

# ---------------------------------------------------------------------------------------------------------------
# available

cmd_available() {
    local missing=() c
    for c in "${required[@]}"; do command -v "$c" >/dev/null 2>&1 || missing+=("$c"); done
    if ((${#missing[@]})); then
        echo "$prog: not installed: ${missing[*]} (apt-get install slurmctld slurmd slurm-client munge)" >&2
        return 1
    fi
}

# ---------------------------------------------------------------------------------------------------------------
# start

# On any failure of start: show the logs and take down whatever was started.
start_failed() {
    local rc=$?
    trap - EXIT
    log "start failed; logs follow, then the cluster is stopped"
    show_logs
    stop_daemons || true
    exit $((rc ? rc : 1))
}

cmd_start() {
    local t0 d node_line node cpus boards sockets cores threads mem port base lock
    t0=$(now)
    cmd_available || exit 1
    [[ $(id -u) == 0 ]] || die "must run as root (the daemons run as root: SlurmUser=root)"
    mkdir -p -- "$1"
    [[ -z $(ls -A -- "$1") ]] || die "$1 is not empty"
    set_paths "$1"
    [[ $dir != *[[:space:]]* ]] || die "'$dir' contains white space, which slurm.conf cannot take"

    # munged insists that every directory above its socket is executable by all ("Socket is inaccessible").
    chmod a+x "$dir"
    d=$dir
    while [[ $d != / ]]; do
        d=$(dirname "$d")
        [[ $(( 8#$(stat -c %a "$d") & 1 )) == 1 ]] || die "$d is not searchable by others (chmod o+x), which munged requires"
    done

    trap start_failed EXIT
    trap 'exit 1' INT TERM HUP      # so that an interrupted start also cleans up
    mkdir -p "$run_dir" "$log_dir" "$dir/state" "$dir/spool"   # slurmd fails if its spool dir is missing
    mkdir -m 0755 "$munge_dir"

    # MUNGE with a key of its own (0600, owned by the user running munged) and a socket under DIR. Daemons get
    # /dev/null and files for stdin/stdout/stderr: an inherited pipe would keep "$(slurm_cluster.sh start ...)"
    # waiting forever. fd 9 (the port lock, below) is closed for the same reason.
    (umask 077; head -c 1024 /dev/urandom >"$key")
    chmod 0600 "$key"
    munged --key-file="$key" --socket="$socket" --pid-file="$munge_pidfile" \
        --seed-file="$munge_dir/munged.seed" --log-file="$log_dir/munged.log" \
        </dev/null >>"$log_dir/munged.out" 2>&1 9>&- || die "munged did not start"
    munge -n -S "$socket" </dev/null | unmunge -S "$socket" >/dev/null 2>&1 || die "munge round trip failed"

    # The node as slurmd sees it; RealMemory at 90 % so the node is never drained for having less than configured.
    node_line=$(slurmd -C 2>/dev/null | grep '^NodeName=') || die "slurmd -C printed no NodeName line"
    node=$(node_field NodeName) cpus=$(node_field CPUs) boards=$(node_field Boards)
    sockets=$(node_field SocketsPerBoard) cores=$(node_field CoresPerSocket) threads=$(node_field ThreadsPerCore)
    mem=$(node_field RealMemory)
    [[ -n $node && -n $cpus && -n $mem ]] || die "cannot parse slurmd -C output: $node_line"
    mem=$((mem * 9 / 10))

    # Ports: the first free pair from the base. The lock keeps a concurrent start from picking the same pair
    # before our daemons are listening on it.
    base=${SLURM_TEST_PORT_BASE:-16817}
    if ! [[ $base =~ ^[0-9]+$ ]] || ((base < 1024 || base >= 65000)); then
        die "SLURM_TEST_PORT_BASE=$base is not a port number in 1024..64999"
    fi
    lock=${TMPDIR:-/tmp}/slurm_cluster.sh.lock
    exec 9>>"$lock"
    flock -w 60 9 || die "could not lock $lock"
    for ((port = base; port < base + 400 && port < 65534; port += 2)); do
        port_used "$port" || port_used $((port + 1)) || break
    done
    ((port < base + 400 && port < 65534)) || die "no free port pair in $base..$((base + 399))"

    cat >"$conf" <<EOF
# Written by $prog start: a throw-away one-node cluster; everything lives under $dir.
ClusterName=sweeptest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$run_dir/slurmctld.pid
SlurmdPidFile=$run_dir/slurmd.pid
SlurmctldLogFile=$log_dir/slurmctld.log
SlurmdLogFile=$log_dir/slurmd.log
# No systemd, no cgroups, no accounting daemon, no mailer on the test machines.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
MailProg=/bin/true
# Track CPUs and memory so array tasks share the node; start the next task without the default 3 s delay.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
DefMemPerCPU=100
SchedulerParameters=batch_sched_delay=0
MinJobAge=30
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus Boards=$boards SocketsPerBoard=$sockets CoresPerSocket=$cores ThreadsPerCore=$threads RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
    if [[ -n ${SLURM_TEST_EXTRA_CONF:-} ]]; then printf '%s\n' "$SLURM_TEST_EXTRA_CONF" >>"$conf"; fi

    # Both daemons fork into the background and write the pid files named in slurm.conf.
    slurmctld -f "$conf" </dev/null >>"$log_dir/slurmctld.out" 2>&1 9>&- || die "slurmctld did not start"
    slurmd -f "$conf" -N "$node" </dev/null >>"$log_dir/slurmd.out" 2>&1 9>&- || die "slurmd did not start"

    # Hold the lock until both ports are listening, then let other starts choose.
    until port_used "$port" LISTEN && port_used $((port + 1)) LISTEN; do
        past "$t0" "$start_timeout" && die "ports $port/$((port + 1)) not listening after ${start_timeout}s"
        sleep 0.1
    done
    exec 9>&-

    # Ready when the controller reports the node idle (and responding: "idle*" otherwise).
    until [[ $(sinfo -h -n "$node" -o %T 2>/dev/null) == idle ]]; do
        past "$t0" "$start_timeout" &&
            die "node $node not idle after ${start_timeout}s (sinfo: $(sinfo -h -n "$node" -o %T 2>&1 || true))"
        [[ -n $(ctld_pid) ]] || die "slurmctld exited"
        [[ -n $(slurmd_pid) ]] || die "slurmd exited"
        sleep 0.1
    done
    trap - EXIT
    log "cluster up in $(elapsed "$t0") s: node $node ($cpus CPUs, ${mem} MB), ports $port/$((port + 1)), $conf"
    printf 'export SLURM_CONF=%q\n' "$conf"
}

# ---------------------------------------------------------------------------------------------------------------
# stop

# Cancel all jobs, wait for the queue to drain, then shut down slurmctld, slurmd and munged, by pid.
# Works on whatever part of the cluster is running; true unless a daemon could not be killed.
stop_daemons() {
    local ctld slurmd munge_pid t0 jobs pid
    ctld=$(ctld_pid) slurmd=$(slurmd_pid) munge_pid=$(munged_pid)

    # The clients need both the controller and munged; without either there is no queue to drain.
    if [[ -n $ctld && -n $munge_pid ]]; then
        jobs=$(timeout 15 squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ') || jobs=
        if [[ -n ${jobs// /} ]]; then
            log "cancelling jobs: $jobs"
            # shellcheck disable=SC2086  # one argument per job id
            timeout 15 scancel $jobs 2>/dev/null || true
            t0=$(now)
            while [[ -n $(timeout 15 squeue -h -o %A 2>/dev/null) ]]; do
                if past "$t0" "$stop_timeout"; then
                    log "queue not empty after ${stop_timeout}s; shutting down anyway"
                    break
                fi
                sleep 0.2
            done
        fi
        # Stops slurmctld and slurmd (it does not kill job steps, hence the drain above).
        timeout 15 scontrol shutdown >/dev/null 2>&1 || log "scontrol shutdown failed; using SIGTERM"
        wait_gone "$stop_timeout" "$ctld" "$slurmd" || true
    fi
    # Whatever is still running, also daemons of this DIR that have no pid file; munged last, the others need it.
    for pid in $slurmd $(pids_named slurmd "$conf"); do terminate slurmd "$pid"; done
    for pid in $ctld $(pids_named slurmctld "$conf"); do terminate slurmctld "$pid"; done
    for pid in $munge_pid $(pids_named munged "--key-file=$key"); do terminate munged "$pid"; done

    pid=$(pids_named slurmctld "$conf"; pids_named slurmd "$conf"; pids_named munged "--key-file=$key")
    if [[ -n $pid ]]; then log "still running: ${pid//$'\n'/ }"; return 1; fi
}

cmd_stop() {
    if [[ ! -d $1 ]]; then
        log "$1 does not exist; nothing to stop"
        return 0
    fi
    set_paths "$1"
    local t0
    t0=$(now)
    stop_daemons || die "could not stop every daemon of $dir"
    log "cluster in $dir stopped in $(elapsed "$t0") s"
}

# ---------------------------------------------------------------------------------------------------------------

case ${1:-} in
    start) (($# == 2)) || usage; cmd_start "$2" ;;
    stop) (($# == 2)) || usage; cmd_stop "$2" ;;
    available) (($# == 1)) || usage; cmd_available ;;
    *) usage ;;
esac
