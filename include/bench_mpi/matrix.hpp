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

// The identity of an experiment or a planner instance in its runs' seeds: its declared index
// when it sweeps nothing (so a job without sweeps keeps the seeds it always had), else that
// index mixed with a hash of its swept values' text, so that the runs of one value keep their
// seeds when a sweep gains or loses other values.
std::uint64_t seedIdentity(std::uint32_t declared, const std::vector<SweptValue>& swept);

// The seed of one run: a hash of (job seed, experiment identity, planner identity) plus the
// run index, so the runs of one planner instance never share a seed (up to kMaxRunSeed runs).
std::uint32_t runSeed(std::uint64_t jobSeed, std::uint64_t experiment, std::uint64_t planner,
                      std::uint32_t run);

enum class TaskOrder {
    RoundRobin,  // run 0 of every planner of every experiment, then run 1, ...
    Ompl,        // OMPL's order: experiment by experiment, planner by planner
};

// Tasks are computed from their id or hand-out position when asked for: the matrix holds a few
// numbers per experiment, never one per task, so a job of 10^8 tasks starts at once.
class TaskMatrix {
  public:
    TaskMatrix(const Job& job, std::uint64_t jobSeed, TaskOrder order);

    // The task at this position (0 .. size()-1) of the hand-out order.
    Task at(std::uint64_t position) const;
    // The task with this id (ids are 0 .. size()-1).
    Task byId(std::uint64_t id) const;
    std::uint64_t size() const { return size_; }

  private:
    struct Experiment {
        std::uint64_t firstId = 0;
        std::uint32_t index = 0;  // into Job::experiments
        std::uint32_t planners = 0;
        std::uint32_t runs = 0;
        std::uint64_t identity = 0;                    // seedIdentity of the experiment
        std::vector<std::uint64_t> plannerIdentities;  // and of each of its planner instances
    };
    // Round robin: a stretch of run indices in which the same planner instances take part (those
    // of experiments with more runs than firstRun), each run index handing out one task of each.
    struct RunBand {
        std::uint64_t firstPosition = 0;
        std::uint32_t firstRun = 0;
        std::uint64_t instances = 0;
        std::vector<std::uint32_t> experiments;      // into experiments_, those taking part
        std::vector<std::uint64_t> instancesBefore;  // of each of them, within the band
    };
    Task taskOf(const Experiment& experiment, std::uint32_t planner, std::uint32_t run) const;

    std::uint64_t jobSeed_ = 0;
    TaskOrder order_ = TaskOrder::RoundRobin;
    std::uint64_t size_ = 0;
    std::vector<Experiment> experiments_;  // those with tasks, in job order
    std::vector<RunBand> bands_;           // RoundRobin only, in hand-out order
};

}  // namespace bench_mpi
