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

RunRequest TaskRunner::request(const Task& task) const {
    const BenchmarkSpec& benchmark = job_.experiments.at(task.experiment).benchmark;
    RunRequest request;
    request.limits = runLimits(benchmark);
    request.simplify = benchmark.simplify;
    request.progressInterval = benchmark.progressInterval;
    request.savePaths = benchmark.savePaths;
    request.taskId = task.id;
    request.seed = task.seed;
    return request;
}

const PlannerSpec& TaskRunner::planner(const Task& task) const {
    return job_.experiments.at(task.experiment).planners.at(task.planner);
}

RunRecord TaskRunner::run(const Task& task) {
    return runPlanner(problem(task.experiment), registry_, planner(task), request(task));
}

InProcessRuns::InProcessRuns(const JobSource& job)
    : job_(parseJob(job.text, job.file)),
      registry_(plannerRegistryFor(job_, {job.plugins.begin(), job.plugins.end()})),
      runner_(job_, registry_) {}

}  // namespace bench_mpi
