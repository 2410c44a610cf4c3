#include "prepared_job.hpp"

#include <iostream>

#include "bench_mpi/problem.hpp"

namespace bench_mpi::cli {
namespace {

void requireValid(const StateCheck& check, const Pose& pose) {
    if (check.valid()) return;
    throw JobError(pose.where, check.what + " state is not valid: " +
                                   (check.inBounds ? "the robot collides with the world"
                                                   : "it lies outside the state space's bounds") +
                                   " (bench_mpi check shows the details)");
}

}  // namespace

ParseOptions parseOptionsFor(const CommandLine& commandLine) {
    if (commandLine.allowLargeSweep) return ParseOptions{};
    return ParseOptions{kDefaultMaxPlannerInstances};
}

std::unique_ptr<PreparedJob> prepareJob(const CommandLine& commandLine) {
    auto prepared = std::make_unique<PreparedJob>();
    prepared->job = parseJobFile(commandLine.jobFile, parseOptionsFor(commandLine));
    for (const std::string& warning : prepared->job.warnings)
        std::cerr << "warning: " << warning << "\n";
    prepared->registry = plannerRegistryFor(prepared->job, commandLine.plugins);
    prepared->runner = std::make_unique<TaskRunner>(prepared->job, prepared->registry);
    for (std::uint32_t e = 0; e < prepared->job.experiments.size(); ++e) {
        const ProblemSpec& problem = prepared->job.experiments[e].problem;
        const ProblemCheck check = checkProblem(prepared->runner->problem(e));
        requireValid(check.start, problem.start);
        requireValid(check.goal, problem.goal);
        prepared->setups.push_back(prepared->runner->describe(e));
    }
    return prepared;
}

}  // namespace bench_mpi::cli
