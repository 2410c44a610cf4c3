#!/usr/bin/env bash
# jobs/sweep.cfg, a problem sweep (three passage widths) by a planner sweep (RRT's range at
# four values) and RRTConnect, under mpirun: --dry-run shows the expansion; the database holds
# one planner configuration per value, named and set by it, and one experiment per width with
# its `world` column; ompl_benchmark_statistics reads the same back from the logs; the bound
# on sweeps and --allow-large-sweep; a grown sweep keeps the other values' seeds, and resuming
# a job whose sweep grew is refused, naming the line.
source "$(dirname "$0")/lib.sh"
cp -r "$SOURCE_DIR/jobs" "$SCRATCH/jobs"
job="$SCRATCH/jobs/sweep.cfg"
out="$SCRATCH/sweep"
widths=(1.6 2.4 4)
ranges=(2 4 8 16)
range_line=$(grep -n '^rrt.range = sweep(2, 4, 8, 16)$' "$job" | cut -d: -f1)
[ -n "$range_line" ] || fail "jobs/sweep.cfg lacks its range sweep"

# The expansion: 3 experiments x (4 RRT + RRTConnect) x 3 runs of at most 0.5 s.
expect_exit 0 "$BENCH_MPI" --dry-run "$job"
for width in "${widths[@]}"; do
    expect_output "'passage2d_world=passage2d_${width}_world.obj': SE2, 5 planner instances x 3 runs = 15 runs"
    expect_output "swept: world = meshes/passage2d_${width}_world.obj"
done
expect_output "  geometric_RRT range=2  (rrt, $job:$((range_line - 1)))"
for range in 4 8 16; do
    expect_output "  geometric_RRT range=$range  (rrt, $job:$((range_line - 1))): as geometric_RRT range=2 but range = $range"
done
expect_output "total: 3 experiments, 15 planner instances, 45 runs; worst-case compute time 22.5 s"
[ "$(grep -c '^  geometric_' "$SCRATCH/out")" -eq 15 ] || fail "the dry run does not list 15 instances"
echo "the dry run lists the expansion"

expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$out" "$job"
[ "$(sql "$out.db" "SELECT COUNT(*) FROM runs")" -eq 45 ] || fail "not 45 runs"

# One configuration per value in each experiment, named by it and holding it in its settings.
expected_names=$(printf '%s\n' "geometric_RRT range=16" "geometric_RRT range=2" \
    "geometric_RRT range=4" "geometric_RRT range=8" "geometric_RRTConnect")
[ "$(sql "$out.db" "SELECT DISTINCT name FROM plannerConfigs ORDER BY name")" = "$expected_names" ] ||
    fail "planner configurations: $(sql "$out.db" "SELECT DISTINCT name FROM plannerConfigs")"
for range in "${ranges[@]}"; do
    [ "$(sql "$out.db" "SELECT COUNT(*) FROM plannerConfigs WHERE name = 'geometric_RRT range=$range'
        AND instr(settings, ';range = $range' || char(10) || ';') > 0")" -ge 1 ] ||
        fail "geometric_RRT range=$range lacks range = $range in its settings"
done
# One experiments row per width, its world in the `world` column; 3 runs of each instance.
experiments="SELECT name, world FROM experiments ORDER BY world"
expected_experiments=$(for width in "${widths[@]}"; do
    echo "passage2d_world=passage2d_${width}_world.obj|meshes/passage2d_${width}_world.obj"; done)
[ "$(sql "$out.db" "$experiments")" = "$expected_experiments" ] ||
    fail "experiments: $(sql "$out.db" "$experiments")"
runs_per_instance="SELECT e.world, p.name, COUNT(*) FROM runs r
    JOIN experiments e ON e.id = r.experimentid JOIN plannerConfigs p ON p.id = r.plannerid
    GROUP BY e.world, p.name HAVING COUNT(*) = 3"
[ "$(sql "$out.db" "$runs_per_instance" | wc -l)" -eq 15 ] || fail "not 3 runs of each instance"
echo "database: 5 planner configurations, 3 experiments with their world, 3 runs each"

