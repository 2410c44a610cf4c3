#!/usr/bin/env bash
# Planners that attack their sandbox (tests/data/hostile.cfg) beside normal ones, without and
# with mpirun: exit 0, one row per task with the status and termination each attack earns,
# the normal planners' results unchanged, and no process of the job left, however it hid.
# With the argument "subreaper", helpers are started without a PID namespace (as on nodes
# that allow none). Runs are in memory cgroups of their own where the machine allows them.
source "$(dirname "$0")/lib.sh"
isolation=${1:-}
job="$SOURCE_DIR/tests/data/hostile.cfg"
plugin=${FAULT_PLUGIN:?}
runs=$((15 * 2))

# In its helper's PID namespace (as root here) a run cannot kill its helper; as a subreaper's
# run it can, twice, and the run is a sandbox failure.
killshelper="7 sandbox failure"
node_isolation=subreaper
if [ "$isolation" = subreaper ]; then
    export BENCH_MPI_NO_PID_NAMESPACE=1
elif [ "$(id -u)" -eq 0 ]; then
    killshelper="4 completed"
    node_isolation="pid namespace"
fi
# Each run in a memory cgroup where this machine lets bench_mpi make one ("?": perhaps).
memory_cgroup=$(expected_memory_cgroup)
declare -A expected=(
    [geometric_RRTConnect]="6 completed" [geometric_KPIECE1]="6 completed"
    [geometric_ForgeFrames]="7 malformed result" [geometric_CloseFds]="7 exit without result"
    [geometric_KillsHelper]="$killshelper" [geometric_EscapingBomb]="7 memory limit"
    [geometric_Daemons]="4 completed" [geometric_LeavesGroup]="4 hard timeout"
    [geometric_Untouched]="4 completed" [geometric_HoldsPipes]="4 completed"
    [geometric_ForgesHelperAnswer]="4 completed"
    [geometric_SlowData]="6 completed" [geometric_CrashData]="6 signal"
    [geometric_ClashingData]="6 completed" [geometric_HangData]="6 measurement timeout"
)

check_database() {
    local db=$1 label=$2
    expect_one_row_per_task "$db" "$label" "$runs" expected
    # The forged frames' runs say what was wrong with them (after the forged bytes they also
    # wrote to stdout, NULs included: compared as bytes).
    forged=$(sql "$db" "SELECT COUNT(*) FROM bench_console c JOIN runs r ON r.id = c.runid
                        JOIN plannerConfigs p ON p.id = r.plannerid
                        WHERE p.name = 'geometric_ForgeFrames'
                        AND instr(CAST(c.output AS BLOB), CAST('sent a malformed result' AS BLOB)) > 0")
    [ "$forged" -eq 2 ] || fail "$label: $forged of the forged frames' runs say why"
    # What was measured before a crash or an overrun while measuring is kept.
    kept=$(sql "$db" "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid
                      WHERE p.name IN ('geometric_CrashData', 'geometric_HangData')
                      AND r.solved = 1 AND r.correct_solution IS NOT NULL
                      AND r.simplified_solution_length IS NOT NULL AND r.graph_states IS NULL")
    [ "$kept" -eq 4 ] || fail "$label: $kept of 4 runs that failed while measuring kept their solution"
    # A planner's property never replaces a measured one: it is stored beside it.
    clashing=$(sql "$db" "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid
                          WHERE p.name = 'geometric_ClashingData' AND r.planner_time = 0.001
                          AND r.time <> 0.001 AND r.best_cost IS NULL AND r.iterations = 42")
    [ "$clashing" -eq 2 ] || fail "$label: $clashing of 2 clashing runs stored as measured"
    isolation=$(sql "$db" "SELECT group_concat(DISTINCT isolation) FROM bench_nodes")
    [ "$isolation" = "$node_isolation${memory_cgroup/#\?/}" ] ||
        { [ "$memory_cgroup" = "?" ] && [ "$isolation" = "$node_isolation, cgroup v2 memory" ]; } ||
        fail "$label: bench_nodes isolation is '$isolation', expected '$node_isolation$memory_cgroup'"
    "${OMPL_ROUNDTRIP_CHECK:?}" "$db" "${db%.db}".*.log >/dev/null || fail "$label: round trip differs"
    sql "$db" "SELECT r.task_id, r.status, r.graph_states, r.solution_length FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE p.name IN ('geometric_RRTConnect', 'geometric_KPIECE1') ORDER BY r.task_id" >"${db%.db}.normal"
    # The job's own (lib.sh's marked), whatever else runs on the machine.
    [ -z "$(marked_processes)" ] || fail "$label: processes of the job left behind: $(marked_processes)"
    [ -z "$(marked_zombies)" ] || fail "$label: zombies: $(marked_zombies)"
    [ -z "$(run_cgroups_left)" ] || fail "$label: runs' cgroups left behind: $(run_cgroups_left)"
    echo "$label: $runs rows, statuses and terminations as expected, nothing left running"
}

expect_exit 0 marked "$BENCH_MPI" --plugin "$plugin" --out "$SCRATCH/alone" "$job"
check_database "$SCRATCH/alone.db" "without mpirun"
expect_exit 0 marked run_mpi 3 "$BENCH_MPI" --plugin "$plugin" --order=ompl --out "$SCRATCH/farm" "$job"
check_database "$SCRATCH/farm.db" "mpirun -n 3"
diff "$SCRATCH/alone.normal" "$SCRATCH/farm.normal" || fail "normal planners' results changed"
