#!/usr/bin/env bash
# MotionBenchMaker's Panda problems (skipped when the folder is absent): RRTConnect solves the
# first two problems of each of the four scenarios, each run's path is correct by its own check,
# and each saved path passes `bench_mpi check --path` (the states and motions checked again, by
# a separate program on a freshly loaded problem).
source "$(dirname "$0")/lib.sh"
panda=${BENCH_MPI_MBM_PANDA:-}
[ -f "$panda/panda.urdf" ] || skip "MotionBenchMaker Panda folder not available"

job="$SCRATCH/panda.cfg"
{
    printf '[problem]\nurdf = %s\nsrdf = %s\nproblems.count = 2\n' "$panda/panda.urdf" "$panda/panda.srdf"
    printf '[benchmark]\ntime_limit = 10\nmem_limit = 2000\nrun_count = 1\nseed = 5\nsave_paths = all\n'
    printf '[planner]\nrrtconnect =\n'
    for scenario in box table_pick table_under_pick bookshelf_small; do
        printf '[experiment]\n[problem]\nproblems = %s\n' "$panda/problems/${scenario}_panda"
    done
} >"$job"
expect_exit 0 "$BENCH_MPI" --out "$SCRATCH/panda" "$job"
db="$SCRATCH/panda.db"
[ "$(sql "$db" "SELECT COUNT(*) FROM runs WHERE solved = 1 AND correct_solution = 1")" -eq 8 ] ||
    fail "not 8 runs solved with correct solutions: $(sql "$db" "SELECT solved, correct_solution FROM runs")"
checked=0
for path in "$SCRATCH"/*_panda_problem=*.path; do
    name=$(basename "$path")
    set=${name%%_problem=*}
    number=${name#*_problem=}
    number=${number:0:4}
    cat >"$SCRATCH/one.cfg" <<EOF2
[problem]
urdf = $panda/panda.urdf
srdf = $panda/panda.srdf
scene = $panda/problems/$set/scene$number.yaml
request = $panda/problems/$set/request$number.yaml
[benchmark]
time_limit = 1
mem_limit = 1000
run_count = 1
[planner]
rrtconnect =
EOF2
    expect_exit 0 "$BENCH_MPI" check "$SCRATCH/one.cfg" --path "$path"
    expect_output "0 invalid states, 0 invalid motions"
    checked=$((checked + 1))
done
[ "$checked" -eq 8 ] || fail "$checked paths saved, expected 8"
echo "Panda: 8 problems solved by RRTConnect, 8 saved paths pass check --path"
