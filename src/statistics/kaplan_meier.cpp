#include "bench_mpi/statistics.hpp"

#include <algorithm>

namespace bench_mpi {

std::vector<SurvivalStep> kaplanMeier(std::vector<SurvivalObservation> observations) {
    std::sort(
        observations.begin(), observations.end(),
        [](const SurvivalObservation& a, const SurvivalObservation& b) { return a.time < b.time; });
    std::vector<SurvivalStep> steps;
    double survival = 1;
    double greenwoodSum = 0;
    std::uint64_t atRisk = observations.size();
    for (auto first = observations.begin(); first != observations.end();) {
        const auto last = std::find_if(first, observations.end(), [&](const auto& observation) {
            return observation.time != first->time;
        });
        const auto events = static_cast<std::uint64_t>(std::count_if(
            first, last, [](const SurvivalObservation& observation) { return observation.event; }));
        if (events > 0) {
            const double n = static_cast<double>(atRisk);
            const double d = static_cast<double>(events);
            survival *= 1 - d / n;
            if (events < atRisk) {
                greenwoodSum += d / (n * (n - d));
            }
            steps.push_back(
                {first->time, survival, survival * survival * greenwoodSum, atRisk, events});
        }
        // Censored at the same time as events still count as at risk for them.
        atRisk -= static_cast<std::uint64_t>(last - first);
        first = last;
    }
    return steps;
}

}  // namespace bench_mpi
