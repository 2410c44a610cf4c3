#pragma once
// The planners that differ between the OMPL releases bench_mpi builds against (1.5.2 to 2.0.x):
// those added after 1.5.2, registered when the OMPL in use has them, and those a job cannot
// use at all. Internal to the planners module.

#include <string>
#include <string_view>

#include "bench_mpi/planners.hpp"

namespace bench_mpi::planners {

// The oldest OMPL bench_mpi builds against, as OMPL_VERSION_VALUE.
inline constexpr int kOmplBaseline = 1005002;

// A planner that some OMPL releases lack.
struct LaterPlanner {
    const char* shortName;
    const char* className;
    PlannerKind kind;
    int since;             // the first release that has it, as OMPL_VERSION_VALUE
    const char* unusable;  // why no job can use it, or nullptr
};

// The one that `shortName` of `kind` names, or nullptr.
const LaterPlanner* findLaterPlanner(std::string_view shortName, PlannerKind kind);

// Adds those the OMPL this is built against has, and QRRT, whose class moved in 1.6.0.
void addVersionedPlanners(PlannerRegistry& registry);

// "OMPL 1.7.0" for 1007000, a value of OMPL_VERSION_VALUE.
std::string omplRelease(int versionValue);

}  // namespace bench_mpi::planners
