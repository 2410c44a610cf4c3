# shellcheck shell=bash
# A throwaway Slurm cluster for the integration tests (sourced after lib.sh): munged,
# slurmctld and slurmd from Debian's packages, started by hand (no systemd) with a generated
# slurm.conf and a fresh munge key, everything under one folder, every daemon ended by pid.
#   slurm_setup DIR          writes DIR/slurm.conf and the munge key; exports SLURM_CONF
#   slurm_node NAME ADDR     adds a node line (the machine's real CPUs and memory)
#   slurm_start              starts munged, slurmctld and one slurmd per node; a test whose
#                            nodes live elsewhere (network namespaces) redefines
#                            slurm_on NODE COMMAND... to run COMMAND there
#   slurm_wait_idle N        until sinfo shows N idle nodes
#   slurm_script_with_block SCRIPT BLOCK OUT   a batch script with its marked block replaced
#   slurm_stop               cancels every job, waits for them, ends the daemons

SLURM_DIR=
SLURM_PIDS=()
SLURM_NODES=()

# A TCP port nothing listens on.
slurm_free_port() {
    local port
    for port in $(shuf -i 20000-60000 -n 100); do
        ss -Htln "sport = :$port" 2>/dev/null | grep -q . || { echo "$port"; return 0; }
    done
    return 1
}

slurm_setup() {
    SLURM_DIR=$1
    mkdir -p "$SLURM_DIR"/{munge,state,spool,log}
    # munged wants its socket's folder (and those above it) searchable by all, its key private.
    chmod 755 "$SLURM_DIR" "$SLURM_DIR/munge"
    local dir=$SLURM_DIR
    while [ "$dir" != / ]; do
        dir=$(dirname "$dir")
        [ "$(stat -c %a "$dir")" != 700 ] || chmod 755 "$dir"
    done
    mungekey --create --keyfile="$SLURM_DIR/munge/munge.key"
    chmod 600 "$SLURM_DIR/munge/munge.key"
    export SLURM_CONF=$SLURM_DIR/slurm.conf
    SLURM_CONTROLLER_ADDR=${SLURM_CONTROLLER_ADDR:-127.0.0.1}
    local controller=${SLURM_CONTROLLER_NAME:-$(hostname -s)}
    cat >"$SLURM_CONF" <<EOF
ClusterName=benchtest
SlurmctldHost=$controller($SLURM_CONTROLLER_ADDR)
SlurmctldPort=$(slurm_free_port)
SlurmdPort=$(slurm_free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SLURM_DIR/munge/munge.socket
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool/%n
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.%n.pid
SlurmctldLogFile=$SLURM_DIR/log/slurmctld.log
SlurmdLogFile=$SLURM_DIR/log/slurmd.%n.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
KillWait=10
MailProg=/bin/true
EOF
}

# slurm_node NAME ADDR: a node with this machine's CPUs and memory, as slurmd -C reads them.
slurm_node() {
    local hardware
    hardware=$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]* //')
    echo "NodeName=$1 NodeAddr=$2 $hardware State=UNKNOWN" >>"$SLURM_CONF"
    mkdir -p "$SLURM_DIR/spool/$1"
    SLURM_NODES+=("$1")
}

# slurm_on NODE COMMAND...: execs COMMAND on NODE (here: this machine; NODE empty: the
# controller's host). slurm_cmd COMMAND...: runs a client command (sinfo, squeue, ...) where
# the controller can be reached.
slurm_on() {
    shift
    exec "$@"
}
slurm_cmd() { "$@"; }

slurm_start() {
    local nodes
    nodes=$(IFS=,; echo "${SLURM_NODES[*]}")
    echo "PartitionName=test Nodes=$nodes Default=YES MaxTime=INFINITE State=UP" >>"$SLURM_CONF"
    munged -F --key-file="$SLURM_DIR/munge/munge.key" --socket="$SLURM_DIR/munge/munge.socket" \
        --pid-file="$SLURM_DIR/munge/munged.pid" --log-file="$SLURM_DIR/log/munged.log" \
        --seed-file="$SLURM_DIR/munge/munged.seed" >"$SLURM_DIR/log/munged.out" 2>&1 &
    SLURM_PIDS+=($!)
    local i
    for i in $(seq 50); do
        [ -S "$SLURM_DIR/munge/munge.socket" ] && break
        sleep 0.1
    done
    [ -S "$SLURM_DIR/munge/munge.socket" ] || { cat "$SLURM_DIR/log/munged.out"; fail "munged did not start"; }
    slurm_on "${SLURM_CONTROLLER_NAME:-}" slurmctld -D >"$SLURM_DIR/log/slurmctld.out" 2>&1 &
    SLURM_PIDS+=($!)
    local node
    for node in "${SLURM_NODES[@]}"; do
        slurm_on "$node" slurmd -D -N "$node" >"$SLURM_DIR/log/slurmd.$node.out" 2>&1 &
        SLURM_PIDS+=($!)
    done
}

