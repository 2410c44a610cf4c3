#!/usr/bin/env bash
# The task farm's own cost, side by side for 1, 2, 4 and 8 workers on near-instant runs, and
# its parallel efficiency on 1-second runs (perf_farm_overhead: the real master, MPI
# transport, recorder and SQLite store; workers that spin for a fixed time instead of
# planning). With more ranks than cores the ranks share cores: read the 8-worker rows on a
# 2-core machine as an oversubscription measurement.
#   bash tests/perf/farm_benchmark.sh BUILD_DIR [instant runs, default 20000]
set -euo pipefail
build=${1:?usage: farm_benchmark.sh BUILD_DIR [RUNS]}
runs=${2:-20000}
program="$build/tests/perf/perf_farm_overhead"
flags=(--oversubscribe --bind-to none)
[ "$(id -u)" -ne 0 ] || flags+=(--allow-run-as-root)

printf "%7s %8s %9s %9s %12s %14s %12s %12s %11s\n" workers runs "run µs" "wall s" "runs/s" \
    "overhead µs" efficiency "master CPU" "median wait µs"
row() {
    local workers=$1 count=$2 micros=$3
    local errors
    errors=$(mktemp)
    local line
    line=$(mpirun -n $((workers + 1)) "${flags[@]}" "$program" "$count" "$micros" 2>"$errors")
    local wait
    wait=$(awk '/^wait/ { print $2 * 1e6 }' "$errors" | sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }')
    rm -f "$errors"
    printf "%s %14.1f\n" "$line" "$wait"
}
for workers in 1 2 4 8; do row "$workers" "$runs" 0; done
for workers in 1 2 4 8; do row "$workers" "$runs" 100; done
row 1 20 1000000
row 2 40 1000000
