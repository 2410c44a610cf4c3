// A plugin whose second planner has a name [planner] cannot reach, for the loader's tests: the
// first, valid one must not be registered either.

#include <ompl/geometric/planners/rrt/RRT.h>
#include <bench_mpi/plugin.hpp>

namespace {

ompl::base::PlannerPtr allocateRrt(const ompl::base::SpaceInformationPtr& si) {
    return std::make_shared<ompl::geometric::RRT>(si);
}

}  // namespace

BENCH_MPI_PLUGIN_PLANNERS({
    {"validname", "ompl::geometric::RRT", allocateRrt},
    {"CamelCase", "ompl::geometric::RRT", allocateRrt},
})
