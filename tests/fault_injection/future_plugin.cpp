// A plugin built for a later plugin API than this bench_mpi reads, for the loader's tests.

#include <bench_mpi/plugin.hpp>

extern "C" const bench_mpi::plugin::PlannerFactory* bench_mpi_plugin_planners(std::size_t* count,
                                                                              int* apiVersion) {
    *count = 0;
    *apiVersion = bench_mpi::plugin::kPluginApiVersion + 1;
    return nullptr;
}
