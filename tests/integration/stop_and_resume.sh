#!/usr/bin/env bash
# SIGTERM to mpirun (which forwards it to every rank, and SIGKILLs them a second later):
# the master stops handing out tasks, writes the log of what is done before the ranks are
# killed, says how to resume, and marks the job stopped (mpirun's own exit status after a
# signal is Open MPI's, 1; without mpirun bench_mpi exits 3). A resume completes the job
# exactly. Then the same with SIGINT and SIGUSR1 without mpirun.
source "$(dirname "$0")/lib.sh"
job="$SOURCE_DIR/tests/data/resume.cfg"
runs=120
mpi_cleanup_on_exit

out="$SCRATCH/farm"
farm_in_background "$job" "$out"
# Stopped once runs are being stored, so that some are and some are not.
wait_until 120 "a first stored run" has_runs "$out.db" 1
kill -TERM "$pid"
status=0
wait "$pid" || status=$?
cat "$SCRATCH/out" | tail -5
[ "$status" -ne 0 ] || fail "mpirun reported success after SIGTERM"
expect_output "stopped by signal 15"
expect_output "bench_mpi --resume --out $out"
[ "$(sql "$out.db" "SELECT value FROM bench_job WHERE key = 'state'")" = stopped ] || fail "the job is not marked stopped"
stored=$(sql "$out.db" "SELECT COUNT(*) FROM runs")
[ "$stored" -gt 0 ] && [ "$stored" -lt $runs ] || fail "$stored runs stored when stopped"
"${OMPL_ROUNDTRIP_CHECK:?}" "$out.db" "$out.log" >/dev/null || fail "the log written at the stop is not the database's"
echo "SIGTERM to mpirun: stopped with $stored of $runs runs, log written"
expect_exit 0 run_mpi 3 "$BENCH_MPI" --resume --out "$out" "$job"
expect_output "resuming: $stored of $runs runs are stored already"
[ "$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")" = "$runs $runs" ] || fail "resume did not complete the job exactly"
[ "$(sql "$out.db" "SELECT value FROM bench_job WHERE key = 'state'")" = complete ] || fail "the job is not marked complete"

for signal in INT USR1; do
    out="$SCRATCH/local_$signal"
    "$BENCH_MPI" --out "$out" "$job" >"$SCRATCH/out" 2>&1 &
    pid=$!
    wait_until 120 "SIG$signal: a first stored run" has_runs "$out.db" 1
    kill -"$signal" "$pid"
    status=0
    wait "$pid" || status=$?
    [ "$status" -eq 3 ] || { cat "$SCRATCH/out"; fail "SIG$signal: exit $status, expected 3"; }
    "${OMPL_ROUNDTRIP_CHECK:?}" "$out.db" "$out.log" >/dev/null || fail "SIG$signal: log differs"
    expect_exit 0 "$BENCH_MPI" --resume --out "$out" "$job"
    [ "$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")" = "$runs $runs" ] || fail "SIG$signal: resume incomplete"
    echo "SIG$signal without mpirun: stopped, logged, resumed to completion"
done
