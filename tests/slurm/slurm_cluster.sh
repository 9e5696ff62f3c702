#!/usr/bin/env bash
# Throw-away single-node Slurm cluster for tests.
#
#   slurm_cluster.sh start DIR   write DIR/slurm.conf, start munged + slurmctld +
#                                slurmd, wait until the node is idle
#   slurm_cluster.sh stop DIR    stop the daemons recorded in DIR's pid files
#   slurm_cluster.sh env DIR     print the exports clients need:
#                                  eval "$(slurm_cluster.sh env DIR)"
#
# Everything (config, keys, sockets, state, spool, logs, pid files) lives in
# DIR, so nothing under /etc, /run or /var is touched and several clusters can
# coexist with each other and with a system Slurm.  No systemd and no cgroups
# are needed (proctrack/linuxproc + task/none).  Must run as root: slurmd has
# to be root to launch jobs as their owner, and SlurmUser=root keeps it simple.
#
# Tunables (environment):
#   SLURM_CLUSTER_START_TIMEOUT  seconds to wait for an idle node   (60)
#   SLURM_CLUSTER_STOP_TIMEOUT   seconds to wait per daemon on stop (20)
#   SLURM_CLUSTER_PARTITION      partition name                (campaign)

set -euo pipefail

readonly START_TIMEOUT=${SLURM_CLUSTER_START_TIMEOUT:-60}
readonly STOP_TIMEOUT=${SLURM_CLUSTER_STOP_TIMEOUT:-20}
readonly PARTITION=${SLURM_CLUSTER_PARTITION:-campaign}
# Port window agreed for test clusters: far from the system defaults
# (6817/6818) so a real Slurm on the same host is never disturbed.
readonly PORT_MIN=16800 PORT_MAX=16900

prog=${0##*/}

die() {
    echo "$prog: error: $*" >&2
    exit 1
}

usage() {
    echo "usage: $prog {start|stop|env} DIR" >&2
    exit 2
}

# ---------------------------------------------------------------------------
# Layout inside DIR.  Paths must be absolute: slurm.conf and munged reject or
# misinterpret relative ones once the daemons have chdir'ed.
set_paths() {
    dir=$1
    conf=$dir/slurm.conf
    munge_dir=$dir/munge
    munge_key=$munge_dir/munge.key
    munge_socket=$munge_dir/munge.socket
    munge_pid=$munge_dir/munged.pid
    munge_log=$munge_dir/munged.log
    munge_seed=$munge_dir/munged.seed
    state_dir=$dir/state
    spool_dir=$dir/spool
    log_dir=$dir/log
    run_dir=$dir/run
    ctld_pid=$run_dir/slurmctld.pid
    slurmd_pid=$run_dir/slurmd.pid
    ctld_log=$log_dir/slurmctld.log
    slurmd_log=$log_dir/slurmd.log
}

# ---------------------------------------------------------------------------
# Process helpers.

# Print the pid recorded in a pid file, or nothing.
read_pid() {
    local f=$1 pid=
    if [[ -r $f ]]; then read -r pid <"$f" 2>/dev/null || true; fi
    [[ $pid =~ ^[0-9]+$ ]] && echo "$pid"
    return 0
}

# True if PID is alive AND is one of *our* daemons.  A pid file can outlive
# its process and the pid be recycled, so we insist that the command line
# contains NEEDLE (slurm.conf or the munge socket path of this DIR; every
# daemon is started with one of them as argument).  Zombies have an empty
# cmdline, so a killed daemon that nobody reaped (PID 1 is not always a
# reaping init in containers/VMs) counts as gone.
is_ours() {
    local pid=$1 needle=$2 cmdline
    [[ -n $pid && -r /proc/$pid/cmdline ]] || return 1
    cmdline=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null) || return 1
    [[ " $cmdline" == *[\ =]"$needle "* ]]
}

# What identifies the daemon of pid file $1 (see is_ours).
needle_for() {
    if [[ $1 == "$munge_pid" ]]; then echo "$munge_socket"; else echo "$conf"; fi
}

