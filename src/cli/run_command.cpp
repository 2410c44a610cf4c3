#include <iostream>

#include <ompl/util/Console.h>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/results.hpp"
#include "bench_mpi/version.hpp"
#include "commands.hpp"

namespace bench_mpi {

using namespace cli;  // the commands

int runCommand(const CommandLine& commandLine) {
    ompl::msg::setLogLevel(commandLine.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
    try {
        switch (commandLine.command) {
            case Command::Help:
                std::cout << commandLine.helpText;  // the top level's or a subcommand's
                return 0;
            case Command::Version:
                std::cout << "bench_mpi " << BENCH_MPI_VERSION << " (OMPL "
                          << BENCH_MPI_OMPL_VERSION << ")\n";
                return 0;
            case Command::ListPlanners: {
                // No job here: the built-in planners and the --plugin ones.
                const PlannerRegistry registry = plannerRegistryFor(Job{}, commandLine.plugins);
                for (const PlannerEntry* entry : registry.entries())
                    std::cout << entry->shortName << "  " << kindName(entry->kind) << "  "
                              << entry->className << "  " << entry->origin << "\n";
                return 0;
            }
            case Command::DryRun:
                return printDryRun(commandLine);
            case Command::Check:
                return checkJob(commandLine);
            case Command::Run:
                return runJob(commandLine);
            case Command::Import:
                return importLogs(commandLine);
            case Command::Merge:
                return mergeDatabases(commandLine);
            case Command::Summary:
                return summarizeStudy(commandLine);
            case Command::Compare:
                return compareStudies(commandLine);
            case Command::Report:
                return writeReportPage(commandLine);
        }
    } catch (const JobError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
        return 2;
    } catch (const StoreError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
        return 1;
    }
    return 2;
}

}  // namespace bench_mpi
