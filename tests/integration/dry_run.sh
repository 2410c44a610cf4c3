#!/usr/bin/env bash
# --dry-run prints the matrix with every planner's full settings and writes nothing.
source "$(dirname "$0")/lib.sh"
cp -r "$SOURCE_DIR/jobs" "$SCRATCH/jobs"
expect_exit 0 "$BENCH_MPI" --dry-run "$SCRATCH/jobs/multi.cfg"
expect_output "experiment 1/3 'maze2d'"
expect_output "experiment 3/3 'window3d'"
expect_output "geometric_RRTConnect"
expect_output "range = 4"
expect_output "longest_valid_segment_fraction = 0.01"
# maze2d, maze2d_dubins: 2 planners x 5 runs x 1 s; window3d: 2 x 5 x 2 s
expect_output "total: 3 experiments, 6 planner instances, 30 runs; worst-case compute time 40 s"
[ -z "$(ls "$SCRATCH/jobs" | grep -E '\.(db|log)$' || true)" ] || fail "dry run wrote output"
echo "dry run ok"
