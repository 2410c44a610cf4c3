#pragma once
// One run: one planner instance, one problem, one seed. Solves under the time and memory
// limits and records the properties OMPL 1.5.2's Benchmark records, with the same names,
// types and meaning (docs/output.md), sampling progress properties while the planner runs.

#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "bench_mpi/config.hpp"
#include "bench_mpi/matrix.hpp"
#include "bench_mpi/planners.hpp"
#include "bench_mpi/problem.hpp"
#include "bench_mpi/records.hpp"

namespace bench_mpi {

struct RunRequest {
    RunLimits limits;  // the run itself keeps timeSeconds and memoryBytes
    bool simplify = true;
    double progressInterval = 0.05;  // seconds between progress samples
    SavePaths savePaths = SavePaths::None;
    std::uint64_t taskId = 0;
    std::uint32_t seed = 1;  // OMPL's RNG seed for the run

    // Called from the progress thread with every sample as it is taken; and once solve() has
    // returned, then again after each later measurement (the solution's properties, its
    // simplification, the planner's data), with every property known by then. A sandboxed run
    // streams both out of its process, so that a run killed or crashing later keeps them.
    std::function<void(const std::vector<std::string>& names,
                       const std::vector<std::string>& sample)>
        onProgressSample;
    std::function<void(const PropertyMap& properties)> onMeasured;
};

// The planner's own run properties (PlannerData::properties) added to what bench_mpi measured.
// A planner never replaces a measured value: a name whose column (the name without its type
// word, compared as SQLite compares column names) bench_mpi uses is stored as
// "planner <name>". A value that does not read as its type (REAL, INTEGER, BOOLEAN, ENUM) is
// stored as NULL. Each such change is described in `notes`, one line each.
void addPlannerProperties(const PropertyMap& plannerProperties, PropertyMap& properties,
                          std::string& notes);

// The text of a file of /proc: one open and a few reads, no stream (a stream's first use in a
// run's fresh process costs a good part of a millisecond). Empty if it cannot be read.
std::string procFileText(const std::string& path);

// The resident set of a process in bytes (/proc/<pid>/statm), 0 if it is gone: the memory
// measure of OMPL's Benchmark, which a run's "memory REAL" and its memory limit use.
std::uint64_t residentBytes(pid_t pid);

// Runs `planner` on `problem`. OMPL's RNG is seeded with request.seed before the planner or any
// sampler exists, so a run is reproduced by its seed. A planner that throws ends as status
// Crash with termination "exception" ("memory limit" for std::bad_alloc); the properties say
// what could still be measured.
RunRecord runPlanner(Problem& problem, const PlannerRegistry& registry, const PlannerSpec& planner,
                     const RunRequest& request);

// The setup text of the log and one PlannerRecord per planner instance. This configures and
// sets up every instance once, so it is also the check that each planner fits the problem.
// Throws JobError.
ExperimentSetupRecord describeExperiment(Problem& problem, const PlannerRegistry& registry,
                                         std::uint32_t experimentIndex);

// The worker's side of a job: builds each experiment's problem on first use, keeps it for
// every later task of that experiment, and runs tasks. Robot problems of one robot share its
// model and meshes, loaded once.
class TaskRunner {
  public:
    TaskRunner(const Job& job, const PlannerRegistry& registry);
    ~TaskRunner();

    Problem& problem(std::uint32_t experiment);
    ExperimentSetupRecord describe(std::uint32_t experiment);
    // The request and the planner instance of a task, from its experiment.
    RunRequest request(const Task& task) const;
    const PlannerSpec& planner(const Task& task) const;
    const PlannerRegistry& registry() const { return registry_; }
    const Job& job() const { return job_; }
    // Runs the task in this process.
    RunRecord run(const Task& task);

  private:
    const Job& job_;
    const PlannerRegistry& registry_;
    RobotModels robots_;
    std::map<std::uint32_t, std::unique_ptr<Problem>> problems_;
};

// A worker's runs of one job in its own process (--in-process: no sandbox, no hard limits):
// the job parsed from what the master sent, its planners (with their plugins) and a TaskRunner.
// The sandbox helper is one too: it forks each run from the runner.
class InProcessRuns {
  public:
    explicit InProcessRuns(const JobSource& job);
    RunRecord run(const Task& task) { return runner_.run(task); }
    TaskRunner& runner() { return runner_; }

  private:
    Job job_;
    PlannerRegistry registry_;
    TaskRunner runner_;
};

}  // namespace bench_mpi
