#!/usr/bin/env bash
# bench_mpi import and merge on the command line: a log from OMPL's own Benchmark and the spec
# example imported as ompl_benchmark_statistics imports them, a malformed log reported with its
# file and line (exit 2) after the logs before it were kept, and databases merged.
source "$(dirname "$0")/lib.sh"
[ -x /usr/bin/ompl_benchmark_statistics ] || skip "ompl_benchmark_statistics is not installed"
data="$SOURCE_DIR/tests/data"
log="$SCRATCH/ompl.log"
"${OMPL_BENCHMARK_LOG:?}" "$log" --experiment-properties || fail "ompl_benchmark_log failed"

expect_exit 0 "$BENCH_MPI" import "$SCRATCH/a.db" "$data/maze_se2_example.log" "$log"
expect_output "$data/maze_se2_example.log: experiment maze_se2, 4 runs"
expect_output "$log: experiment disc_se2, 9 runs"
"${OMPL_ROUNDTRIP_CHECK:?}" "$SCRATCH/a.db" "$data/maze_se2_example.log" "$log" ||
    fail "the imported database differs from the script's"

head -n 50 "$data/maze_se2_example.log" >"$SCRATCH/cut.log"
expect_exit 2 "$BENCH_MPI" import "$SCRATCH/b.db" "$data/moveit_benchmark.log" "$SCRATCH/cut.log"
expect_output "$data/moveit_benchmark.log: experiment kitchen, 5 runs"
expect_output "bench_mpi: $SCRATCH/cut.log:51: the log ends where it should have run property"
[ "$(sql "$SCRATCH/b.db" "SELECT COUNT(*) FROM experiments")" -eq 1 ] ||
    fail "the log imported before the malformed one is not kept"

# Into an existing database, which is opened.
expect_exit 0 "$BENCH_MPI" import "$SCRATCH/b.db" "$data/maze_se2_example.log"
[ "$(sql "$SCRATCH/b.db" "SELECT COUNT(*) FROM runs")" -eq 9 ] || fail "runs missing in b.db"

expect_exit 0 "$BENCH_MPI" merge "$SCRATCH/merged.db" "$SCRATCH/a.db" "$SCRATCH/b.db"
expect_output "$SCRATCH/a.db: 2 experiments, 13 runs, "
expect_output "$SCRATCH/b.db: 2 experiments, 9 runs, 6 progress rows"
[ "$(sql "$SCRATCH/merged.db" "SELECT COUNT(*) FROM runs")" -eq 22 ] || fail "runs missing"
[ "$(sql "$SCRATCH/merged.db" "SELECT COUNT(*) FROM plannerConfigs")" -eq 7 ] ||
    fail "planner configurations are not shared"
[ ! -e "$SCRATCH/merged.db.lock" ] || fail "the writer lock file was left behind"

expect_exit 2 "$BENCH_MPI" import "$SCRATCH/c.db"
expect_output "'import' needs a database and the logs to add"
expect_exit 1 "$BENCH_MPI" merge "$SCRATCH/merged.db" "$SCRATCH/missing.db"
expect_output "database $SCRATCH/missing.db does not exist"
echo "import and merge: as the script reads the logs"
