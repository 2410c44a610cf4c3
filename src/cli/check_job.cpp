#include <iostream>

#include <ompl/util/Console.h>

#include "bench_mpi/problem.hpp"
#include "commands.hpp"
#include "prepared_job.hpp"

namespace bench_mpi::cli {
namespace {

void printState(const StateCheck& state) {
    std::cout << "  " << state.what << ": "
              << (state.valid()     ? "valid"
                  : !state.inBounds ? "INVALID (outside the bounds)"
                                    : "INVALID (in collision)")
              << ", clearance " << state.clearance << "\n";
}

}  // namespace

int checkJob(const CommandLine& commandLine) {
    const Job job = parseJobFile(commandLine.jobFile, parseOptionsFor(commandLine));
    if (commandLine.pathFile && job.experiments.size() != 1)
        throw JobError({job.file.string(), 0},
                       "--path needs a job with one experiment; this one has " +
                           std::to_string(job.experiments.size()));
    // Setting planners up warns of defaults (SST: "no optimization objective"): noise here.
    if (!commandLine.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    bool allValid = true;
    for (const ExperimentSpec& experiment : job.experiments) {
        Problem problem(experiment);
        const ProblemCheck check = checkProblem(problem);
        std::cout << "experiment '" << experiment.problem.name << "'\n";
        for (const std::string& fact : check.facts) std::cout << "  " << fact << "\n";
        printState(check.start);
        printState(check.goal);
        allValid = allValid && check.ok();
        if (!commandLine.pathFile) continue;
        const PathCheck path = checkPath(problem, *commandLine.pathFile);
        std::cout << "path " << commandLine.pathFile->string() << ": " << path.states.size()
                  << " states, " << path.motions.size() << " motions\n";
        for (const StateCheck& state : path.states)
            if (!state.valid()) printState(state);
        for (const MotionCheck& motion : path.motions)
            if (!motion.valid)
                std::cout << "  motion from line " << motion.fromLine << " to line "
                          << motion.toLine << ": INVALID"
                          << (motion.why.empty() ? "" : " (" + motion.why + ")") << "\n";
        std::cout << "  " << path.invalidStates() << " invalid states, " << path.invalidMotions()
                  << " invalid motions; minimum clearance " << path.minClearance
                  << "; the last state is " << path.goalDistance << " from the goal\n";
        allValid = allValid && path.invalidStates() == 0 && path.invalidMotions() == 0;
    }
    std::cout << (allValid ? "all valid\n" : "INVALID states or motions found\n");
    return allValid ? 0 : 1;
}

}  // namespace bench_mpi::cli