# Pid of our daemon recorded in pid file $1, or nothing.
our_pid() {
    local pid
    pid=$(read_pid "$1")
    if [[ -n $pid ]] && is_ours "$pid" "$(needle_for "$1")"; then echo "$pid"; fi
    return 0
}

# wait_gone NEEDLE PID...: wait until none of the pids is one of ours any
# more; SIGKILL after STOP_TIMEOUT.
wait_gone() {
    local needle=$1 deadline=$((SECONDS + STOP_TIMEOUT)) pid alive
    shift
    while :; do
        alive=()
        for pid in "$@"; do is_ours "$pid" "$needle" && alive+=("$pid"); done
        ((${#alive[@]} == 0)) && return 0
        if ((SECONDS >= deadline)); then
            echo "$prog: pids ${alive[*]} ignored SIGTERM for ${STOP_TIMEOUT}s, sending SIGKILL" >&2
            kill -KILL "${alive[@]}" 2>/dev/null || true
            sleep 0.2
            for pid in "${alive[@]}"; do
                is_ours "$pid" "$needle" && echo "$prog: warning: pid $pid survived SIGKILL" >&2
            done
            return 0
        fi
        sleep 0.1
    done
}

# slurmstepd processes (one per running job step) are detached from slurmd
# (reparented to PID 1) and survive its shutdown.  Their command line is just
# "slurmstepd: [JOB.STEP]", but they keep slurmd's log file of this DIR open,
# which identifies them.
our_stepds() {
    local pid
    for pid in $(pgrep -x slurmstepd || true); do
        if find "/proc/$pid/fd" -maxdepth 1 -lname "$slurmd_log" 2>/dev/null | grep -q .; then
            echo "$pid"
        fi
    done
    return 0
}

# Print the given pids and all their descendants.
with_descendants() {
    ps -e -o pid= -o ppid= | awk -v roots="$*" '
        { parent[$1] = $2 }
        END {
            n = split(roots, r, " ")
            for (i = 1; i <= n; i++) keep[r[i]] = 1
            do {
                added = 0
                for (p in parent)
                    if (!(p in keep) && (parent[p] in keep)) { keep[p] = 1; added = 1 }
            } while (added)
            for (p in keep) print p
        }'
}

# ---------------------------------------------------------------------------
# Port selection: two adjacent free TCP ports in [PORT_MIN, PORT_MAX].  The
# scan starts at an offset derived from DIR so that clusters started in
# parallel (e.g. ctest -j) are unlikely to race for the same pair.
pick_ports() {
    local used span offset i p
    used=" $(ss -Htan 2>/dev/null | awk '{n=split($4,a,":"); print a[n]}' | sort -un | tr '\n' ' ') "
    span=$(((PORT_MAX - PORT_MIN) / 2))
    offset=$(($(cksum <<<"$dir" | cut -d' ' -f1) % span))
    for ((i = 0; i < span; i++)); do
        p=$((PORT_MIN + 2 * ((offset + i) % span)))
        if [[ $used != *" $p "* && $used != *" $((p + 1)) "* ]]; then
            ctld_port=$p
            slurmd_port=$((p + 1))
            return 0
        fi
    done
    die "no two free adjacent TCP ports in $PORT_MIN-$PORT_MAX"
}

# ---------------------------------------------------------------------------
# Node description.  CPU count and memory come from `slurmd -C` (what slurmd
# will report when it registers, so the node is never drained for
# "Low RealMemory"/"Low CPUs"); nproc and /proc/meminfo are the fallback.
# Only CPUs= is declared, not Sockets/Cores/Threads: with CR_CPU a declared
# topology would make Slurm hand out whole cores, so on an SMT machine two
# 1-CPU tasks could not share a core.
detect_node() {
    local line
    line=$(slurmd -C 2>/dev/null | head -n1) || line=
    cpus=$(sed -n 's/.*[[:space:]]CPUs=\([0-9]*\).*/\1/p' <<<"$line")
    mem=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$line")
    [[ -n $cpus ]] || cpus=$(nproc)
    [[ -n $mem ]] || mem=$(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo)
}

write_config() {
    # Always give explicit 127.0.0.1 addresses: the controller and node names
    # must equal `hostname -s` (slurmctld refuses to run on a host that is not
    # SlurmctldHost, slurmd looks itself up by name), but no DNS or /etc/hosts
    # entry for that name is then needed.
    cat >"$conf" <<EOF
# Generated by $prog for a throw-away test cluster.  Do not edit: rewritten
# on every start.
ClusterName=testcluster
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port

# munged of this cluster; auth/munge and cred/munge both read socket= here.
# cred_expire (default 120 s, minimum 5) is also how long a requeued job is
# held in PENDING (Reason=BeginTime) before it may start again.
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket,cred_expire=10

StateSaveLocation=$state_dir
SlurmdSpoolDir=$spool_dir
SlurmctldPidFile=$ctld_pid
SlurmdPidFile=$slurmd_pid
SlurmctldLogFile=$ctld_log
SlurmdLogFile=$slurmd_log
SlurmctldDebug=info
SlurmdDebug=info
# Keep /etc/slurm/plugstack.conf (SPANK plugins) out of the picture.
PlugStackConfig=$dir/plugstack.conf

# No cgroups, no systemd, no accounting daemon.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MailProg=/bin/true

# Per-CPU allocation so independent 1-CPU (array) tasks share the node.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# React within seconds, also to jobs whose begin time passes (requeue).
SchedulerParameters=sched_interval=2,bf_interval=1

# Short timeouts so failures, preemption and requeue are quick in tests.
KillWait=5
MinJobAge=300
SlurmctldTimeout=10
SlurmdTimeout=30
MessageTimeout=10
InactiveLimit=0
ReturnToService=2
JobRequeue=1

NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=$PARTITION Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
    : >"$dir/plugstack.conf"
}

# ---------------------------------------------------------------------------
# Failure reporting for `start`.

show_log() {
    local name=$1 file=$2
    if [[ -s $file ]]; then
        echo "----- $name: last 40 lines of $file -----" >&2
        tail -n 40 "$file" >&2
    else
        echo "----- $name: $file is empty or missing -----" >&2
    fi
}

# $1 = daemon that failed, $2 = why.  Prints its log first, then the others,
# stops whatever we already started (so a failed start leaks nothing) and
# exits non-zero.
start_failed() {
    local who=$1 why=$2
    echo "$prog: error: $who failed to start: $why" >&2
    case $who in
        munged) show_log munged "$munge_log"; show_log "munged stderr" "$log_dir/munged.stderr" ;;
        slurmctld) show_log slurmctld "$ctld_log"; show_log "slurmctld stderr" "$log_dir/slurmctld.stderr" ;;
        slurmd) show_log slurmd "$slurmd_log"; show_log "slurmd stderr" "$log_dir/slurmd.stderr" ;;
    esac
    echo "----- logs of the other daemons -----" >&2
    [[ $who == munged ]] || { show_log munged "$munge_log"; show_log "munged stderr" "$log_dir/munged.stderr"; }
    [[ $who == slurmctld ]] || { show_log slurmctld "$ctld_log"; show_log "slurmctld stderr" "$log_dir/slurmctld.stderr"; }
    [[ $who == slurmd ]] || { show_log slurmd "$slurmd_log"; show_log "slurmd stderr" "$log_dir/slurmd.stderr"; }
    echo "$prog: error: $who failed to start: $why (stopping the cluster in $dir)" >&2
    do_stop >&2 || true
    exit 1
}

