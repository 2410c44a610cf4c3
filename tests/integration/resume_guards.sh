#!/usr/bin/env bash
# What resuming refuses: a second bench_mpi writing the same database while the first runs,
# a job that changed since its database was begun, and an existing database without
# --resume (never overwritten).
source "$(dirname "$0")/lib.sh"
cp "$SOURCE_DIR/tests/data/resume.cfg" "$SCRATCH/job.cfg"
sed -i "s#\.\./\.\./jobs/#$SOURCE_DIR/jobs/#" "$SCRATCH/job.cfg"
out="$SCRATCH/study"

"$BENCH_MPI" --out "$out" "$SCRATCH/job.cfg" >"$SCRATCH/first.out" 2>&1 &
first=$!
trap 'kill -CONT "$first" 2>/dev/null || true; rm -rf "$SCRATCH"' EXIT
# Once it has stored a run it holds the writer lock with its pid recorded; stopped, it cannot
# finish (and unlock) while the second one tries.
wait_until 120 "the first bench_mpi's first stored run" has_runs "$out.db" 1
kill -STOP "$first"
! has_runs "$out.db" 120 || fail "the first bench_mpi finished before the second could try"
expect_exit 2 "$BENCH_MPI" --resume --out "$out" "$SCRATCH/job.cfg"
expect_output "is being written by another bench_mpi (pid $first"
kill -CONT "$first"
wait "$first" || fail "the first bench_mpi failed"
[ "$(sql "$out.db" "SELECT COUNT(*) FROM runs")" -eq 120 ] || fail "the first job did not complete"
echo "a second writer is refused while the first runs"

expect_exit 2 "$BENCH_MPI" --out "$out" "$SCRATCH/job.cfg"
expect_output "already exists"
expect_output "--resume"

sed -i 's/^run_count = 30/run_count = 40/' "$SCRATCH/job.cfg"
line=$(grep -n '^run_count' "$SCRATCH/job.cfg" | cut -d: -f1)
expect_exit 2 "$BENCH_MPI" --resume --out "$out" "$SCRATCH/job.cfg"
expect_output "this job changed since"
expect_output "line $line: was 'run_count = 30', now 'run_count = 40'"
[ "$(sql "$out.db" "SELECT COUNT(*) FROM runs")" -eq 120 ] || fail "a refused resume changed the database"

# Resuming a job that is complete runs nothing and rewrites its log.
sed -i 's/^run_count = 40/run_count = 30/' "$SCRATCH/job.cfg"
rm "$out.log"
expect_exit 0 "$BENCH_MPI" --resume --out "$out" "$SCRATCH/job.cfg"
expect_output "0 runs on 1 worker"
[ -f "$out.log" ] || fail "the log was not written again"
echo "changed job refused, existing database never overwritten, complete job resumes to nothing"
