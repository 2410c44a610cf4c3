#pragma once
// Benchmark your own planner without rebuilding bench_mpi: build it into a shared library
// that includes this header and defines the one entry point below, then name the library in
// the job (`plugin = path/to/libmine.so` in [benchmark]) or on the command line
// (`--plugin path/to/libmine.so`). Its planners are then usable by name in [planner], with
// their parameters (declared with OMPL's declareParam) settable as for any planner.
//
//     #include <bench_mpi/plugin.hpp>
//     #include "MyPlanner.h"
//
//     BENCH_MPI_PLUGIN_PLANNERS({
//         {"myplanner", "MyPlanner", [](const ompl::base::SpaceInformationPtr& si) {
//              return ompl::base::PlannerPtr(std::make_shared<MyPlanner>(si));
//          }},
//     })
//
// The library links against OMPL (the same libompl bench_mpi uses) and nothing of
// bench_mpi's: the entry points only hand over a table and the OMPL version the plugin was
// compiled with. A plugin built against another OMPL release series (major.minor) than
// bench_mpi's, or a name that is already taken (by a built-in planner or another plugin), is an
// error before any run. jobs/plugin/ holds a worked example that the project's CMake builds.

#include <cstddef>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/config.h>

namespace bench_mpi::plugin {

// Bumped if the entry points or PlannerFactory ever change; a plugin built against another
// version is refused. Version 2 added bench_mpi_plugin_ompl_version.
constexpr int kPluginApiVersion = 2;

struct PlannerFactory {
    const char* shortName;  // as written in [planner]: lower case, no dots
    const char* className;  // shown by --list-planners
    ompl::base::PlannerPtr (*allocate)(const ompl::base::SpaceInformationPtr& si);
};

}  // namespace bench_mpi::plugin

// The entry points bench_mpi looks up with dlsym: the plugin's planners and their count, and
// the OMPL_VERSION_VALUE of the ompl/config.h the plugin was compiled with. Exported even from
// a library built with -fvisibility=hidden, so that dlsym finds them.
extern "C" __attribute__((visibility("default"))) const bench_mpi::plugin::PlannerFactory*
bench_mpi_plugin_planners(std::size_t* count, int* apiVersion);
extern "C" __attribute__((visibility("default"))) int bench_mpi_plugin_ompl_version();

#define BENCH_MPI_PLUGIN_PLANNERS(...)                                             \
    extern "C" const bench_mpi::plugin::PlannerFactory* bench_mpi_plugin_planners( \
        std::size_t* count, int* apiVersion) {                                     \
        static const bench_mpi::plugin::PlannerFactory factories[] = __VA_ARGS__;  \
        *count = sizeof factories / sizeof factories[0];                           \
        *apiVersion = bench_mpi::plugin::kPluginApiVersion;                        \
        return factories;                                                          \
    }                                                                              \
    extern "C" int bench_mpi_plugin_ompl_version() { return OMPL_VERSION_VALUE; }
