# Helpers for the integration tests (bash). CTest sets BENCH_MPI_BINARY, BENCH_MPI_SOURCE_DIR,
# BENCH_MPI_OMPLAPP_PROBLEMS and (for the round trip) OMPL_ROUNDTRIP_CHECK.
set -euo pipefail

BENCH_MPI=${BENCH_MPI_BINARY:?run through ctest}
SOURCE_DIR=${BENCH_MPI_SOURCE_DIR:?run through ctest}
SCRATCH=$(mktemp -d "${TMPDIR:-/tmp}/bench_mpi_it.XXXXXX")
trap 'rm -rf "$SCRATCH"' EXIT

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# expect_exit STATUS COMMAND...: runs COMMAND, keeps its stdout+stderr in $SCRATCH/out, and
# fails unless it exits with STATUS.
expect_exit() {
    local expected=$1
    shift
    local status=0
    "$@" >"$SCRATCH/out" 2>&1 || status=$?
    if [ "$status" -ne "$expected" ]; then
        cat "$SCRATCH/out" >&2
        fail "expected exit $expected, got $status from: $*"
    fi
}

# expect_output TEXT: the last command's output contains TEXT (fixed string).
expect_output() {
    grep -qF -- "$1" "$SCRATCH/out" || { cat "$SCRATCH/out" >&2; fail "output lacks: $1"; }
}

sql() {
    sqlite3 -batch -noheader "$1" "$2"
}

# maze_problem NAME GOAL_X GOAL_Y GOAL_THETA: the [problem] section of a job a test writes, in
# the 2D maze of jobs/meshes: the block robot from (-15, -15, 0) to the goal.
maze_problem() {
    cat <<CFG
[problem]
name = $1
robot = $SOURCE_DIR/jobs/meshes/block2d_robot.ply
world = $SOURCE_DIR/jobs/meshes/maze2d_world.obj
start.x = -15
start.y = -15
start.theta = 0
goal.x = $2
goal.y = $3
goal.theta = $4
CFG
}

# skip MESSAGE: CTest treats exit 77 as skipped (SKIP_RETURN_CODE).
skip() {
    echo "SKIPPED: $*"
    exit 77
}

omplapp_dir() {
    local dir=${BENCH_MPI_OMPLAPP_PROBLEMS:-}
    [ -n "$dir" ] && [ -d "$dir/3D" ] || skip "OMPL.app problems folder not available"
    echo "$dir"
}

# run_mpi RANKS ARGS...: mpirun with what tests need everywhere: more ranks than cores, and
# root (CI runs as root).
MPIRUN_FLAGS=(--oversubscribe --bind-to none)
[ "$(id -u)" -ne 0 ] || MPIRUN_FLAGS+=(--allow-run-as-root)
run_mpi() {
    local ranks=$1
    shift
    mpirun -n "$ranks" "${MPIRUN_FLAGS[@]}" "$@"
}

# MPI jobs that are killed leave Open MPI's session folders and shared-memory segments
# behind; mpi_cleanup_start notes what is there, mpi_cleanup_end removes what appeared since.
mpi_cleanup_start() {
    ls -d /tmp/ompi.* /dev/shm/vader_segment.* 2>/dev/null | sort >"$SCRATCH/mpi_before" || true
}
mpi_cleanup_end() {
    # While another mpirun runs (a test beside this one, another user's job) what appeared may be
    # its own (Open MPI's per-user session folder is shared): it is left then, not broken.
    ! pgrep -x mpirun >/dev/null || return 0
    ls -d /tmp/ompi.* /dev/shm/vader_segment.* 2>/dev/null | sort >"$SCRATCH/mpi_after" || true
    comm -13 "$SCRATCH/mpi_before" "$SCRATCH/mpi_after" | xargs -r rm -rf
}
# mpi_cleanup_on_exit: mpi_cleanup_start now, mpi_cleanup_end (and the scratch folder's
# removal) when the script exits.
mpi_cleanup_on_exit() {
    mpi_cleanup_start
    trap 'mpi_cleanup_end; rm -rf "$SCRATCH"' EXIT
}

# farm_in_background JOB OUT: mpirun -n 3 of JOB writing OUT.db and OUT.log, in the background
# with its output in $SCRATCH/out. It sets pid to mpirun's own (no subshell between them), so
# that a signal sent to it reaches mpirun.
farm_in_background() {
    mpirun -n 3 "${MPIRUN_FLAGS[@]}" "$BENCH_MPI" --out "$2" "$1" >"$SCRATCH/out" 2>&1 &
    pid=$!
}

# The rows a run of clock-independent planners must reproduce exactly.
outcome_of() {
    sql "$1" "SELECT task_id, status, graph_states, graph_motions, solution_length, simplified_solution_length FROM runs ORDER BY task_id"
}

# This build's sandbox helpers and their runs (which share their command line), named as the
# program starts them (its /proc/self/exe): other builds on the machine run tests too.
SANDBOX_COMMAND="$(readlink -f "$BENCH_MPI") --sandbox-helper"
sandbox_processes() { pgrep -fx -- "$SANDBOX_COMMAND" || true; }

