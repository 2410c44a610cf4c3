#pragma once
// [planner] (spec 4.4, 4.5): planner instances, their parameters and their own context, and
// the instances their parameter sweeps expand into.

#include <cstdint>
#include <optional>
#include <vector>

#include "bench_mpi/config.hpp"
#include "sweep.hpp"

namespace bench_mpi::config {

// One planner instance as written.
struct DeclaredInstance {
    PlannerSpec spec;                 // a swept parameter holds its sweep's text
    std::vector<Setting> ownContext;  // its `problem.K` settings
    std::vector<Sweep> sweeps;        // its swept parameters, in file order
};

// The planner instances of one experiment from its [planner] settings in file order (keys
// lower-cased), sorted as OMPL.app runs them, before their sweeps expand. No instance at all
// is reported at `noPlannersAt`.
class DeclaredPlanners {
  public:
    DeclaredPlanners(const std::vector<Setting>& settings, const SourceLocation& noPlannersAt);

    // How many instances the sweeps make of them (at most UINT64_MAX), known before any is made.
    std::uint64_t instanceCount() const;
    // The sweep with the most values (the first of those), or nullptr.
    const Sweep* largestSweep() const;

    // The instances, each swept one expanded in place into one per combination of its values
    // (PlannerSpec::declared and ::swept say which). Each instance's context is problem.context
    // with its own `problem.K` settings on top. A `problem.objective` line sets
    // problem.objective.
    std::vector<PlannerSpec> expanded(ProblemSpec& problem) const;

  private:
    std::vector<DeclaredInstance> instances_;  // in OMPL.app's order
    std::optional<Setting> objective_;         // `problem.objective`
};

}  // namespace bench_mpi::config
