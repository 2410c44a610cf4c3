#!/usr/bin/env bash
# Nothing lost: SIGKILL the master at random moments, 20 times, resuming each time. Every
# cycle leaves no database or one that passes integrity_check, holds its experiment and what a
# resume checks, and each stored task once; the last resume completes the job, and the result
# equals a run that was never killed.
source "$(dirname "$0")/lib.sh"
job="$SOURCE_DIR/tests/data/resume.cfg"
runs=120

expect_exit 0 "$BENCH_MPI" --out "$SCRATCH/clean" "$job"
outcome_of "$SCRATCH/clean.db" >"$SCRATCH/clean.txt"

out="$SCRATCH/killed"
RANDOM=7
before=0
for cycle in $(seq 1 20); do
    "$BENCH_MPI" --resume --out "$out" "$job" >"$SCRATCH/cycle.out" 2>&1 &
    pid=$!
    sleep "0.$((RANDOM % 6 + 1))"
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    for i in $(seq 1 300); do [ -z "$(sandbox_processes)" ] && break; sleep 0.1; done
    [ -z "$(sandbox_processes)" ] || fail "cycle $cycle: sandbox processes outlived the master"
    [ -f "$out.db" ] || continue  # killed before the database had its name
    [ "$(sql "$out.db" "PRAGMA integrity_check")" = ok ] || fail "cycle $cycle: integrity_check failed"
    # The database appears with its tables, its experiment and what a resume checks, or not at all.
    [ "$(sql "$out.db" "SELECT COUNT(*) FROM experiments")" -eq 1 ] ||
        fail "cycle $cycle: a database without its experiment"
    [ "$(sql "$out.db" "SELECT COUNT(*) FROM bench_job WHERE key IN ('job text', 'seed', 'bench_mpi version')")" -eq 3 ] ||
        fail "cycle $cycle: a database without the values a resume checks"
    # A kill may come before the first run is stored, when runs has no task_id column yet.
    stored=$(sql "$out.db" "SELECT COUNT(*) FROM runs")
    distinct=0
    [ "$stored" -eq 0 ] || distinct=$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) FROM runs")
    [ "$stored" -eq "$distinct" ] || fail "cycle $cycle: a task stored twice ($stored rows, $distinct tasks)"
    [ "$stored" -ge "$before" ] || fail "cycle $cycle: runs were lost ($before before, $stored now)"
    before=$stored
done
echo "after 20 kills: $before of $runs runs stored"
expect_exit 0 "$BENCH_MPI" --resume --out "$out" "$job"
[ "$(sql "$out.db" "SELECT COUNT(*) FROM runs")" -eq $runs ] || fail "not every task stored once"
[ "$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) FROM runs")" -eq $runs ] || fail "a task twice"
[ ! -e "$SCRATCH/.killed.db.creating" ] || fail "a killed creation's file is left"
outcome_of "$out.db" >"$SCRATCH/killed.txt"
diff "$SCRATCH/clean.txt" "$SCRATCH/killed.txt" || fail "results differ from the run that was never killed"
"${OMPL_ROUNDTRIP_CHECK:?}" "$out.db" "$out.log" >/dev/null || fail "round trip differs"
echo "resumed to completion: $runs runs, each once, equal to the clean run"
