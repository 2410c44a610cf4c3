#include <iostream>

#include "commands.hpp"
#include "prepared_job.hpp"

namespace bench_mpi {
namespace {

const char* problemKindText(const ProblemSpec& problem) {
    switch (problem.control) {
        case ControlSystem::KinematicCar:
            return "SE2, kinematic car (control)";
        case ControlSystem::DynamicCar:
            return "SE2, dynamic car (control)";
        case ControlSystem::Blimp:
            return "SE3, blimp (control)";
        case ControlSystem::Quadrotor:
            return "SE3, quadrotor (control)";
        case ControlSystem::None:
            break;
    }
    if (problem.kind == ProblemKind::SE3) return "SE3";
    switch (problem.stateSpace) {
        case StateSpaceKind::Dubins:
            return "SE2 (Dubins)";
        case StateSpaceKind::DubinsSymmetric:
            return "SE2 (symmetric Dubins)";
        case StateSpaceKind::ReedsShepp:
            return "SE2 (Reeds-Shepp)";
        case StateSpaceKind::SE2:
            break;
    }
    return "SE2";
}

}  // namespace

int printDryRun(const CommandLine& commandLine) {
    const auto prepared = prepareJob(commandLine.jobFile, commandLine.plugins);
    const Job& job = prepared->job;
    std::cout << "job " << job.file.string() << ", seed "
              << (job.seed ? std::to_string(*job.seed) : "chosen at start") << "\n";
    std::uint64_t totalRuns = 0, totalInstances = 0;
    double worstCase = 0;
    for (std::size_t e = 0; e < job.experiments.size(); ++e) {
        const ExperimentSpec& experiment = job.experiments[e];
        const BenchmarkSpec& limits = experiment.benchmark;
        const std::uint64_t runs = std::uint64_t{limits.runCount} * experiment.planners.size();
        std::cout << "\nexperiment " << e + 1 << "/" << job.experiments.size() << " '"
                  << experiment.problem.name << "': " << problemKindText(experiment.problem) << ", "
                  << experiment.planners.size() << " planner instances x " << limits.runCount
                  << " runs = " << runs << " runs, at most " << limits.timeLimit << " s and "
                  << limits.memLimit << " MB per run\n";
        const ExperimentSetupRecord& setup = prepared->setups[e];
        for (std::size_t p = 0; p < experiment.planners.size(); ++p) {
            const PlannerRecord& planner = setup.planners[p];
            std::cout << "  " << planner.name << "  (" << experiment.planners[p].shortName << ", "
                      << experiment.planners[p].where.str() << ")\n";
            for (const auto& [key, value] : planner.commonProperties)
                std::cout << "      " << key << " = " << value << "\n";
        }
        totalRuns += runs;
        totalInstances += experiment.planners.size();
        worstCase += runs * limits.timeLimit;
    }
    std::cout << "\ntotal: " << job.experiments.size() << " experiments, " << totalInstances
              << " planner instances, " << totalRuns << " runs; worst-case compute time "
              << worstCase << " s (" << worstCase / 3600 << " core-hours)\n";
    return 0;
}

}  // namespace bench_mpi