slurm_wait_idle() {
    local wanted=$1 i idle=0
    for i in $(seq 120); do
        idle=$(slurm_cmd sinfo -h -N -t idle -o %N 2>/dev/null | wc -l)
        [ "$idle" -ge "$wanted" ] && return 0
        sleep 0.5
    done
    tail -n 20 "$SLURM_DIR"/log/*.log >&2
    slurm_cmd sinfo -N >&2 || true
    fail "Slurm did not show $wanted idle nodes within 60 s ($idle)"
}

# The job's field (JobState, ExitCode, Restarts, ...) as scontrol shows it.
slurm_job_field() {
    slurm_cmd scontrol show job -o "$1" 2>/dev/null | tr ' ' '\n' | sed -n "s/^$2=//p"
}

# slurm_wait_job ID SECONDS: until the job has ended (or is pending again after a requeue,
# when "requeued" is the third argument); prints its state.
slurm_wait_job() {
    local id=$1 seconds=$2 requeued=${3:-} state='' i
    for i in $(seq $((seconds * 4))); do
        state=$(slurm_job_field "$id" JobState)
        case "$state" in
            COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE | PREEMPTED)
                echo "$state"; return 0 ;;
            PENDING) [ -z "$requeued" ] || [ "$(slurm_job_field "$id" Restarts)" = 0 ] || { echo "$state"; return 0; } ;;
        esac
        sleep 0.25
    done
    echo "${state:-UNKNOWN}"
    return 1
}

# slurm_explain ID: why a job is where it is, for a failure message (to stderr).
slurm_explain() {
    {
        echo "job $1: $(slurm_job_field "$1" JobState), reason $(slurm_job_field "$1" Reason)"
        slurm_cmd sinfo -N -o '%N %T %E' || true
        tail -n 20 "$SLURM_DIR"/log/slurmctld.log || true
    } >&2
}

# The pids of every process started under this cluster (the job's processes inherit its
# SLURM_CONF, the daemons were started with it), but this shell and its subshells.
slurm_processes() {
    local entry pid
    for entry in /proc/[0-9]*; do
        pid=${entry#/proc/}
        [ "$pid" != $$ ] && [ "$pid" != "$BASHPID" ] || continue
        tr '\0' '\n' 2>/dev/null <"/proc/$pid/environ" | grep -qxF "SLURM_CONF=$SLURM_CONF" &&
            echo "$pid"
    done
    return 0
}

slurm_stop() {
    [ -n "$SLURM_DIR" ] || return 0
    local jobs i pid
    jobs=$(slurm_cmd squeue -h -o %A 2>/dev/null || true)
    [ -z "$jobs" ] || slurm_cmd scancel $jobs 2>/dev/null || true
    for i in $(seq 80); do
        [ -z "$(slurm_cmd squeue -h -o %A 2>/dev/null)" ] && break
        sleep 0.25
    done
    kill -TERM "${SLURM_PIDS[@]}" 2>/dev/null || true
    for pid in "${SLURM_PIDS[@]}"; do
        for i in $(seq 40); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.25
        done
        kill -KILL "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
    done
    # What a job left (there should be nothing): ended by pid, and reported.
    local left
    left=$(slurm_processes)
    if [ -n "$left" ]; then
        echo "slurm_stop: processes left by the cluster, killed: $(echo $left)" >&2
        kill -KILL $left 2>/dev/null || true
    fi
    SLURM_PIDS=()
    SLURM_DIR=
}

# slurm_script_with_block SCRIPT BLOCKFILE OUT: SCRIPT (cluster/slurm/bench_mpi.sbatch) with
# the lines between its "EDIT THIS BLOCK" and "END OF THE EDIT BLOCK" markers replaced by
# BLOCKFILE, and nothing else changed (checked).
slurm_script_with_block() {
    local script=$1 block=$2 out=$3
    awk -v blockfile="$block" '
        /^# =+ END OF THE EDIT BLOCK/ { skip = 0 }
        !skip { print }
        /^# =+ EDIT THIS BLOCK/ { while ((getline line < blockfile) > 0) print line; skip = 1 }
    ' "$script" >"$out"
    local outside='/^# =+ EDIT THIS BLOCK/ {s = 1} !s {print} /^# =+ END OF THE EDIT BLOCK/ {s = 0}'
    [ "$(awk "$outside" "$script")" = "$(awk "$outside" "$out")" ] || fail "$out differs from $script outside its block"
    grep -qxF "$(head -1 "$block")" "$out" || fail "the block of $out was not replaced"
    [ "$(grep -c "EDIT THIS BLOCK" "$out")" = 1 ] || fail "$script has no single marked block"
}
