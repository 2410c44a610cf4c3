#include <csignal>
#include <filesystem>
#include <iostream>

#include "bench_mpi/cli.hpp"
#include "bench_mpi/config.hpp"
#include "bench_mpi/sandbox.hpp"
#include "bench_mpi/version.hpp"

namespace bench_mpi {

std::string usageText() {
    return "usage:\n"
           "  bench_mpi [options] JOB.cfg             run the job\n"
           "  bench_mpi --dry-run JOB.cfg             print the experiment x planner x run matrix\n"
           "  bench_mpi check JOB.cfg [--path FILE]   check the problem (and a .path file)\n"
           "  bench_mpi --list-planners               the planner names a job can use\n"
           "  bench_mpi import DB LOG...              add OMPL logs to DB (created if missing)\n"
           "  bench_mpi merge DB OTHER.db...          add the databases to DB (the same)\n"
           "options:\n"
           "  --out PREFIX        write PREFIX.db and PREFIX.log instead of next to the job\n"
           "  --order=roundrobin  hand out run 0 of every planner, then run 1, ... (default)\n"
           "  --order=ompl        OMPL's order: planner by planner\n"
           "  --plugin LIB.so     load the planners of a plugin library (repeatable)\n"
           "  --verbose           show OMPL's own messages\n"
           "  --resume            go on with a stopped job: run the tasks its database lacks\n"
           "  --in-process        run planners in the worker process, without the per-run\n"
           "                      sandbox and its hard limits (for debugging a planner)\n"
           "  --help, --version\n";
}

CommandLine parseCommandLine(const std::vector<std::string>& arguments) {
    CommandLine commandLine;
    std::vector<std::string> positional;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        auto value = [&](const std::string& flag) {
            if (i + 1 >= arguments.size()) throw UsageError(flag + " needs a value");
            return arguments[++i];
        };
        if (argument == "--help" || argument == "-h") {
            commandLine.command = Command::Help;
        } else if (argument == "--version") {
            commandLine.command = Command::Version;
        } else if (argument == "--dry-run") {
            commandLine.command = Command::DryRun;
        } else if (argument == "--list-planners") {
            commandLine.command = Command::ListPlanners;
        } else if (argument == "--verbose") {
            commandLine.verbose = true;
        } else if (argument == "--resume") {
            commandLine.resume = true;
        } else if (argument == "--in-process") {
            commandLine.inProcess = true;
        } else if (argument == "--out") {
            commandLine.outPrefix = value(argument);
        } else if (argument == "--plugin") {
            const std::string library = value(argument);
            if (library.empty()) throw UsageError("--plugin needs the path of a library");
            commandLine.plugins.push_back(std::filesystem::absolute(library));
        } else if (argument == "--path") {
            commandLine.pathFile = value(argument);
        } else if (argument.rfind("--order=", 0) == 0) {
            const std::string order = argument.substr(8);
            if (order == "ompl")
                commandLine.order = TaskOrder::Ompl;
            else if (order == "roundrobin")
                commandLine.order = TaskOrder::RoundRobin;
            else
                throw UsageError("--order must be 'roundrobin' or 'ompl', not '" + order + "'");
        } else if (argument.size() > 1 && argument[0] == '-') {
            throw UsageError("unknown option '" + argument + "'");
        } else {
            positional.push_back(argument);
        }
    }
    if (!positional.empty() && positional.front() == "check") {
        if (commandLine.command != Command::Run)
            throw UsageError("'check' cannot be combined with --dry-run or --list-planners");
        commandLine.command = Command::Check;
        positional.erase(positional.begin());
    }
    if (commandLine.pathFile && commandLine.command != Command::Check)
        throw UsageError("--path is an option of 'bench_mpi check'");
    if (!positional.empty() && (positional.front() == "import" || positional.front() == "merge")) {
        const std::string verb = positional.front();
        if (commandLine.command != Command::Run)
            throw UsageError("'" + verb + "' cannot be combined with --dry-run or --list-planners");
        if (positional.size() < 3)
            throw UsageError("'" + verb + "' needs a database and " +
                             (verb == "import" ? "the logs to add" : "the databases to add"));
        commandLine.command = verb == "import" ? Command::Import : Command::Merge;
        commandLine.database = positional[1];
        commandLine.inputs.assign(positional.begin() + 2, positional.end());
        return commandLine;
    }
    const bool needsJob = commandLine.command == Command::Run ||
                          commandLine.command == Command::DryRun ||
                          commandLine.command == Command::Check;
    if (needsJob) {
        if (positional.empty()) throw UsageError("no job file given");
        if (positional.size() > 1) throw UsageError("unexpected argument '" + positional[1] + "'");
        commandLine.jobFile = positional.front();
    } else if (!positional.empty()) {
        throw UsageError("unexpected argument '" + positional.front() + "'");
    }
    return commandLine;
}

int benchMpiMain(int argc, char** argv) {
    // A broken pipe (a run or helper that died) is an error to handle, not a reason to die.
    std::signal(SIGPIPE, SIG_IGN);
    if (argc == 2 && std::string(argv[1]) == kSandboxHelperArgument) return runSandboxHelper();
    try {
        return runCommand(parseCommandLine(std::vector<std::string>(argv + 1, argv + argc)));
    } catch (const UsageError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n" << usageText();
        return 2;
    }
}

}  // namespace bench_mpi
