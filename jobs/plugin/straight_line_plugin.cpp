// The plugin's entry point: the one thing that makes StraightLinePlanner usable in a bench_mpi
// job as `straightline`.

#include <bench_mpi/plugin.hpp>

#include "straight_line_planner.hpp"

BENCH_MPI_PLUGIN_PLANNERS({
    {"straightline", "straight_line::StraightLinePlanner",
     [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
         return std::make_shared<straight_line::StraightLinePlanner>(si);
     }},
})
