#!/usr/bin/env bash
# bench_mpi compare: on hand-written databases whose numbers are checked by hand (scipy's in
# the comments), on a planner made slower on purpose (the fault plugin's `delayed`, two jobs
# under mpirun -n 2), on a change within noise (other seeds), and its usage errors.
source "$(dirname "$0")/lib.sh"
PLUGIN=${FAULT_PLUGIN:?run through ctest}

# expect_row TEXT: the last command's output has a line with TEXT, runs of spaces taken as one.
expect_row() {
    tr -s ' ' <"$SCRATCH/out" | grep -qF -- "$1" || { cat "$SCRATCH/out" >&2; fail "no row with: $1"; }
}

# planner_block NAME COSTS RUN...: one planner of an OMPL log. Each RUN is "SOLVED TIME".
# COSTS is -, or "progress C..." (the progress property best cost, one sample per run at 1 s,
# as AnytimePathShortening records it), or "run C..." (the run property best cost, as OMPL
# copies it from the progress property for RRTstar and PRM).
planner_block() {
    local name=$1 costs=($2) run i
    shift 2
    printf '%s\n0 common properties\n' "$name"
    if [ "${costs[0]}" = run ]; then
        printf '3 properties for each run\nbest cost REAL\nsolved BOOLEAN\ntime REAL\n'
    else
        printf '2 properties for each run\nsolved BOOLEAN\ntime REAL\n'
    fi
    printf '%s runs\n' "$#"
    for ((i = 1; i <= $#; i++)); do
        [ "${costs[0]}" = run ] && printf '%s; ' "${costs[$i]}"
        # shellcheck disable=SC2086
        printf '%s; %s; \n' ${!i}
    done
    if [ "${costs[0]}" = progress ]; then
        printf '2 progress properties for each run\nbest cost REAL\ntime REAL\n%s runs\n' "$#"
        for ((i = 1; i <= $#; i++)); do printf '%s,1,;\n' "${costs[$i]}"; done
    fi
    echo .
}

# hand_log FILE PLANNERS: an OMPL log of experiment "hand" with the planner blocks on stdin.
hand_log() {
    {
        printf 'OMPL version 1.5.2\nExperiment hand\nRunning on handhost\n'
        printf 'Starting at 2026-12-17 08:00:00\n<<<|\n|>>>\n<<<|\n|>>>\n1 is the random seed\n'
        printf '5 seconds per run\n1000 MB per run\n10 runs per planner\n'
        printf '1 seconds spent to collect the data\n0 enum types\n%s planners\n' "$2"
        cat
    } >"$1"
}

# tenths SOLVED FROM TO: the runs "SOLVED FROM/10" ... "SOLVED TO/10".
tenths() {
    local i
    for ((i = $2; i <= $3; i++)); do printf '%s 0.%s\n' "$1" "$i"; done | sed 's/0\.10$/1.0/'
}

# Base: RRT solves 10 of 10, times 0.1 ... 1.0; RRTstar and PRMstar solve 10 of 10 in 0.5 s
# each, final costs 1 ... 10 and 2 ... 11. New: RRT solves 5 of 10 (same times); RRTstar has
# costs 11 ... 20, PRMstar 0.1 ... 1.0; EST only in the new one.
mapfile -t rrt_base < <(tenths 1 1 10)
mapfile -t rrt_new < <(tenths 1 1 5; tenths 0 6 10)
mapfile -t star < <(for i in $(seq 10); do echo "1 0.5"; done)
{
    planner_block geometric_RRT - "${rrt_base[@]}"
    planner_block geometric_RRTstar "progress $(seq -s ' ' 1 10)" "${star[@]}"
    planner_block geometric_PRMstar "run $(seq -s ' ' 2 11)" "${star[@]}"
} | hand_log "$SCRATCH/base.log" 3
{
    planner_block geometric_RRT - "${rrt_new[@]}"
    planner_block geometric_RRTstar "progress $(seq -s ' ' 11 20)" "${star[@]}"
    planner_block geometric_PRMstar "run $(tenths 1 1 10 | cut -d' ' -f2 | tr '\n' ' ')" "${star[@]}"
    planner_block geometric_EST - "1 0.2"
} | hand_log "$SCRATCH/new.log" 4
expect_exit 0 "$BENCH_MPI" import "$SCRATCH/base.db" "$SCRATCH/base.log"
expect_exit 0 "$BENCH_MPI" import "$SCRATCH/new.db" "$SCRATCH/new.log"

expect_exit 1 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/new.db"
expect_output "only in $SCRATCH/new.db: experiment hand, planner EST"
# RRT: Wilson intervals of 10/10 [72.2%, 100%] and 5/10 [23.7%, 76.3%]; Fisher on
# [[10, 0], [5, 5]]: p = 0.0325; Holm over the three success tests (the others p = 1): 3 x
# 0.0325 = 0.0975, so no verdict. Median time 0.55, interval [x(2), x(9)] = [0.2, 0.9] (m = 10: j = 2).
expect_row "RRT solved 10/10 100.0% [72.2%, 100.0%] 5/10 50.0% [23.7%, 76.3%] -50.0 pt Fisher 0.0325 0.0975"
expect_row "median time 0.55 [0.2, 0.9] 0.55 [0.2, 0.9] x1 A12 0.5 negligible, U asymptotic 1 1"
# RRTstar (progress): final costs 11..20 against 1..10: U = 100, A12 = 1, p = 1.83e-4
# (asymptotic, as scipy.stats.mannwhitneyu: 0.00018267). PRMstar (run property): 0.1..1.0
# against 2..11: U = 0, A12 = 0, the same p. Holm over the two: 2 x 1.83e-4 = 3.65e-4 for both,
# RRTstar's WORSE, PRMstar's better.
expect_row "final cost 5.5 [2, 9] 15.5 [12, 19] x2.818 A12 1 large, U asymptotic 0.000183 0.000365 WORSE"
expect_row "final cost 6.5 [3, 10] 0.55 [0.2, 0.9] x0.08462 A12 0 large, U asymptotic 0.000183 0.000365 better"
expect_output "A significant regression: exit status 1."
# A run without a solved value is left out of the rate, as summary does: RRT's five unsolved
# runs of new with solved NULL leave 5/5, Wilson [56.6%, 100%]; Fisher on [[10, 0], [5, 0]]: p = 1.
cp "$SCRATCH/new.db" "$SCRATCH/unknown.db"
sqlite3 "$SCRATCH/unknown.db" "UPDATE runs SET solved = NULL WHERE solved = 0 AND plannerid IN
    (SELECT id FROM plannerConfigs WHERE name = 'geometric_RRT')"
expect_exit 1 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/unknown.db"
expect_row "RRT solved 10/10 100.0% [72.2%, 100.0%] 5/5 100.0% [56.6%, 100.0%] +0.0 pt Fisher 1 1"
# The same database against itself: nothing changed.
expect_exit 0 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/base.db"
expect_output "No significant regression."

# A planner made slower on purpose: `delayed` sleeps delay + jitter * u (u from the run's
# seed) and then solves a short hop as RRTConnect. Base and noise differ in the seed only
# (their times are two samples of one distribution: p = 0.92 for these seeds); slow adds 0.3 s.
delayed_job() {  # delayed_job NAME SEED DELAY
    {
        maze_problem corridor -14 -15 0
        cat <<EOF
[benchmark]
time_limit = 5
mem_limit = 1000
run_count = 20
seed = $2

[planner]
delayed.delay = $3
delayed.jitter = 0.2
EOF
    } >"$SCRATCH/$1.cfg"
    expect_exit 0 run_mpi 2 "$BENCH_MPI" --plugin "$PLUGIN" --out "$SCRATCH/$1" "$SCRATCH/$1.cfg"
}
delayed_job base_delayed 3 0
delayed_job noise_delayed 5 0
delayed_job slow_delayed 3 0.3

expect_exit 1 "$BENCH_MPI" compare "$SCRATCH/base_delayed.db" "$SCRATCH/slow_delayed.db"
cat "$SCRATCH/out"
expect_output "A12 1 large"
grep -F "median time" "$SCRATCH/out" | grep -qF WORSE || fail "the slower planner's time is not WORSE"
expect_exit 0 "$BENCH_MPI" compare "$SCRATCH/base_delayed.db" "$SCRATCH/noise_delayed.db"
cat "$SCRATCH/out"
expect_output "No significant regression."

# Usage errors: exit 2 with a message naming what is wrong.
expect_exit 2 "$BENCH_MPI" compare "$SCRATCH/base.db"
expect_output "'compare' needs two databases, BASE.db and NEW.db"
expect_exit 2 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/new.db" "$SCRATCH/new.db"
expect_output "unexpected argument"
expect_exit 2 "$BENCH_MPI" compare "$SCRATCH/base.db" --resume "$SCRATCH/new.db"
expect_output "--resume is an option of 'bench_mpi', not of 'bench_mpi compare'"
expect_exit 2 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/missing.db"
expect_output "$SCRATCH/missing.db"
expect_exit 2 "$BENCH_MPI" compare "$SCRATCH/base.db" "$SCRATCH/base_delayed.db"
expect_output "no experiment and planner of the same names in both databases"
expect_exit 0 "$BENCH_MPI" compare --help
expect_output "Usage: bench_mpi compare BASE.db NEW.db"
echo "compare_cli: all checks passed"
