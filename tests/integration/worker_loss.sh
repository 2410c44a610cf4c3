#!/usr/bin/env bash
# A worker rank that dies (SIGKILL, as when a node is lost): Open MPI aborts the whole job,
# the database stays intact, and a resume completes the rest exactly.
source "$(dirname "$0")/lib.sh"
job="$SOURCE_DIR/tests/data/resume.cfg"
runs=120
mpi_cleanup_on_exit
out="$SCRATCH/farm"
farm_in_background "$job" "$out"
# Killed once the farm is under way: rank 1 has joined and runs are being stored.
worker_at_work() {
    has_runs "$out.db" 6 || return 1
    worker=$(sql "$out.db" "SELECT pid FROM bench_workers WHERE rank = 1" 2>/dev/null || true)
    [ -n "$worker" ]
}
wait_until 120 "worker rank 1 at work (6 runs stored)" worker_at_work
kill -9 "$worker"
status=0
wait "$pid" || status=$?
[ "$status" -ne 0 ] || fail "mpirun reported success after a worker was killed"
[ "$(sql "$out.db" "PRAGMA integrity_check")" = ok ] || fail "integrity_check failed"
stored=$(sql "$out.db" "SELECT COUNT(*) FROM runs")
echo "worker rank 1 killed: mpirun exited $status with $stored runs stored"
for i in $(seq 1 300); do [ -z "$(sandbox_processes)" ] && break; sleep 0.1; done
[ -z "$(sandbox_processes)" ] || fail "sandbox processes left: $(sandbox_processes)"
expect_exit 0 run_mpi 3 "$BENCH_MPI" --resume --out "$out" "$job"
[ "$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")" = "$runs $runs" ] || fail "resume incomplete"
echo "resumed to completion"
