#pragma once
// A job that passed every check that can be made before a run: parsed, problems built,
// start and goal valid, every planner instance allocated with its parameters and set up.

#include <filesystem>
#include <memory>
#include <vector>

#include "bench_mpi/cli.hpp"
#include "bench_mpi/config.hpp"
#include "bench_mpi/planners.hpp"
#include "bench_mpi/records.hpp"
#include "bench_mpi/run.hpp"

namespace bench_mpi::cli {

struct PreparedJob {
    Job job;
    PlannerRegistry registry;
    std::unique_ptr<TaskRunner> runner;  // holds each experiment's built problem
    std::vector<ExperimentSetupRecord> setups;
};

// How the command line has the job parsed: its sweeps bounded to kDefaultMaxPlannerInstances
// unless --allow-large-sweep. (Workers parse the job the master accepted without the bound.)
ParseOptions parseOptionsFor(const CommandLine& commandLine);

// The job of a run or --dry-run, parsed with parseOptionsFor. Throws JobError for the first
// problem found. Prints the job's warnings to stderr. --plugin as for plannerRegistryFor.
std::unique_ptr<PreparedJob> prepareJob(const CommandLine& commandLine);

}  // namespace bench_mpi::cli
