#!/usr/bin/env bash
# Misbehaving planners (tests/fault_injection) mixed with normal ones, without and with
# mpirun: exactly one row per task with the right status and termination reason, hard limits
# that hold, normal planners' results unchanged whoever runs them, and no process left.
source "$(dirname "$0")/lib.sh"
job="$SOURCE_DIR/tests/data/faults.cfg"
bomb_job="$SOURCE_DIR/tests/data/membomb.cfg"
plugin=${FAULT_PLUGIN:?}
planners=21
runs=$((planners * 2))

# planner -> "status termination" expected for both of its runs
declare -A expected=(
    [geometric_RRTConnect]="6 completed" [geometric_KPIECE1]="6 completed"
    [geometric_Segfault]="7 signal" [geometric_Abort]="7 signal" [geometric_Throws]="7 exception"
    [geometric_Terminate]="7 signal" [geometric_Exit0]="7 exit without result"
    [geometric_Exit3]="7 exit without result" [geometric_Spin]="4 hard timeout"
    [geometric_SpinBlockSigterm]="4 hard timeout"
    [geometric_Threads]="4 completed" [geometric_Children]="4 completed"
    [geometric_Flood]="4 completed" [geometric_Sleepy]="4 completed"
    [geometric_ThrowsInt]="7 exception"
    [geometric_NanPath]="6 completed" [geometric_InfPath]="6 completed"
    [geometric_MinusInfPath]="6 completed" [geometric_HugePath]="6 completed"
    [geometric_EmptyPath]="6 completed" [geometric_OneStatePath]="6 completed"
)

check_database() {
    local db=$1 label=$2
    expect_one_row_per_task "$db" "$label" "$runs" expected
    signals=$(sql "$db" "SELECT p.name || '=' || r.termination_signal FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE r.termination_signal IS NOT NULL GROUP BY p.name ORDER BY p.name" | tr '\n' ' ')
    [ "$signals" = "geometric_Abort=6 geometric_Segfault=11 geometric_Terminate=6 " ] || fail "$label: signals $signals"
    # A hard timeout (its termination is checked above) cannot come before time_limit 0.5 +
    # grace 0.3; how late it comes depends on the machine's load, and
    # tests/perf/hard_timeout_overshoot.sh prints it.
    early=$(sql "$db" "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE p.name LIKE 'geometric_Spin%' AND time < 0.8")
    [ "$early" -eq 0 ] || fail "$label: $early hard timeouts before time_limit + grace (0.8 s)"
    # Paths of states no space holds: completed, solved, and not correct.
    correct=$(sql "$db" "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE p.name LIKE 'geometric_%Path' AND r.correct_solution = 0 AND r.solved = 1")
    [ "$correct" -eq 12 ] || fail "$label: $correct of 12 bad-path runs solved and not correct"
    tails=$(sql "$db" "SELECT COUNT(*) FROM bench_console c JOIN runs r ON r.id = c.runid WHERE r.termination <> 0")
    [ "$tails" -gt 0 ] || fail "$label: no console output kept for failed runs"
    "${OMPL_ROUNDTRIP_CHECK:?}" "$db" "${db%.db}.log" >/dev/null || fail "$label: round trip differs"
    sql "$db" "SELECT r.task_id, r.graph_states, r.solution_length FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE p.name IN ('geometric_RRTConnect', 'geometric_KPIECE1') ORDER BY r.task_id" >"${db%.db}.normal"
    # The job's own (lib.sh's marked), whatever else runs on the machine.
    [ -z "$(marked_processes)" ] || fail "$label: processes of the job left behind: $(marked_processes)"
    [ -z "$(marked_zombies)" ] || fail "$label: zombies: $(marked_zombies)"
    echo "$label: $runs rows, statuses and terminations as expected, nothing left running"
}

# Both runs of the memory bomb end at the memory limit, their peak at the 100 MB cap: in a
# memory cgroup the kernel's, never above it; under the watchdog alone (BENCH_MPI_NO_CGROUP=1)
# a little above it, the run's whole resident set (it also holds a few MB it inherited from the
# helper), by how late the watchdog looked.
check_bomb() {
    local db=$1 label=$2 cgroup=$3
    [ "$(sql "$db" "SELECT GROUP_CONCAT(r.status || ' ' || e.description, ',') FROM runs r
                    JOIN enums e ON e.name = 'termination' AND e.value = r.termination")" = "7 memory limit,7 memory limit" ] ||
        fail "$label: the memory bomb's runs did not both end at the memory limit"
    isolation=$(sql "$db" "SELECT group_concat(DISTINCT isolation) FROM bench_nodes")
    bomb=$(sql "$db" "SELECT MAX(memory) FROM runs")
    if [ "$cgroup" = "?" ]; then
        case $isolation in *cgroup*) cgroup=", ${isolation#*, }" ;; *) cgroup="" ;; esac
    fi
    [ "$isolation" = "pid namespace$cgroup" ] || [ "$isolation" = "subreaper$cgroup" ] ||
        fail "$label: bench_nodes isolation is '$isolation', expected a memory cgroup '$cgroup'"
    if [ -n "$cgroup" ]; then
        awk -v m="$bomb" 'BEGIN { exit !(m > 90 && m <= 100) }' || fail "$label: memory bomb peaked at $bomb MB in its cgroup"
    else
        awk -v m="$bomb" 'BEGIN { exit !(m > 100 && m < 100 * 1.05 + 10) }' || fail "$label: memory bomb peaked at $bomb MB"
    fi
    [ -z "$(marked_processes)" ] || fail "$label: processes of the job left behind: $(marked_processes)"
    [ -z "$(run_cgroups_left)" ] || fail "$label: runs' cgroups left behind: $(run_cgroups_left)"
    echo "$label: the memory bomb ended at its cap, twice (isolation '$isolation', peak $bomb MB)"
}

cgroup=$(expected_memory_cgroup)
expect_exit 0 marked "$BENCH_MPI" --plugin "$plugin" --out "$SCRATCH/bomb_alone" "$bomb_job"
check_bomb "$SCRATCH/bomb_alone.db" "memory bomb without mpirun" "$cgroup"
expect_exit 0 marked run_mpi 3 "$BENCH_MPI" --plugin "$plugin" --out "$SCRATCH/bomb_farm" "$bomb_job"
check_bomb "$SCRATCH/bomb_farm.db" "memory bomb, mpirun -n 3" "$cgroup"
expect_exit 0 marked env BENCH_MPI_NO_CGROUP=1 "$BENCH_MPI" --plugin "$plugin" --out "$SCRATCH/bomb_watchdog" "$bomb_job"
check_bomb "$SCRATCH/bomb_watchdog.db" "memory bomb, watchdog alone" ""
expect_exit 0 marked "$BENCH_MPI" --plugin "$plugin" --out "$SCRATCH/alone" "$job"
check_database "$SCRATCH/alone.db" "without mpirun"
expect_exit 0 marked run_mpi 3 "$BENCH_MPI" --plugin "$plugin" --order=ompl --out "$SCRATCH/farm" "$job"
check_database "$SCRATCH/farm.db" "mpirun -n 3"
diff "$SCRATCH/alone.normal" "$SCRATCH/farm.normal" || fail "normal planners' results changed"