# What a test started, however it hid: every process of a command run through `marked`
# carries TEST_MARK in its environment (helpers, runs and whatever they start inherit it), so
# a test checks what it owns, whatever else runs on the machine.
TEST_MARK="BENCH_MPI_TEST_MARK=$$-$RANDOM"
marked() { (export "${TEST_MARK?}" && "$@"); }
marked_processes() {
    grep -lsz -F -x -- "$TEST_MARK" /proc/[0-9]*/environ | cut -d/ -f3 | tr '\n' ' ' || true
}
# Zombies whose parent is a marked process (a zombie's own environment is gone).
marked_zombies() {
    local owners
    owners=" $(marked_processes) "
    ps -eo stat=,pid=,ppid=,comm= |
        awk -v owners="$owners" '$1 ~ /^Z/ && index(owners, " " $3 " ") { printf "%s(%s) ", $2, $4 }' || true
}

# wait_until SECONDS WHAT COMMAND...: polls COMMAND every 0.1 s until it succeeds, and fails
# naming WHAT after SECONDS. Make SECONDS generous: a passing run waits for the event, never
# for the bound, which only decides how long a failing one takes to say so.
wait_until() {
    local seconds=$1 what=$2
    shift 2
    local deadline=$((SECONDS + seconds))
    until "$@"; do
        [ "$SECONDS" -lt "$deadline" ] || fail "$what did not happen within $seconds s"
        sleep 0.1
    done
}

# has_runs DB N: DB exists and holds at least N runs. (sqlite3 is never pointed at a database
# that does not exist yet: it would create the file that bench_mpi must create.)
has_runs() {
    [ -f "$1" ] && [ "$(sql "$1" "SELECT COUNT(*) FROM runs" 2>/dev/null || echo 0)" -ge "$2" ]
}

# DB holds exactly RUNS rows, one per task, and each planner's runs end with the
# "status termination" the associative array named EXPECTED gives for its log name.
expect_one_row_per_task() {
    local db=$1 label=$2 runs=$3
    local -n outcomes=$4
    [ "$(sql "$db" "SELECT COUNT(*) FROM runs")" -eq "$runs" ] || fail "$label: not one row per task"
    [ "$(sql "$db" "SELECT COUNT(DISTINCT task_id) FROM runs")" -eq "$runs" ] || fail "$label: a task twice"
    local name status termination want
    while IFS='|' read -r name status termination; do
        want=${outcomes[$name]:-}
        [ -n "$want" ] || fail "$label: unexpected planner $name"
        [ "$status $termination" = "$want" ] || fail "$label: $name ended '$status $termination', expected '$want'"
    done < <(sql "$db" "SELECT p.name, r.status, e.description FROM runs r
                        JOIN plannerConfigs p ON p.id = r.plannerid
                        JOIN enums e ON e.name = 'termination' AND e.value = r.termination")
}

# The cgroup v1 memory hierarchy's cgroup of this shell (where bench_mpi started from here
# makes its runs' cgroups), if that hierarchy is mounted.
v1_memory_cgroup() {
    local mount path
    mount=$(findmnt -n -t cgroup -o TARGET,OPTIONS | awk '$2 ~ /(^|,)memory(,|$)/ { print $1; exit }')
    path=$(awk -F: '$2 ~ /(^|,)memory(,|$)/ { print $3 }' /proc/self/cgroup)
    [ -n "$mount" ] && [ -n "$path" ] && echo "$mount$path"
}

# What bench_nodes.isolation adds for the memory cgroups bench_mpi started from here uses:
# ", cgroup v1 memory" where this shell can make a v1 memory cgroup, "" where no hierarchy
# with a memory controller is mounted, "?" where only cgroup v2 has it (whether bench_mpi can
# use it depends on the processes beside it, see docs/sandbox.md).
expected_memory_cgroup() {
    local v1 probe
    if [ "${BENCH_MPI_NO_CGROUP:-}" != "" ]; then echo ""; return; fi
    v1=$(v1_memory_cgroup || true)
    probe="$v1/bench_mpi-probe-$$"
    if [ -n "$v1" ] && mkdir "$probe" 2>/dev/null && echo 1048576 >"$probe/memory.limit_in_bytes" 2>/dev/null; then
        rmdir "$probe"
        echo ", cgroup v1 memory"
        return
    fi
    [ -z "$v1" ] || rmdir "$probe" 2>/dev/null || true
    if grep -qw memory "$(findmnt -n -t cgroup2 -o TARGET | head -1)/cgroup.controllers" 2>/dev/null; then
        echo "?"
    else
        echo ""
    fi
}

# The runs' memory cgroups left behind by bench_mpi started from here (none may be).
run_cgroups_left() {
    local v1 v2
    v1=$(v1_memory_cgroup || true)
    v2=$(findmnt -n -t cgroup2 -o TARGET | head -1)$(awk -F: '$1 == "0" { print $3 }' /proc/self/cgroup)
    find ${v1:+"$v1"} "$v2" "$(dirname "$v2")" -maxdepth 1 -name 'bench_mpi-run-*' 2>/dev/null | tr '\n' ' ' || true
}