# OMPL's own reader makes the same experiments, columns and values of the logs.
logs=("$out".*.log)
[ "${#logs[@]}" -eq 3 ] || fail "not one log per experiment: ${logs[*]}"
"${OMPL_ROUNDTRIP_CHECK:?}" "$out.db" "${logs[@]}" || fail "round trip through ompl_benchmark_statistics differs"
/usr/bin/ompl_benchmark_statistics "${logs[@]}" -d "$SCRATCH/statistics.db" >/dev/null
[ "$(sql "$SCRATCH/statistics.db" "$experiments")" = "$expected_experiments" ] ||
    fail "ompl_benchmark_statistics' experiments: $(sql "$SCRATCH/statistics.db" "$experiments")"
[ "$(sql "$SCRATCH/statistics.db" "$runs_per_instance" | wc -l)" -eq 15 ] ||
    fail "ompl_benchmark_statistics does not read 3 runs of each instance"
echo "ompl_benchmark_statistics reads the same experiments and world values from the logs"

# A sweep past the bound is refused, naming its line, unless confirmed.
sed "s/^rrt.range = sweep(2, 4, 8, 16)$/rrt.range = sweep(1 .. 3334 step 1)/" "$job" >"$SCRATCH/jobs/large.cfg"
expect_exit 2 "$BENCH_MPI" --dry-run "$SCRATCH/jobs/large.cfg"
expect_output "$SCRATCH/jobs/large.cfg:$range_line"
expect_output "--allow-large-sweep"
expect_exit 2 "$BENCH_MPI" check "$SCRATCH/jobs/large.cfg"
expect_output "$SCRATCH/jobs/large.cfg:$range_line"
expect_exit 0 "$BENCH_MPI" --dry-run --allow-large-sweep "$SCRATCH/jobs/large.cfg"
expect_output "total: 3 experiments, 10005 planner instances, 30015 runs"
echo "a sweep past the bound: exit 2 naming line $range_line; passes with --allow-large-sweep"

# A value added to the sweep leaves the others' seeds as they were (the grown sweep, one run
# each: run 0 has the seed of run 0 in the first job), and the grown job cannot resume the
# first's database.
sed -i "s/^rrt.range = sweep(2, 4, 8, 16)$/rrt.range = sweep(2, 4, 8, 16, 32)/" "$job"
sed "s/^run_count = 3$/run_count = 1/" "$job" >"$SCRATCH/jobs/grown.cfg"
expect_exit 0 "$BENCH_MPI" --out "$SCRATCH/grown" "$SCRATCH/jobs/grown.cfg"
[ "$(sql "$SCRATCH/grown.db" "SELECT COUNT(*) FROM runs")" -eq 18 ] || fail "the grown sweep did not run 18 runs"
seeds="SELECT e.world, p.name, r.run_seed FROM runs r JOIN experiments e ON e.id = r.experimentid
    JOIN plannerConfigs p ON p.id = r.plannerid"
sql "$out.db" "$seeds" | sort >"$SCRATCH/seeds_before"
sql "$SCRATCH/grown.db" "$seeds" | grep -v '|geometric_RRT range=32|' | sort >"$SCRATCH/seeds_grown"
[ "$(wc -l <"$SCRATCH/seeds_grown")" -eq 15 ] || fail "the grown run lacks the old values"
comm -23 "$SCRATCH/seeds_grown" "$SCRATCH/seeds_before" >"$SCRATCH/seeds_changed"
[ ! -s "$SCRATCH/seeds_changed" ] || fail "seeds changed when the sweep grew: $(cat "$SCRATCH/seeds_changed")"
echo "a grown sweep keeps the other values' seeds"

expect_exit 2 "$BENCH_MPI" --resume --out "$out" "$job"
expect_output "this job changed since"
expect_output "line $range_line: was 'rrt.range = sweep(2, 4, 8, 16)', now 'rrt.range = sweep(2, 4, 8, 16, 32)'"
[ "$(sql "$out.db" "SELECT COUNT(*) FROM runs")" -eq 45 ] || fail "a refused resume changed the database"
echo "resuming a grown sweep is refused, naming line $range_line"
