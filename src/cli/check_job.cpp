#include <iostream>

#include <ompl/util/Console.h>

#include "bench_mpi/problem.hpp"
#include "commands.hpp"
#include "prepared_job.hpp"

namespace bench_mpi::cli {
namespace {

void printState(const StateCheck& state) {
    std::cout << "  " << state.what << ": "
              << (state.valid()        ? "valid"
                  : !state.why.empty() ? "INVALID (" + state.why + ")"
                  : !state.inBounds    ? "INVALID (outside the bounds)"
                                       : "INVALID (in collision)")
              << ", clearance " << state.clearance << "\n";
}

std::string stateWord(const StateCheck& state) {
    if (state.valid()) return "valid";
    return "INVALID (" + (state.why.empty() ? std::string("outside the bounds") : state.why) + ")";
}

// The problems of a robot set: a line each, then how many were valid.
struct RobotSetCounts {
    std::string name;
    bool skipInvalid = false;
    std::size_t problems = 0, validStarts = 0, validGoals = 0, invalid = 0;

    void add(const std::string& experiment, const ProblemCheck& check) {
        ++problems;
        validStarts += check.start.valid();
        validGoals += check.goal.valid();
        invalid += !check.ok();
        std::cout << experiment << ": start " << stateWord(check.start) << ", goal "
                  << stateWord(check.goal) << "\n";
    }

    void finish() {
        if (problems > 0) {
            std::cout << "problem set '" << name << "': " << problems << " problems, "
                      << validStarts << " valid starts, " << validGoals << " valid goals";
            if (invalid > 0)
                std::cout << "; " << invalid << " invalid problem" << (invalid == 1 ? "" : "s")
                          << (skipInvalid ? ", left out of a run (problems.invalid = skip)"
                                          : " (problems.invalid = skip leaves them out of a run)");
            std::cout << "\n";
        }
        *this = RobotSetCounts{};
    }
};

// Checks every state and motion of a path file; false if one is invalid.
bool printPathCheck(Problem& problem, const std::filesystem::path& file) {
    const PathCheck path = checkPath(problem, file);
    std::cout << "path " << file.string() << ": " << path.states.size() << " states, "
              << path.motions.size() << " motions\n";
    for (const StateCheck& state : path.states)
        if (!state.valid()) printState(state);
    for (const MotionCheck& motion : path.motions)
        if (!motion.valid)
            std::cout << "  motion from line " << motion.fromLine << " to line " << motion.toLine
                      << ": INVALID" << (motion.why.empty() ? "" : " (" + motion.why + ")") << "\n";
    std::cout << "  " << path.invalidStates() << " invalid states, " << path.invalidMotions()
              << " invalid motions; minimum clearance " << path.minClearance
              << "; the last state is " << path.goalDistance << " from the goal\n";
    return path.invalidStates() == 0 && path.invalidMotions() == 0;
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
    RobotModels robots;
    RobotSetCounts set;
    for (const ExperimentSpec& experiment : job.experiments) {
        Problem problem(experiment, robots);
        const ProblemCheck check = checkProblem(problem);
        const RobotSceneSpec* robot =
            experiment.problem.robotScene ? &*experiment.problem.robotScene : nullptr;
        if (set.name != (robot ? robot->setName : "")) set.finish();
        if (robot && !robot->setName.empty()) {
            // A set's facts once, then a line per problem.
            if (set.problems == 0) {
                set.name = robot->setName;
                set.skipInvalid = robot->skipInvalid;
                std::cout << "problem set '" << set.name << "', its first problem's facts:\n";
                for (const std::string& fact : check.facts) std::cout << "  " << fact << "\n";
            }
            set.add(experiment.problem.name, check);
            allValid = allValid && (check.ok() || set.skipInvalid);
            // --path needs a job of one experiment: a set of one problem.
            if (commandLine.pathFile) {
                set.finish();
                allValid = printPathCheck(problem, *commandLine.pathFile) && allValid;
            }
            continue;
        }
        std::cout << "experiment '" << experiment.problem.name << "'\n";
        for (const std::string& fact : check.facts) std::cout << "  " << fact << "\n";
        printState(check.start);
        printState(check.goal);
        allValid = allValid && check.ok();
        if (commandLine.pathFile)
            allValid = printPathCheck(problem, *commandLine.pathFile) && allValid;
    }
    set.finish();
    std::cout << (allValid ? "all valid\n" : "INVALID states or motions found\n");
    return allValid ? 0 : 1;
}

}  // namespace bench_mpi::cli
