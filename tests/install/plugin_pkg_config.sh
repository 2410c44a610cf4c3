#!/usr/bin/env bash
# The example plugin built with pkg-config and one compiler call, and a plugin built against
# another plugin API version (the installed header with its version changed), which the
# installed bench_mpi refuses to load.
source "$(dirname "$0")/lib.sh"
install_prefix
export PKG_CONFIG_PATH=$PREFIX/lib/pkgconfig:$BENCH_MPI_OMPL_PKG_CONFIG_DIR
# OMPL 2.0.2's ompl.pc requires CMake target names (Eigen3::Eigen, ...), which pkg-config
# cannot find: against such an OMPL a plugin builds with CMake only (docs/install.md).
if ! why=$(pkg-config --cflags ompl 2>&1 >/dev/null); then
    skip "pkg-config cannot read OMPL $(pkg-config --maximum-traverse-depth=1 --modversion ompl)'s ompl.pc: $(head -n 1 <<<"$why")"
fi

version=$("$PREFIX/bin/bench_mpi" --version | awk '{ print $2 }')
[ "$(pkg-config --modversion bench_mpi)" = "$version" ] || fail "bench_mpi.pc's version is not $version"
# "bench_mpi 0.2.0 (OMPL 1.5.2)": the OMPL a plugin must be built against, which pkg-config gives.
ompl=$("$PREFIX/bin/bench_mpi" --version | sed -n 's/.*(OMPL \(.*\))$/\1/p')
[ "$(pkg-config --variable=ompl_version bench_mpi)" = "$ompl" ] ||
    fail "bench_mpi.pc's ompl_version is not OMPL $ompl"
[ "$(pkg-config --modversion ompl)" = "$ompl" ] || fail "pkg-config finds another OMPL than $ompl"
api=$(sed -n 's/.*kPluginApiVersion = \([0-9]*\);.*/\1/p' "$PREFIX/include/bench_mpi/plugin.hpp")
[ "$(pkg-config --variable=plugin_api_version bench_mpi)" = "$api" ] ||
    fail "bench_mpi.pc's plugin_api_version is not the header's $api"

plugin=$SCRATCH/libstraight_line_planner.so
sources=("$PREFIX"/share/bench_mpi/jobs/plugin/*.cpp)
# shellcheck disable=SC2046
expect_exit 0 g++ -shared -o "$plugin" "${sources[@]}" $(pkg-config --cflags --libs bench_mpi)
expect_only_entry_point_exported "$plugin"
expect_exit 0 "$PREFIX/bin/bench_mpi" --plugin "$plugin" --list-planners
expect_output "straightline"

other=$SCRATCH/other_api
mkdir -p "$other/include/bench_mpi"
sed "s/kPluginApiVersion = $api;/kPluginApiVersion = $((api + 1));/" \
    "$PREFIX/include/bench_mpi/plugin.hpp" >"$other/include/bench_mpi/plugin.hpp"
cat >"$other/rrt_connect_plugin.cpp" <<'CPP'
#include <bench_mpi/plugin.hpp>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

BENCH_MPI_PLUGIN_PLANNERS({
    {"otherapi", "RRTConnect", [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
         return std::make_shared<ompl::geometric::RRTConnect>(si);
     }},
})
CPP
# shellcheck disable=SC2046
expect_exit 0 g++ -shared -o "$other/libother_api.so" -I"$other/include" "$other/rrt_connect_plugin.cpp" \
    $(pkg-config --cflags --libs bench_mpi)
expect_exit 2 "$PREFIX/bin/bench_mpi" --plugin "$other/libother_api.so" --list-planners
expect_output "it was built for plugin API version $((api + 1)), this bench_mpi reads version $api"
echo "plugin built with pkg-config loads; one built for API $((api + 1)) is refused"
