#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "bench_mpi/statistics.hpp"

namespace bench_mpi {
namespace statistics {
namespace {

constexpr std::size_t kLargestExact = 50;  // scipy's bound for method='auto'

// The null distribution of R+ for n differences without ties: P(R+ = r), r = 0 .. n(n+1)/2, as
// scipy's _get_wilcoxon_distr builds it (each rank is in R+ with probability 1/2).
std::vector<double> signedRankDistribution(std::size_t n) {
    std::vector<double> pmf{1.0};
    for (std::size_t k = 1; k <= n; ++k) {
        std::vector<double> next(k * (k + 1) / 2 + 1, 0.0);
        for (std::size_t r = 0; r < pmf.size(); ++r) {
            next[r] += pmf[r] * 0.5;
            next[r + k] += pmf[r] * 0.5;
        }
        pmf = std::move(next);
    }
    return pmf;
}

}  // namespace
}  // namespace statistics

std::optional<WilcoxonResult> wilcoxonSignedRank(const std::vector<double>& differences) {
    std::vector<double> nonzero;
    for (const double d : differences) {
        if (std::isnan(d)) throw std::invalid_argument("Wilcoxon of a NaN difference");
        if (d != 0) nonzero.push_back(d);
    }
    if (nonzero.empty()) return std::nullopt;
    std::vector<double> magnitudes(nonzero.size());
    std::transform(nonzero.begin(), nonzero.end(), magnitudes.begin(),
                   [](double d) { return std::abs(d); });
    const std::vector<double> ranks = midRanks(magnitudes);
    WilcoxonResult result;
    result.nonzero = nonzero.size();
    for (std::size_t i = 0; i < nonzero.size(); ++i)
        (nonzero[i] > 0 ? result.rankSumPositive : result.rankSumNegative) += ranks[i];
    result.statistic = std::min(result.rankSumPositive, result.rankSumNegative);

    std::vector<double> sorted = magnitudes;
    std::sort(sorted.begin(), sorted.end());
    const bool ties = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
    const double n = static_cast<double>(nonzero.size());
    if (nonzero.size() <= statistics::kLargestExact && !ties) {
        result.method = WilcoxonMethod::Exact;
        const std::vector<double> pmf = statistics::signedRankDistribution(nonzero.size());
        const auto rPlus = static_cast<std::size_t>(result.rankSumPositive);
        if (rPlus == (pmf.size() - 1) / 2) {
            result.pValue = 1;
        } else {
            const double less = std::accumulate(pmf.begin(), pmf.begin() + rPlus + 1, 0.0);
            const double greater = std::accumulate(pmf.begin() + rPlus, pmf.end(), 0.0);
            result.pValue = std::clamp(2 * std::min(less, greater), 0.0, 1.0);
        }
        return result;
    }
    result.method = WilcoxonMethod::Asymptotic;
    const double mean = n * (n + 1) * 0.25;
    double variance = n * (n + 1) * (2 * n + 1);
    for (std::size_t first = 0; first < sorted.size();) {
        std::size_t last = first + 1;
        while (last < sorted.size() && sorted[last] == sorted[first]) ++last;
        const double t = static_cast<double>(last - first);
        if (t > 1) variance -= 0.5 * t * (t * t - 1);
        first = last;
    }
    const double z = (result.statistic - mean) / std::sqrt(variance / 24);
    result.pValue =
        2 * boost::math::cdf(boost::math::complement(boost::math::normal(), std::abs(z)));
    return result;
}

std::string methodName(WilcoxonMethod method) {
    return method == WilcoxonMethod::Exact ? "exact" : "asymptotic";
}

}  // namespace bench_mpi
