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

TaskMatrix::TaskMatrix(const Job& job, std::uint64_t jobSeed, TaskOrder order)
    : jobSeed_(jobSeed), order_(order) {
    // Ids follow OMPL's order: experiment by experiment, planner by planner, run by run.
    std::vector<std::uint32_t> runCounts;
    for (std::uint32_t e = 0; e < job.experiments.size(); ++e) {
        const ExperimentSpec& spec = job.experiments[e];
        const auto planners = static_cast<std::uint32_t>(spec.planners.size());
        if (planners == 0 || spec.benchmark.runCount == 0) continue;
        experiments_.push_back({size_, e, planners, spec.benchmark.runCount});
        size_ += static_cast<std::uint64_t>(planners) * spec.benchmark.runCount;
        runCounts.push_back(spec.benchmark.runCount);
    }
    if (order != TaskOrder::RoundRobin) return;
    // Round robin hands out run r of every instance that has one, in id order, then run r + 1:
    // between two distinct run counts the instances taking part stay the same.
    std::sort(runCounts.begin(), runCounts.end());
    runCounts.erase(std::unique(runCounts.begin(), runCounts.end()), runCounts.end());
    std::uint64_t position = 0;
    std::uint32_t firstRun = 0;
    for (const std::uint32_t endRun : runCounts) {
        RunBand band;
        band.firstPosition = position;
        band.firstRun = firstRun;
        for (std::uint32_t k = 0; k < experiments_.size(); ++k) {
            if (experiments_[k].runs < endRun) continue;
            band.experiments.push_back(k);
            band.instancesBefore.push_back(band.instances);
            band.instances += experiments_[k].planners;
        }
        position += band.instances * (endRun - firstRun);
        firstRun = endRun;
        bands_.push_back(std::move(band));
    }
}

Task TaskMatrix::taskOf(const Experiment& experiment, std::uint32_t planner,
                        std::uint32_t run) const {
    return Task{experiment.firstId + static_cast<std::uint64_t>(planner) * experiment.runs + run,
                experiment.index, planner, run, runSeed(jobSeed_, experiment.index, planner, run)};
}

Task TaskMatrix::byId(std::uint64_t id) const {
    const auto next = std::upper_bound(
        experiments_.begin(), experiments_.end(), id,
        [](std::uint64_t value, const Experiment& e) { return value < e.firstId; });
    const Experiment& experiment = *(next - 1);
    const std::uint64_t offset = id - experiment.firstId;
    return taskOf(experiment, static_cast<std::uint32_t>(offset / experiment.runs),
                  static_cast<std::uint32_t>(offset % experiment.runs));
}

Task TaskMatrix::at(std::uint64_t position) const {
    if (order_ == TaskOrder::Ompl) return byId(position);
    const RunBand& band = *(std::upper_bound(bands_.begin(), bands_.end(), position,
                                             [](std::uint64_t value, const RunBand& b) {
                                                 return value < b.firstPosition;
                                             }) -
                            1);
    const std::uint64_t offset = position - band.firstPosition;
    const auto run = static_cast<std::uint32_t>(band.firstRun + offset / band.instances);
    const std::uint64_t instance = offset % band.instances;
    const std::size_t k = static_cast<std::size_t>(
        std::upper_bound(band.instancesBefore.begin(), band.instancesBefore.end(), instance) -
        band.instancesBefore.begin() - 1);
    return taskOf(experiments_[band.experiments[k]],
                  static_cast<std::uint32_t>(instance - band.instancesBefore[k]), run);
}

}  // namespace bench_mpi
