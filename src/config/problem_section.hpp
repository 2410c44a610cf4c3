#pragma once
// [problem] (spec 4.2): the robot, world, start, goal, bounds, objective and state space of
// one experiment, plus the "context" keys OMPL.app passes on to the SpaceInformation.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bench_mpi/config.hpp"

namespace bench_mpi::config {

bool isDeclaredProblemKey(std::string_view key);

// What an experiment name may hold (it becomes part of file names).
bool isExperimentNameCharacter(char c);

// The key a [problem] setting is kept under: a declared key or a `parameter.NAME` as written,
// any other key lower-cased (a context key, as OMPL.app does). A miscased declared key is an
// error.
std::string problemKey(const Setting& setting);

// One experiment's problem from its [problem] settings (each key once, shared ones merged).
// A missing key is reported at `missingAt`; relative mesh paths resolve against `jobFolder`.
ProblemSpec readProblem(const std::vector<Setting>& settings, const SourceLocation& missingAt,
                        const std::filesystem::path& jobFolder, std::vector<std::string>& warnings);

// `objective` by OMPL.app's prefix match ("length..." is PathLength).
ObjectiveKind objectiveKind(const Setting& setting);

// objective.threshold, in [problem] or as a planner's `problem.objective.threshold`, needs an
// objective; called once [planner] had its chance to set one.
void checkObjectiveThresholds(const ProblemSpec& problem, const std::vector<Setting>& settings,
                              const std::vector<PlannerSpec>& planners);

}  // namespace bench_mpi::config
