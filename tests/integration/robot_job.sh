#!/usr/bin/env bash
# jobs/arm.cfg (the project's own arm in its three problem sets) under mpirun -n 2: every task
# once, each problem an experiments row naming its robot, group, scene and request, the logs
# giving through ompl_benchmark_statistics what the database holds, summary pooling each set
# under its name; save_paths writing joint-space paths that `check --path` passes; and each
# problem's witness path (tests/data/robots/bench_arm_paths) passing `check --path`, a broken
# one not.
source "$(dirname "$0")/lib.sh"
mpi_cleanup_on_exit
arm="$SOURCE_DIR/jobs/robots/bench_arm"

# save_paths = all, so that the paths the runs found are checked below.
sed -e 's|robots/|'"$SOURCE_DIR"'/jobs/robots/|' -e 's/^seed = .*/&\nsave_paths = all/' \
    "$SOURCE_DIR/jobs/arm.cfg" >"$SCRATCH/arm.cfg"
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/arm" "$SCRATCH/arm.cfg"
db="$SCRATCH/arm.db"
# 11 problems x 2 planners x 2 runs.
[ "$(sql "$db" "SELECT COUNT(*) FROM runs")" -eq 44 ] || fail "not 44 runs"
[ "$(sql "$db" "SELECT COUNT(DISTINCT task_id) FROM runs")" -eq 44 ] || fail "task ids repeat"
[ "$(sql "$db" "SELECT COUNT(*) FROM runs WHERE solved = 1 AND correct_solution = 1")" -gt 0 ] ||
    fail "no run solved with a correct solution"
[ "$(sql "$db" "SELECT COUNT(*) FROM runs WHERE solved = 1 AND correct_solution = 0")" -eq 0 ] ||
    fail "a solved run's path fails the path check"
rows=$(sql "$db" "SELECT name || ' ' || robot || ' ' || planning_group || ' ' || problem
                  FROM experiments ORDER BY id")
[ "$(echo "$rows" | wc -l)" -eq 11 ] || fail "not 11 experiments rows: $rows"
echo "$rows" | grep -qx "shelf_bench_arm_problem=0001 bench_arm arm 1" ||
    fail "no row for shelf_bench_arm 1: $rows"
echo "$rows" | grep -qx "crate_bench_arm_problem=0003 bench_arm arm 3" ||
    fail "no row for crate_bench_arm 3: $rows"
scene=$(sql "$db" "SELECT scene FROM experiments WHERE name = 'table_bench_arm_problem=0002'")
[[ $scene == */table_bench_arm/scene0002.yaml ]] || fail "table 2's scene is '$scene'"
sql "$db" "SELECT setup FROM experiments WHERE name = 'table_bench_arm_problem=0002'" |
    grep -q "group arm: 6 variables" || fail "the setup does not describe the robot"

logs=("$SCRATCH"/arm.*.log)
[ "${#logs[@]}" -eq 11 ] || fail "${#logs[@]} logs, expected one per problem"
"${OMPL_ROUNDTRIP_CHECK:?}" "$db" "${logs[@]}" ||
    fail "round trip through ompl_benchmark_statistics differs"

expect_exit 0 "$BENCH_MPI" summary "$db"
expect_output "experiments shelf_bench_arm (4 pooled, shelf_bench_arm_problem=0001 to shelf_bench_arm_problem=0004): 16 runs"
expect_output "experiments crate_bench_arm (3 pooled"

# (A STRING column has numeric affinity in SQLite: the number "0001" is stored as 1.)

# A problem as a job of its own, for check --path: its scene and request.
problem_job() {  # SET NUMBER
    cat >"$SCRATCH/$1_$2.cfg" <<EOF
[problem]
urdf = $arm/bench_arm.urdf
srdf = $arm/bench_arm.srdf
scene = $arm/problems/$1/scene$2.yaml
request = $arm/problems/$1/request$2.yaml
[benchmark]
time_limit = 1
mem_limit = 1000
run_count = 1
[planner]
rrtconnect =
EOF
    echo "$SCRATCH/$1_$2.cfg"
}

# The paths the runs saved (the joint-space values of the group, a line a state): those of
# RRTConnect's first runs, one per problem.
with_path=$(sql "$db" "SELECT COUNT(*) FROM runs WHERE solution_length IS NOT NULL")
[ "$(ls "$SCRATCH"/*_bench_arm_problem=*.path | wc -l)" -eq "$with_path" ] ||
    fail "not a path for each of the $with_path runs with a solution"
checked=0
for path in "$SCRATCH"/*_bench_arm_problem=*_RRTConnect_0.path; do
    name=$(basename "$path")
    set=${name%%_problem=*}
    number=${name#*_problem=}
    number=${number:0:4}
    expect_exit 0 "$BENCH_MPI" check "$(problem_job "$set" "$number")" --path "$path"
    expect_output "0 invalid states, 0 invalid motions"
    checked=$((checked + 1))
done
[ "$checked" -gt 0 ] || fail "no path saved"

# The witness paths of the problems' generator.
for path in "$SOURCE_DIR"/tests/data/robots/bench_arm_paths/*/path*.path; do
    set=$(basename "$(dirname "$path")")
    number=$(basename "$path" .path)
    number=${number#path}
    expect_exit 0 "$BENCH_MPI" check "$(problem_job "$set" "$number")" --path "$path"
    expect_output "0 invalid states, 0 invalid motions"
done
# A broken witness path: its middle state moved into the table.
witness="$SOURCE_DIR/tests/data/robots/bench_arm_paths/table_bench_arm/path0001.path"
awk 'NR == 2 { print "0.3 0 1.2 1.5 0 0"; next } { print }' "$witness" >"$SCRATCH/broken.path"
# (Lift up, the arm bent down and forward through the table top.)
expect_exit 1 "$BENCH_MPI" check "$(problem_job table_bench_arm 0001)" --path "$SCRATCH/broken.path"
expect_output "path line 2: INVALID ("
# The same problem as a set of one (problems =, problems.numbers =): the path is checked too.
sed -e "s|^scene = .*|problems = $arm/problems/table_bench_arm|" \
    -e 's|^request = .*|problems.numbers = 1|' "$SCRATCH/table_bench_arm_0001.cfg" >"$SCRATCH/set_of_one.cfg"
expect_exit 1 "$BENCH_MPI" check "$SCRATCH/set_of_one.cfg" --path "$SCRATCH/broken.path"
expect_output "path line 2: INVALID ("
echo "arm.cfg: 44 runs, 11 experiments, round trip identical, sets pooled; $checked saved paths and the witness paths pass check --path, a broken one does not (as a problem and as a set of one)"