# Run a self-daemonizing program detached from our stdio: a caller capturing
# our output ($(...), ctest) would otherwise wait for the daemons to exit.
# Pre-fork errors land in log/NAME.stderr.
launch() {
    local name=$1
    shift
    SLURM_CONF=$conf \
        "$@" </dev/null >"$log_dir/$name.stderr" 2>&1 ||
        start_failed "$name" "'$*' exited with status $? (see $log_dir/$name.stderr)"
}

# Wait (briefly) for a daemon to write its pid file after forking.
wait_pid_file() {
    local name=$1 file=$2 deadline=$((SECONDS + 10))
    while [[ -z $(our_pid "$file") ]]; do
        ((SECONDS < deadline)) || start_failed "$name" "no live process in pid file $file"
        sleep 0.1
    done
}

# ---------------------------------------------------------------------------
do_start() {
    local t0=$SECONDS p running=()
    [[ $(id -u) == 0 ]] || die "must run as root (slurmd launches jobs as their owner)"
    for p in munged slurmctld slurmd sinfo scontrol munge unmunge ss; do
        command -v "$p" >/dev/null || die "'$p' not found in PATH (apt-get install slurm-wlm munge)"
    done

    # slurm.conf has no quoting, so a path with blanks cannot be expressed.
    [[ $dir != *[[:space:]]* ]] || die "DIR must not contain whitespace: '$dir'"
    mkdir -p "$dir"
    # Refuse to start over a live cluster: slurmctld would kill the old
    # instance named in the pid file, and munged would steal its socket.
    for p in "$munge_pid" "$ctld_pid" "$slurmd_pid"; do
        [[ -n $(our_pid "$p") ]] && running+=("${p##*/}")
    done
    ((${#running[@]} == 0)) || die "a cluster is already running in $dir (${running[*]}); run '$prog stop $dir' first"

    # munged refuses key/socket/log/seed paths whose directory is group- or
    # world-writable; 0755 keeps it root-writable but lets non-root clients
    # (jobs of other users) reach the socket.  The key itself is 0400.
    mkdir -p "$munge_dir" "$state_dir" "$spool_dir" "$log_dir" "$run_dir"
    chmod 0755 "$munge_dir"
    chmod 0700 "$state_dir" "$spool_dir" "$run_dir"
    rm -f "$munge_pid" "$munge_socket" "$munge_socket.lock" "$ctld_pid" "$slurmd_pid"

    if [[ ! -s $munge_key ]]; then
        if command -v mungekey >/dev/null; then
            mungekey --create --keyfile="$munge_key" >/dev/null 2>&1 ||
                die "mungekey --create --keyfile=$munge_key failed"
        else # munge < 0.5.14 has no mungekey
            dd if=/dev/urandom of="$munge_key" bs=1024 count=1 status=none
        fi
    fi
    # munged rejects a key readable by group/other.
    chmod 0400 "$munge_key"

    node=$(hostname -s)
    pick_ports
    detect_node
    write_config

    # --force: munged walks up the whole path of socket/log/seed/pid files
    # and refuses to start if any ancestor is group/world-writable without
    # the sticky bit ("Logfile is insecure: world-writable permissions
    # without sticky bit set on ..."), which is common for build or CI trees.
    # --force turns those checks into warnings; our own files are private.
    # --origin: otherwise munged resolves `hostname` and warns when it can't.
    launch munged munged --force --origin=127.0.0.1 \
        --socket="$munge_socket" --key-file="$munge_key" \
        --pid-file="$munge_pid" --log-file="$munge_log" --seed-file="$munge_seed"
    wait_pid_file munged "$munge_pid"
    # Prove the socket works before Slurm depends on it.
    local deadline=$((SECONDS + 10))
    until munge -n -S "$munge_socket" 2>/dev/null | unmunge -S "$munge_socket" >/dev/null 2>&1; do
        ((SECONDS < deadline)) || start_failed munged "socket $munge_socket does not answer munge/unmunge"
        sleep 0.1
    done

    # -f also puts slurm.conf on the command line, which is_ours() checks.
    launch slurmctld slurmctld -f "$conf"
    wait_pid_file slurmctld "$ctld_pid"
    launch slurmd slurmd -f "$conf" -N "$node"
    wait_pid_file slurmd "$slurmd_pid"

    # The node is usable once slurmd registered and slurmctld set it idle.
    local state='' deadline=$((SECONDS + START_TIMEOUT))
    while :; do
        [[ -n $(our_pid "$munge_pid") ]] || start_failed munged "munged exited"
        [[ -n $(our_pid "$ctld_pid") ]] || start_failed slurmctld "slurmctld exited"
        [[ -n $(our_pid "$slurmd_pid") ]] || start_failed slurmd "slurmd exited"
        state=$(SLURM_CONF=$conf timeout 10 sinfo -h -n "$node" -o %T 2>/dev/null) || state=
        [[ $state == idle ]] && break
        if ((SECONDS >= deadline)); then
            # Name the daemon most likely at fault: the controller if it
            # does not even answer, otherwise slurmd (node not registered).
            if ! SLURM_CONF=$conf timeout 10 scontrol ping 2>/dev/null | grep -q UP; then
                start_failed slurmctld "controller does not answer after ${START_TIMEOUT}s"
            fi
            start_failed slurmd "node $node is '${state:-unknown}' instead of idle after ${START_TIMEOUT}s"
        fi
        sleep 0.25
    done
    echo "$prog: cluster up in $dir (node $node, $cpus CPUs, partition $PARTITION, ports $ctld_port/$slurmd_port, $((SECONDS - t0))s)"
}

# ---------------------------------------------------------------------------
do_stop() {
    [[ -d $dir ]] || return 0
    local ctld slurmd munged jobs stepds victims deadline pid

    ctld=$(our_pid "$ctld_pid")
    slurmd=$(our_pid "$slurmd_pid")
    munged=$(our_pid "$munge_pid")

    # Cancel jobs first: slurmstepd and the job processes are not children
    # of slurmd and would outlive the daemons.  Skipped (cheap) when idle.
    if [[ -n $ctld && -n $slurmd ]]; then
        jobs=$(SLURM_CONF=$conf timeout 10 squeue -h -o %A 2>/dev/null) || jobs=
        if [[ -n $jobs ]]; then
            # shellcheck disable=SC2086 # one word per job id
            SLURM_CONF=$conf timeout 10 scancel $jobs 2>/dev/null || true
            # KillWait (5 s) + epilog; do not hang forever on a stuck step.
            deadline=$((SECONDS + 15))
            while ((SECONDS < deadline)) &&
                [[ -n $(SLURM_CONF=$conf timeout 10 squeue -h -o %A 2>/dev/null) ]]; do
                sleep 0.25
            done
        fi
    fi

    # Slurm daemons first (they may still talk to munged while exiting).
    if [[ -n $slurmd || -n $ctld ]]; then
        # shellcheck disable=SC2086 # empty pid must vanish
        kill -TERM $slurmd $ctld 2>/dev/null || true
        # shellcheck disable=SC2086
        wait_gone "$conf" $slurmd $ctld
    fi
    # Normally empty (jobs were cancelled above).  Left over if slurmctld was
    # already dead: kill each step with its job processes, which would
    # otherwise be reparented to PID 1 and keep running.
    # shellcheck disable=SC2207 # pids are plain numbers
    stepds=($(our_stepds))
    if ((${#stepds[@]})); then
        # shellcheck disable=SC2207
        victims=($(with_descendants "${stepds[@]}"))
        echo "$prog: killing leftover slurmstepd ${stepds[*]} and their job processes (${victims[*]})" >&2
        kill -KILL "${victims[@]}" 2>/dev/null || true
    fi
    if [[ -n $munged ]]; then
        kill -TERM "$munged" 2>/dev/null || true
        wait_gone "$munge_socket" "$munged"
    fi
    rm -f "$ctld_pid" "$slurmd_pid" "$munge_pid"
    # Our daemons were reparented to PID 1 and linger as zombies until it
    # reaps them (~1-2 s on the test VM).  Wait a little so a caller's
    # `pgrep slurm` right after stop comes back empty.
    deadline=$((SECONDS + 5))
    # shellcheck disable=SC2086
    for pid in $slurmd $ctld $munged; do
        while [[ -e /proc/$pid ]] && ((SECONDS < deadline)); do sleep 0.1; done
    done
    return 0
}

# ---------------------------------------------------------------------------
do_env() {
    [[ -f $conf ]] || die "$conf does not exist; run '$prog start $dir' first"
    # Clients find the munge socket through AuthInfo in slurm.conf, so the
    # config path is all they need.
    printf 'export SLURM_CONF=%q\n' "$conf"
}

main() {
    (($# == 2)) || usage
    [[ -n $2 ]] || usage
    # Canonical absolute path: slurm.conf needs absolute paths and is_ours()
    # compares command lines textually.
    set_paths "$(realpath -m -- "$2")"
    case $1 in
        start) do_start ;;
        stop) do_stop ;;
        env) do_env ;;
        *) usage ;;
    esac
}

main "$@"
