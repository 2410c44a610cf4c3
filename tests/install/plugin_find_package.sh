#!/usr/bin/env bash
# The example plugin as its authors build it: the installed jobs/plugin/ as a project of its own,
# find_package(bench_mpi 0.2) through CMAKE_PREFIX_PATH; then the installed bench_mpi runs its
# planner through --plugin.
source "$(dirname "$0")/lib.sh"
install_prefix

project=$PREFIX/share/bench_mpi/jobs/plugin
expect_exit 0 cmake -S "$project" -B "$SCRATCH/plugin" -DCMAKE_PREFIX_PATH="$PREFIX" \
    -DCMAKE_BUILD_TYPE=Release
grep -q "^bench_mpi_DIR:PATH=$PREFIX/lib/cmake/bench_mpi$" "$SCRATCH/plugin/CMakeCache.txt" ||
    fail "the package was not found in the prefix: $(grep bench_mpi_DIR "$SCRATCH/plugin/CMakeCache.txt")"
expect_exit 0 cmake --build "$SCRATCH/plugin" -j2
mkdir -p "$SCRATCH/probe"
cat >"$SCRATCH/probe/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(probe LANGUAGES CXX)
find_package(bench_mpi 0.2 REQUIRED)
message(STATUS "plugin API version ${bench_mpi_PLUGIN_API_VERSION}")
message(STATUS "OMPL ${bench_mpi_OMPL_VERSION}, found OMPL ${OMPL_VERSION}")
CMAKE
expect_exit 0 cmake -S "$SCRATCH/probe" -B "$SCRATCH/probe/build" -DCMAKE_PREFIX_PATH="$PREFIX"
api=$(sed -n 's/.*kPluginApiVersion = \([0-9]*\);.*/\1/p' "$PREFIX/include/bench_mpi/plugin.hpp")
expect_output "plugin API version $api"
# The OMPL bench_mpi was built against, found with no hint but bench_mpi's prefix.
ompl=$("$PREFIX/bin/bench_mpi" --version | sed -n 's/.*(OMPL \(.*\))$/\1/p')
expect_output "OMPL $ompl, found OMPL $ompl"
plugin=$SCRATCH/plugin/libstraight_line_planner.so
[ -f "$plugin" ] || fail "no $plugin"
expect_only_entry_point_exported "$plugin"

expect_exit 0 "$PREFIX/bin/bench_mpi" --plugin "$plugin" --list-planners
expect_output "straightline"
db=$SCRATCH/example.db
expect_exit 0 "$PREFIX/bin/bench_mpi" --plugin "$plugin" --out "$SCRATCH/example" \
    "$PREFIX/share/bench_mpi/jobs/plugin_example.cfg"
per_planner=$(sql "$db" "SELECT p.name || '=' || COUNT(*) || ',' || SUM(r.solved) FROM runs r
                         JOIN plannerConfigs p ON p.id = r.plannerid GROUP BY p.name ORDER BY p.name")
[ "$per_planner" = "$(printf 'geometric_RRTConnect=10,10\ngeometric_StraightLine=10,10\ngeometric_StraightLineRRTConnectOnly=10,10')" ] ||
    fail "runs (and solved) per planner: $per_planner"
# In the corridor the straight motion is free: the plugin's planner answers with it alone.
straight=$(sql "$db" "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid
                      JOIN experiments x ON x.id = r.experimentid
                      WHERE x.name = 'corridor' AND p.name = 'geometric_StraightLine' AND r.graph_states = 2")
[ "$straight" -eq 5 ] || fail "$straight of StraightLine's 5 corridor runs took the straight motion"
echo "plugin built with find_package(bench_mpi): 30 runs, the straight motion in the corridor"
