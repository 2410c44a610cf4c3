#include "bench_mpi/run.hpp"

namespace bench_mpi {

TaskRunner::TaskRunner(const Job& job, const PlannerRegistry& registry)
    : job_(job), registry_(registry) {}

TaskRunner::~TaskRunner() = default;

Problem& TaskRunner::problem(std::uint32_t experiment) {
    auto& slot = problems_[experiment];
    if (!slot) slot = std::make_unique<Problem>(job_.experiments.at(experiment));
    return *slot;
}

ExperimentSetupRecord TaskRunner::describe(std::uint32_t experiment) {
    return describeExperiment(problem(experiment), registry_, experiment);
}

RunRecord TaskRunner::run(const Task& task) {
    const ExperimentSpec& experiment = job_.experiments.at(task.experiment);
    RunRequest request;
    request.timeLimit = experiment.benchmark.timeLimit;
    request.memoryLimit = experiment.benchmark.memLimit;
    request.simplify = experiment.benchmark.simplify;
    request.progressInterval = experiment.benchmark.progressInterval;
    request.savePaths = experiment.benchmark.savePaths;
    request.taskId = task.id;
    request.seed = task.seed;
    return runPlanner(problem(task.experiment), registry_, experiment.planners.at(task.planner),
                      request);
}

}  // namespace bench_mpi
