#!/usr/bin/env bash
# bench_mpi summary --suite and compare's suite verdict on a real multi-problem study: a
# problem sweep of ten goals under mpirun -n 2 (the fault plugin's `delayed` at three delays,
# so that some runs do not solve, and rrtstar); summary --suite's success with its Wilson
# interval, PAR10, mean ranks, profile values, Friedman and the critical difference checked
# against numpy and scipy on the rows as Python's sqlite3 reads them (suite_check.py, the
# oracle of tests/unit/suite); compare against the same study with every solved run of
# `delayed` made slower (exit 1, its Wilcoxon p checked), against itself (exit 0); the errors.
source "$(dirname "$0")/lib.sh"
PYTHON=/usr/bin/python3
"$PYTHON" -c "import scipy" 2>/dev/null || skip "Debian's python3-scipy is not installed"
PLUGIN=${FAULT_PLUGIN:?run through ctest}
CHECK=$SOURCE_DIR/tests/integration/suite_check.py
mpi_cleanup_on_exit

# `delayed` sleeps delay + jitter * u (u from the run's seed), then solves a short hop as
# RRTConnect; past the time limit of 0.25 s it gives up unsolved.
cat >"$SCRATCH/corridor.cfg" <<EOF
[problem]
name = corridor
robot = $SOURCE_DIR/jobs/meshes/block2d_robot.ply
world = $SOURCE_DIR/jobs/meshes/maze2d_world.obj
start.x = -15
start.y = -15
start.theta = 0
goal.x = sweep(-14 .. -9.5 step 0.5)
goal.y = -15
goal.theta = 0

[benchmark]
time_limit = 0.25
mem_limit = 1000
run_count = 3
seed = 21

[planner]
delayed.delay = sweep(0, 0.05, 0.1)
delayed.jitter = 0.3
rrtstar =
EOF
expect_exit 0 run_mpi 2 "$BENCH_MPI" --plugin "$PLUGIN" --out "$SCRATCH/base" "$SCRATCH/corridor.cfg"
[ "$(sql "$SCRATCH/base.db" "SELECT count(*) FROM runs")" = 120 ] || fail "not 120 runs"
[ "$(sql "$SCRATCH/base.db" "SELECT count(*) FROM runs WHERE solved = 0")" -gt 0 ] ||
    fail "every run solved: no unsolved run for PAR10 and the profile"

expect_exit 0 "$BENCH_MPI" summary "$SCRATCH/base.db" --suite
cat "$SCRATCH/out"
cp "$SCRATCH/out" "$SCRATCH/summary.out"
expect_output "suite corridor: 10 problems, 4 planners"
"$PYTHON" "$CHECK" summary "$SCRATCH/base.db" "$SCRATCH/summary.out" corridor ||
    fail "summary --suite differs from the oracle"

# The same study with delayed slower on every solved run: each problem's median time is
# larger, or unsolved in both (tied).
cp "$SCRATCH/base.db" "$SCRATCH/slower.db"
sql "$SCRATCH/slower.db" "UPDATE runs SET time = time * 2 + 0.1 WHERE solved = 1 AND plannerid IN
    (SELECT id FROM plannerConfigs WHERE name LIKE 'geometric_Delayed%')"
expect_exit 1 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/slower.db"
cp "$SCRATCH/out" "$SCRATCH/compare.out"
sed -n '/^over the 10 experiments/,$p' "$SCRATCH/compare.out"
expect_output "The verdict is the suite's"
grep -E '^  Delayed delay=0 .*WORSE$' "$SCRATCH/compare.out" >/dev/null ||
    fail "Delayed delay=0, slower on every problem it solves, is not WORSE over the set"
"$PYTHON" "$CHECK" compare "$SCRATCH/base.db" "$SCRATCH/slower.db" "$SCRATCH/compare.out" ||
    fail "compare's suite verdict differs from the oracle"
expect_exit 0 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/base.db"
expect_output "No significant regression."

# Errors: exit 2, naming what is wrong.
expect_exit 2 "$BENCH_MPI" summary "$SCRATCH/base.db" --suite --cost no_such_column
expect_output "--cost no_such_column"
expect_exit 2 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/slower.db" --cost no_such_column
expect_output "--cost no_such_column"
cp "$SCRATCH/base.db" "$SCRATCH/negative.db"
sql "$SCRATCH/negative.db" "UPDATE runs SET solution_length = -1
    WHERE id = (SELECT min(id) FROM runs WHERE solved = 1)"
expect_exit 2 "$BENCH_MPI" summary "$SCRATCH/negative.db" --suite --cost solution_length
expect_output "the cost \"solution_length\" has a negative value"
expect_exit 2 "$BENCH_MPI" summary "$SCRATCH/base.db" --suite --experiment corridor
expect_output "--suite and --experiment exclude each other"
cp "$SCRATCH/base.db" "$SCRATCH/one.db"
sql "$SCRATCH/one.db" "DELETE FROM experiments WHERE name != 'corridor_goal.x=-14'"
expect_exit 2 "$BENCH_MPI" summary "$SCRATCH/one.db" --suite
expect_output "has experiments of one name only"
echo "suite_cli: all checks passed"
