#pragma once
// OMPL 1.5.2's control planners under OMPL.app's short names. Internal to the planners module.

#include "bench_mpi/planners.hpp"

namespace bench_mpi::planners {

void addControlPlanners(PlannerRegistry& registry);

}  // namespace bench_mpi::planners
