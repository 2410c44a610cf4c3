#pragma once
// Small problems built in a scratch folder, for tests that need a real Problem.

#include "bench_mpi/config.hpp"
#include "test_support.hpp"

namespace bench_mpi::test {

// SE2: a 1 x 1 x 1 robot in a 20 x 20 box with one pillar, start (-5, 0), goal (5, 0), a
// goal tolerance of 1, a
// path-length objective whose threshold any path meets (so optimizing planners stop at
// their first solution), and one planner instance of `planner`.
ExperimentSpec easySE2Experiment(const ScratchDir& dir, const std::string& planner = "rrtconnect");

// As easySE2Experiment, but the goal is sealed inside a closed box: no planner can reach it.
ExperimentSpec unsolvableSE2Experiment(const ScratchDir& dir,
                                       const std::string& planner = "rrtconnect");

// A kinodynamic version of easySE2Experiment: `system` in the same box with the same pillar
// (for the blimp and the quadrotor a 3D box, the pillar spanning its height), start (-5, 0, 0)
// at rest, goal (5, 0, 0) at rest with a tolerance of 1, no objective, and one instance of the
// control planner `planner`. Control planners rarely meet the goal exactly within short limits;
// approximate solutions are what they mostly find.
ExperimentSpec easyControlExperiment(const ScratchDir& dir, const std::string& planner = "kpiece",
                                     ControlSystem system = ControlSystem::KinematicCar);

// The limits of a run of these experiments asked to stop at `timeLimit` seconds: their
// [benchmark] section's, with that time_limit.
RunLimits easyRunLimits(double timeLimit);

}  // namespace bench_mpi::test
