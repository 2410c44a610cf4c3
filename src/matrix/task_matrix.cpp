#include "bench_mpi/matrix.hpp"

#include <algorithm>

namespace bench_mpi {
namespace {

// splitmix64's finaliser: a bijective mix, so distinct inputs give well-spread outputs.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

}  // namespace

std::uint32_t runSeed(std::uint64_t jobSeed, std::uint32_t experiment, std::uint32_t planner,
                      std::uint32_t run) {
    const std::uint64_t base =
        mix(mix(mix(jobSeed) ^ experiment) ^ (static_cast<std::uint64_t>(planner) << 32));
    // Consecutive runs step through [1, kMaxRunSeed] so one instance's runs never collide.
    return static_cast<std::uint32_t>(1 + (base + run) % kMaxRunSeed);
}

TaskMatrix::TaskMatrix(const Job& job, std::uint64_t jobSeed, TaskOrder order) {
    // Ids follow OMPL's order; the hand-out order is a permutation of it.
    std::uint64_t nextId = 0;
    for (std::uint32_t e = 0; e < job.experiments.size(); ++e) {
        const ExperimentSpec& experiment = job.experiments[e];
        for (std::uint32_t p = 0; p < experiment.planners.size(); ++p) {
            for (std::uint32_t r = 0; r < experiment.benchmark.runCount; ++r)
                tasks_.push_back(Task{nextId++, e, p, r, runSeed(jobSeed, e, p, r)});
        }
    }
    if (order == TaskOrder::RoundRobin) {
        std::stable_sort(tasks_.begin(), tasks_.end(),
                         [](const Task& a, const Task& b) { return a.run < b.run; });
    }
    positionOfId_.resize(tasks_.size());
    for (std::size_t i = 0; i < tasks_.size(); ++i) positionOfId_[tasks_[i].id] = i;
}

}  // namespace bench_mpi
