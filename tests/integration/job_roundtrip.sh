#!/usr/bin/env bash
# Runs a job from jobs/ and checks what it wrote: every task once in the database, and the
# log(s) giving the same experiments, planner configurations, runs and progress rows through
# OMPL's own ompl_benchmark_statistics as our database holds.
#   job_roundtrip.sh JOB.cfg EXPECTED_RUNS [--ranks N] [bench_mpi options...]
# With --ranks N it runs under mpirun -n N, else as one process.
source "$(dirname "$0")/lib.sh"
job=$1
expected_runs=$2
shift 2
launch=()
if [ "${1:-}" = --ranks ]; then
    launch=(run_mpi "$2")
    shift 2
fi

out="$SCRATCH/result"
expect_exit 0 "${launch[@]}" "$BENCH_MPI" --out "$out" "$@" "$SOURCE_DIR/jobs/$job"
[ -f "$out.db" ] || fail "no database"
# The closing output in order, under mpirun too (which forwards stdout and stderr each on its
# own): the summary table, then the job's closing lines and nothing after them.
awk '/^experiment .*: [0-9]+ runs in / { closing = 1 }
     closing && !/^(experiment .*: [0-9]+ runs in |master: |database: |log: )/ { bad = bad "\n" $0 }
     END { if (!closing || bad != "") { print "after the closing lines:" bad; exit 1 } }' \
    "$SCRATCH/out" || fail "the closing output is out of order: $(cat "$SCRATCH/out")"

runs=$(sql "$out.db" "SELECT COUNT(*) FROM runs")
[ "$runs" -eq "$expected_runs" ] || fail "$runs runs stored, expected $expected_runs"
distinct=$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) FROM runs")
[ "$distinct" -eq "$expected_runs" ] || fail "task ids are not unique: $distinct distinct"
max_id=$(sql "$out.db" "SELECT MAX(task_id) FROM runs")
[ "$max_id" -eq $((expected_runs - 1)) ] || fail "task ids do not cover the matrix"
nulls=$(sql "$out.db" "SELECT COUNT(*) FROM runs WHERE run_seed IS NULL OR time IS NULL OR status IS NULL")
[ "$nulls" -eq 0 ] || fail "$nulls runs lack seed, time or status"

logs=("$out".log)
[ -f "${logs[0]}" ] || logs=("$out".*.log)
"${OMPL_ROUNDTRIP_CHECK:?}" "$out.db" "${logs[@]}" || fail "round trip through ompl_benchmark_statistics differs"
echo "$job: $runs runs, ${#logs[@]} log(s), round trip identical"
