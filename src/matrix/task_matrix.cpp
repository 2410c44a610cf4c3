#include "bench_mpi/matrix.hpp"

#include <algorithm>
#include <string_view>

namespace bench_mpi {
namespace {

// splitmix64's finaliser: a bijective mix, so distinct inputs give well-spread outputs.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// FNV-1a, 64 bits: a hash of text that is the same on every machine and in every build.
std::uint64_t fnv1a(std::uint64_t hash, std::string_view text) {
    for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
    return hash;
}

std::uint64_t rotateLeft32(std::uint64_t x) { return (x << 32) | (x >> 32); }

}  // namespace

std::uint64_t seedIdentity(std::uint32_t declared, const std::vector<SweptValue>& swept) {
    if (swept.empty()) return declared;
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (const SweptValue& value : swept)  // "key=value\n" each
        hash = fnv1a(fnv1a(fnv1a(fnv1a(hash, value.key), "="), value.value), "\n");
    // The top bit set: never the identity of an instance that sweeps nothing (below 2^32).
    return mix(hash ^ declared) | (1ull << 63);
}

std::uint32_t runSeed(std::uint64_t jobSeed, std::uint64_t experiment, std::uint64_t planner,
                      std::uint32_t run) {
    // Rotated so that every bit of the planner's identity counts; for one below 2^32 (a planner
    // that sweeps nothing) that is a shift by 32, the seeds jobs without sweeps always had.
    const std::uint64_t base = mix(mix(mix(jobSeed) ^ experiment) ^ rotateLeft32(planner));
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
        Experiment experiment{
            size_, e, planners, spec.benchmark.runCount, seedIdentity(spec.declared, spec.swept),
            {}};
        for (const PlannerSpec& planner : spec.planners)
            experiment.plannerIdentities.push_back(seedIdentity(planner.declared, planner.swept));
        experiments_.push_back(std::move(experiment));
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
                experiment.index, planner, run,
                runSeed(jobSeed_, experiment.identity, experiment.plannerIdentities[planner], run)};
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
