#include "prepared_job.hpp"

#include <algorithm>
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

// A robot problem's start and goal, named by the experiment (one of a set's hundreds).
void requireValidRobot(const ProblemCheck& check, const ExperimentSpec& experiment) {
    for (const StateCheck* state : {&check.start, &check.goal}) {
        if (state->valid()) continue;
        throw JobError(experiment.problem.robotScene->request.where,
                       experiment.problem.name + ": the " + state->what + " is not valid: " +
                           state->why + " (bench_mpi check shows every problem)");
    }
}

// The parameters a robot problem's files give, beside those of the job.
void addLoadedParameters(const Problem& problem, ExperimentSpec& experiment) {
    for (ExperimentParameter& loaded : problem.loadedParameters()) {
        for (const ExperimentParameter& parameter : experiment.parameters)
            if (parameter.name == loaded.name)
                throw JobError(parameter.where, "the parameter " + parameter.name +
                                                    " is one that a robot problem records "
                                                    "itself (the robot's name and the planning "
                                                    "group)");
        experiment.parameters.push_back(std::move(loaded));
    }
    std::sort(
        experiment.parameters.begin(), experiment.parameters.end(),
        [](const ExperimentParameter& a, const ExperimentParameter& b) { return a.name < b.name; });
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
        ExperimentSpec& experiment = prepared->job.experiments[e];
        Problem& problem = prepared->runner->problem(e);
        const ProblemCheck check = checkProblem(problem);
        if (problem.isRobot()) {
            requireValidRobot(check, experiment);
            addLoadedParameters(problem, experiment);
        } else {
            requireValid(check.start, experiment.problem.start);
            requireValid(check.goal, experiment.problem.goal);
        }
        prepared->setups.push_back(prepared->runner->describe(e));
    }
    return prepared;
}

}  // namespace bench_mpi::cli
