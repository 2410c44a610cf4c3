#!/usr/bin/env bash
# `bench_mpi check X.cfg --path X.path` passes for every OMPL.app cfg that has a .path file:
# our frame conventions mean the same poses as OMPL.app's.
source "$(dirname "$0")/lib.sh"
dir=$(omplapp_dir)
checked=0
for path in "$dir"/2D/*.path "$dir"/3D/*.path; do
    cfg="${path%.path}.cfg"
    [ -f "$cfg" ] || continue
    expect_exit 0 "$BENCH_MPI" check "$cfg" --path "$path"
    expect_output "0 invalid states, 0 invalid motions"
    echo "$(basename "$path"): $(grep -F 'invalid states' "$SCRATCH/out" | sed 's/^ *//')"
    checked=$((checked + 1))
done
[ "$checked" -gt 0 ] || fail "no .path files found"

# A broken path: move one state of Maze_planar.path into a wall.
broken="$SCRATCH/broken.path"
awk 'NR == 3 { print "5 5 0"; next } { print }' "$dir/2D/Maze_planar.path" >"$broken"
expect_exit 1 "$BENCH_MPI" check "$dir/2D/Maze_planar.cfg" --path "$broken"
expect_output "path line 3"
echo "checked $checked paths; a broken one is caught"
