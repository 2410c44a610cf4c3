#pragma once
// [planner] (spec 4.4, 4.5): planner instances, their parameters and their own context.

#include <vector>

#include "bench_mpi/config.hpp"

namespace bench_mpi {

// The planner instances of one experiment from its [planner] settings in file order (keys
// lower-cased), sorted as OMPL.app runs them. Each instance's context is problem.context with
// its own `problem.K` settings on top. A `problem.objective` line sets problem.objective.
// No instance at all is reported at `noPlannersAt`.
std::vector<PlannerSpec> readPlanners(const std::vector<Setting>& settings, ProblemSpec& problem,
                                      const SourceLocation& noPlannersAt);

}  // namespace bench_mpi
