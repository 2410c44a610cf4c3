#pragma once
// The experiment x planner instance x run matrix of a job, as tasks with stable ids and seeds
// that depend only on the task's identity (never on who runs it, or when).

#include <cstdint>
#include <vector>

#include "bench_mpi/config.hpp"

namespace bench_mpi {

struct Task {
    std::uint64_t id = 0;          // position in OMPL's order: stable for a given job file
    std::uint32_t experiment = 0;  // index into Job::experiments
    std::uint32_t planner = 0;     // index into ExperimentSpec::planners
    std::uint32_t run = 0;         // 0-based run index of that planner instance
    std::uint32_t seed = 0;        // OMPL RNG seed for this run, in [1, kMaxRunSeed]

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& id& experiment& planner& run& seed;
    }
};

// OMPL seeds its seed generator (std::ranlux24_base) through a linear congruential engine
// modulo 2147483563, so larger seeds alias smaller ones. Run seeds stay below that.
constexpr std::uint32_t kMaxRunSeed = 2147483562u;

// The seed of one run: a hash of (job seed, experiment, planner) plus the run index, so the
// runs of one planner instance never share a seed (up to kMaxRunSeed runs).
std::uint32_t runSeed(std::uint64_t jobSeed, std::uint32_t experiment, std::uint32_t planner,
                      std::uint32_t run);

enum class TaskOrder {
    RoundRobin,  // run 0 of every planner of every experiment, then run 1, ...
    Ompl,        // OMPL's order: experiment by experiment, planner by planner
};

class TaskMatrix {
  public:
    TaskMatrix(const Job& job, std::uint64_t jobSeed, TaskOrder order);

    // Every task once, in hand-out order.
    const std::vector<Task>& tasks() const { return tasks_; }
    // The task with this id (ids are 0 .. size()-1).
    const Task& byId(std::uint64_t id) const { return tasks_[positionOfId_[id]]; }
    std::size_t size() const { return tasks_.size(); }

  private:
    std::vector<Task> tasks_;
    std::vector<std::uint64_t> positionOfId_;
};

}  // namespace bench_mpi
