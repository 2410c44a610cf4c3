#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bench_mpi/statistics.hpp"

namespace bench_mpi {

PerformanceProfile performanceProfile(const std::vector<std::vector<double>>& costs) {
    PerformanceProfile profile;
    profile.problems = costs.size();
    if (costs.empty()) return profile;
    const std::size_t solvers = costs.front().size();
    profile.ratios.resize(solvers);
    for (const std::vector<double>& problem : costs) {
        if (problem.size() != solvers)
            throw std::invalid_argument("performance profile: problems of different sizes");
        for (const double cost : problem)
            if (std::isnan(cost) || cost < 0)
                throw std::invalid_argument("performance profile: a cost that is NaN or negative");
        const double best = problem.empty() ? 0 : *std::min_element(problem.begin(), problem.end());
        if (std::isinf(best)) continue;  // no solver solved it: r = infinity for all
        for (std::size_t s = 0; s < solvers; ++s) {
            if (problem[s] == best)
                profile.ratios[s].push_back(1.0);
            else if (best > 0 && std::isfinite(problem[s]))
                profile.ratios[s].push_back(problem[s] / best);
        }
    }
    for (std::vector<double>& ratios : profile.ratios) std::sort(ratios.begin(), ratios.end());
    return profile;
}

double PerformanceProfile::fraction(std::size_t solver, double tau) const {
    if (problems == 0) return 0;
    const std::vector<double>& r = ratios.at(solver);
    const auto within = std::upper_bound(r.begin(), r.end(), tau) - r.begin();
    return static_cast<double>(within) / static_cast<double>(problems);
}

double RuntimeEcdf::fractionBy(double t) const {
    if (trials == 0) return 0;
    const auto by = std::upper_bound(times.begin(), times.end(), t) - times.begin();
    return static_cast<double>(by) / static_cast<double>(trials);
}

void Par10::addSolved(double time) {
    sum_ += time;
    ++runs_;
}

void Par10::addUnsolved(double timeLimit, std::uint64_t count) {
    sum_ += 10 * timeLimit * static_cast<double>(count);
    runs_ += count;
}

void Par10::add(const Par10& other) {
    sum_ += other.sum_;
    runs_ += other.runs_;
}

double Par10::value() const {
    return runs_ == 0 ? std::numeric_limits<double>::quiet_NaN()
                      : sum_ / static_cast<double>(runs_);
}

}  // namespace bench_mpi
