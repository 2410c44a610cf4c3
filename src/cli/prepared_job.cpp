#include "prepared_job.hpp"

#include <algorithm>
#include <iostream>
#include <map>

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

// Why a robot problem's start or goal is invalid ("the start is not valid: a × b"); empty when
// both are valid.
std::string robotInvalidity(const ProblemCheck& check) {
    for (const StateCheck* state : {&check.start, &check.goal})
        if (!state->valid()) return "the " + state->what + " is not valid: " + state->why;
    return {};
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
    std::map<std::string, std::vector<std::string>> skippedOfSet;
    for (std::uint32_t e = 0; e < prepared->job.experiments.size(); ++e) {
        ExperimentSpec& experiment = prepared->job.experiments[e];
        Problem& problem = prepared->runner->problem(e);
        const ProblemCheck check = checkProblem(problem);
        std::string skipped;
        if (problem.isRobot()) {
            const RobotSceneSpec& robot = *experiment.problem.robotScene;
            skipped = robotInvalidity(check);
            if (!skipped.empty() && !robot.skipInvalid)
                throw JobError(robot.request.where, experiment.problem.name + ": " + skipped +
                                                        " (bench_mpi check shows every problem)");
            addLoadedParameters(problem, experiment);
        } else {
            requireValid(check.start, experiment.problem.start);
            requireValid(check.goal, experiment.problem.goal);
        }
        prepared->setups.push_back(prepared->runner->describe(e));
        if (skipped.empty()) continue;
        // Left out: its experiments row says so, and no task is made for it.
        experiment.benchmark.runCount = 0;
        prepared->setups.back().setupText = "Skipped (problems.invalid = skip): " + skipped +
                                            "\n\n" + prepared->setups.back().setupText;
        skippedOfSet[experiment.problem.robotScene->setName].push_back(experiment.problem.name +
                                                                       " (" + skipped + ")");
    }
    for (const auto& [set, problems] : skippedOfSet) {
        std::cerr << "problem set '" << set << "': " << problems.size()
                  << " problems left out (problems.invalid = skip):\n";
        for (const std::string& problem : problems) std::cerr << "  " << problem << "\n";
    }
    return prepared;
}

}  // namespace bench_mpi::cli
