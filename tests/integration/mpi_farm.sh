#!/usr/bin/env bash
# The MPI farm: real mpirun jobs of 2, 3, 4 and 5 ranks (oversubscribed). Each database holds
# exactly the matrix, names every worker and its node, round-trips through
# ompl_benchmark_statistics, and holds the same results, task by task, as the run without
# mpirun for these clock-independent planners.
source "$(dirname "$0")/lib.sh"
job="$SOURCE_DIR/tests/data/deterministic.cfg"
runs=24
outcome="SELECT task_id, status, graph_states, graph_motions, solution_length, simplified_solution_length FROM runs ORDER BY task_id"

expect_exit 0 "$BENCH_MPI" --out "$SCRATCH/alone" "$job"
sql "$SCRATCH/alone.db" "$outcome" >"$SCRATCH/alone.txt"
[ "$(wc -l <"$SCRATCH/alone.txt")" -eq $runs ] || fail "single-process run stored $(wc -l <"$SCRATCH/alone.txt") runs"

for ranks in 2 3 4 5; do
    out="$SCRATCH/n$ranks"
    expect_exit 0 run_mpi "$ranks" "$BENCH_MPI" --out "$out" "$job"
    expect_output "$runs runs on $((ranks - 1)) worker"
    [ "$(sql "$out.db" "SELECT COUNT(*) FROM runs")" -eq $runs ] || fail "-n $ranks: wrong run count"
    [ "$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) FROM runs")" -eq $runs ] || fail "-n $ranks: a task twice"
    [ "$(sql "$out.db" "SELECT COUNT(*) FROM bench_workers")" -eq $((ranks - 1)) ] || fail "-n $ranks: workers table"
    [ "$(sql "$out.db" "SELECT COUNT(*) FROM bench_nodes WHERE cpuinfo LIKE '%Architecture%'")" -ge 1 ] || fail "-n $ranks: nodes table lacks cpuinfo"
    unattributed=$(sql "$out.db" "SELECT COUNT(*) FROM runs WHERE worker_rank NOT IN (SELECT rank FROM bench_workers) OR node_id NOT IN (SELECT id FROM bench_nodes)")
    [ "$unattributed" -eq 0 ] || fail "-n $ranks: $unattributed runs name no known worker"
    "${OMPL_ROUNDTRIP_CHECK:?}" "$out.db" "$out.log" >/dev/null || fail "-n $ranks: round trip differs"
    sql "$out.db" "$outcome" >"$SCRATCH/n$ranks.txt"
    diff "$SCRATCH/alone.txt" "$SCRATCH/n$ranks.txt" || fail "-n $ranks: results differ from the single-process run"
    used=$(sql "$out.db" "SELECT COUNT(DISTINCT worker_rank) FROM runs")
    echo "-n $ranks: $runs runs on $used of $((ranks - 1)) workers, identical to the single-process run"
done
