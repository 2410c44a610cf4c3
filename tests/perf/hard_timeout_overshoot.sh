#!/usr/bin/env bash
# How late the sandbox kills a planner that never returns: runs the fault plugin's Spin and
# SpinBlockSigterm planners (time_limit 0.5 s, grace 0.3 s) through bench_mpi and prints, per
# planner, the minimum, mean and maximum of the recorded time minus time_limit + grace. The
# fault injection test only checks the lower bound (a kill never comes early); this is the
# number to read for the upper one, which grows with the machine's load.
#   bash tests/perf/hard_timeout_overshoot.sh BUILD_DIR [runs per planner, default 20]
set -euo pipefail
build=${1:?usage: hard_timeout_overshoot.sh BUILD_DIR [RUNS]}
runs=${2:-20}
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
bench_mpi="$build/bench_mpi"
plugin="$build/tests/fault_injection/libbench_mpi_fault_planners.so"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/hard_timeout.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

sed -n '/^\[problem\]/,/^\[planner\]/p' "$source_dir/tests/data/faults.cfg" |
    sed -e "s#\.\./\.\./jobs/#$source_dir/jobs/#" -e "s/^run_count = .*/run_count = $runs/" \
        >"$scratch/job.cfg"
printf 'spin =\nspinblocksigterm =\n' >>"$scratch/job.cfg"
"$bench_mpi" --plugin "$plugin" --out "$scratch/out" "$scratch/job.cfg" >"$scratch/log" 2>&1 ||
    { cat "$scratch/log" >&2; exit 1; }
printf "%-28s %5s %9s %9s %9s  (seconds past time_limit + grace = 0.8)\n" planner runs min mean max
sqlite3 -batch -noheader -separator ' ' "$scratch/out.db" \
    "SELECT p.name, COUNT(*), MIN(r.time) - 0.8, AVG(r.time) - 0.8, MAX(r.time) - 0.8
     FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid GROUP BY p.name ORDER BY p.name" |
    while read -r name count low mean high; do
        printf "%-28s %5d %9.4f %9.4f %9.4f\n" "$name" "$count" "$low" "$mean" "$high"
    done
