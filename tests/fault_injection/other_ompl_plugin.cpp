// A plugin that says it was built against the next OMPL major release, for the loader's tests.

#include <bench_mpi/plugin.hpp>

extern "C" const bench_mpi::plugin::PlannerFactory* bench_mpi_plugin_planners(std::size_t* count,
                                                                              int* apiVersion) {
    *count = 0;
    *apiVersion = bench_mpi::plugin::kPluginApiVersion;
    return nullptr;
}

extern "C" int bench_mpi_plugin_ompl_version() { return OMPL_VERSION_VALUE + 1000000; }
