#!/usr/bin/env bash
# The sandbox's cost end to end: jobs/quick2d.cfg with run_count RUNS in each of the three ways
# a worker runs tasks (in its own process with --in-process, a sandboxed process per run, and
# batch mode, `batch = 1`). The machine's load drifts, so each mode's runs are made in ROUNDS
# rounds, the three modes taking turns, each round on a seed of its own that all three share
# (every mode runs the same runs); each mode's rounds are merged into one database. Prints
# each mode's wall time, its overhead per run against in-process, the load average around
# each round, and `bench_mpi compare` of each sandboxed mode against in-process: Mann-Whitney U
# on each planner's `time` (the planner's own clock), Holm-corrected.
#   bash tests/perf/modes_end_to_end.sh BUILD_DIR [RUNS, default 300] [ROUNDS, default 5]
set -euo pipefail
build=${1:?usage: modes_end_to_end.sh BUILD_DIR [RUNS] [ROUNDS]}
runs=${2:-300}
rounds=${3:-5}
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
bench_mpi="$build/bench_mpi"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# quick2d.cfg with absolute mesh paths, RUNS / ROUNDS runs and seed SEED; with `batch = 1` for
# batch mode.
job() {
    local batch=()
    [ "$1" != batch ] || batch=(-e '/^\[benchmark\]/a batch = 1')
    sed -e "s|^robot = meshes/|robot = $source_dir/jobs/meshes/|" \
        -e "s|^world = meshes/|world = $source_dir/jobs/meshes/|" \
        -e "s|^run_count = .*|run_count = $((runs / rounds))|" -e "s|^seed = .*|seed = $2|" \
        "${batch[@]}" "$source_dir/jobs/quick2d.cfg"
}

planners=$(sed -n '/^\[planner\]/,$p' "$source_dir/jobs/quick2d.cfg" | grep -cE '^[a-z]+ =')
total=$((runs / rounds * rounds * planners))
modes=(in-process per-run batch)
declare -A wall
for mode in "${modes[@]}"; do wall[$mode]=0; done
echo "load average (1, 5, 15 min) before each round's three jobs:"
for round in $(seq 1 "$rounds"); do
    echo "  round $round: $(cut -d' ' -f1-3 /proc/loadavg)"
    for mode in "${modes[@]}"; do
        job "$mode" $((2026 + round)) >"$scratch/$mode-$round.cfg"
        flags=()
        [ "$mode" != in-process ] || flags=(--in-process)
        start=$(date +%s.%N)
        "$bench_mpi" "${flags[@]}" --out "$scratch/$mode-$round" "$scratch/$mode-$round.cfg" \
            >"$scratch/$mode-$round.out" 2>&1
        wall[$mode]=$(echo "${wall[$mode]} + $(date +%s.%N) - $start" | bc -l)
    done
done
echo "  after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
printf "%-12s %6s %10s %16s\n" mode runs "wall s" "overhead ms/run"
for mode in "${modes[@]}"; do
    "$bench_mpi" merge "$scratch/$mode.db" "$scratch/$mode"-*.db >/dev/null
    overhead=$(echo "(${wall[$mode]} - ${wall[in-process]}) * 1000 / $total" | bc -l)
    printf "%-12s %6d %10.1f %16.2f\n" "$mode" "$total" "${wall[$mode]}" "$overhead"
done
for mode in per-run batch; do
    echo
    echo "bench_mpi compare in-process.db $mode.db (time: the planner's own clock)"
    "$bench_mpi" compare "$scratch/in-process.db" "$scratch/$mode.db" | grep -E "planner|median time|^ +[A-Za-z]" || true
done
