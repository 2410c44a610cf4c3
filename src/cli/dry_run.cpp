#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "commands.hpp"
#include "prepared_job.hpp"

namespace bench_mpi::cli {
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

// Adds an item to a list written "a, b, c".
void addListed(std::string& list, const std::string& item) {
    list += (list.empty() ? "" : ", ") + item;
}

// "key = value (file:line), ..." of the values the sweeps gave an experiment.
std::string sweptText(const std::vector<SweptValue>& swept) {
    std::string text;
    for (const SweptValue& value : swept)
        addListed(text, value.key + " = " + value.value + " (" + value.where.str() + ")");
    return text;
}

// The experiment's parameters as the log's experiment properties: "name TYPE = value, ...".
std::string parametersText(const std::vector<ExperimentParameter>& parameters) {
    std::string text;
    for (const ExperimentParameter& parameter : parameters)
        addListed(text, parameter.name + " " + parameter.type + " = " + parameter.value);
    return text;
}

// The settings in which `planner` differs from `first`: "key = value, ...".
std::string differences(const PropertyMap& planner, const PropertyMap& first) {
    std::string text;
    for (const auto& [key, value] : planner) {
        const auto same = first.find(key);
        if (same == first.end() || same->second != value) addListed(text, key + " = " + value);
    }
    for (const auto& [key, value] : first)
        if (planner.count(key) == 0) addListed(text, key + " unset");
    return text;
}

// The experiment's planner instances, one line each. The first instance a declared one expands
// into shows all its settings; its sweep's other instances (one line each, so that a sweep of
// a thousand values stays readable) only the settings in which they differ from it.
void printPlanners(const ExperimentSpec& experiment, const ExperimentSetupRecord& setup) {
    std::map<std::uint32_t, const PlannerRecord*> firstOfDeclared;
    for (std::size_t p = 0; p < experiment.planners.size(); ++p) {
        const PlannerSpec& spec = experiment.planners[p];
        const PlannerRecord& planner = setup.planners[p];
        std::cout << "  " << planner.name << "  (" << spec.shortName << ", " << spec.where.str()
                  << ")";
        const auto [first, isFirst] = firstOfDeclared.emplace(spec.declared, &planner);
        if (!isFirst) {
            const std::string changed =
                differences(planner.commonProperties, first->second->commonProperties);
            std::cout << ": as " << first->second->name
                      << (changed.empty() ? "" : " but " + changed) << "\n";
            continue;
        }
        std::cout << "\n";
        for (const auto& [key, value] : planner.commonProperties)
            std::cout << "      " << key << " = " << value << "\n";
    }
}

}  // namespace

int printDryRun(const CommandLine& commandLine) {
    const auto prepared = prepareJob(commandLine);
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
        if (!experiment.swept.empty())
            std::cout << "  swept: " << sweptText(experiment.swept) << "\n";
        if (!experiment.parameters.empty())
            std::cout << "  parameters: " << parametersText(experiment.parameters) << "\n";
        printPlanners(experiment, prepared->setups[e]);
        totalRuns += runs;
        totalInstances += experiment.planners.size();
        worstCase += runs * limits.timeLimit;
    }
    std::cout << "\ntotal: " << job.experiments.size() << " experiments, " << totalInstances
              << " planner instances, " << totalRuns << " runs; worst-case compute time "
              << worstCase << " s (" << worstCase / 3600 << " core-hours)\n";
    return 0;
}

}  // namespace bench_mpi::cli
