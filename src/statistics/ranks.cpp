#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "bench_mpi/statistics.hpp"

namespace bench_mpi {
namespace statistics {
namespace {

// The mid-ranks of values and, for the tie correction, sum over groups of equal values of
// t^3 - t.
struct Ranked {
    std::vector<double> ranks;
    double tieTerm = 0;
};

Ranked rankWithTies(const std::vector<double>& values) {
    if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); }))
        throw std::invalid_argument("ranks of NaN");
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    Ranked ranked{std::vector<double>(values.size()), 0};
    for (std::size_t first = 0; first < order.size();) {
        std::size_t last = first + 1;
        while (last < order.size() && values[order[last]] == values[order[first]]) ++last;
        const double midRank = static_cast<double>(first + 1 + last) / 2;
        const double t = static_cast<double>(last - first);
        ranked.tieTerm += t * t * t - t;
        for (std::size_t i = first; i < last; ++i) ranked.ranks[order[i]] = midRank;
        first = last;
    }
    return ranked;
}

void requireEqualSizes(const std::vector<std::vector<double>>& blocks) {
    for (const auto& block : blocks)
        if (block.size() != blocks.front().size())
            throw std::invalid_argument("blocks of different sizes");
}

}  // namespace
}  // namespace statistics

std::vector<double> midRanks(const std::vector<double>& values) {
    return statistics::rankWithTies(values).ranks;
}

std::vector<double> averageRanks(const std::vector<std::vector<double>>& blocks) {
    if (blocks.empty()) return {};
    statistics::requireEqualSizes(blocks);
    std::vector<double> sums(blocks.front().size(), 0.0);
    for (const auto& block : blocks) {
        const std::vector<double> ranks = midRanks(block);
        for (std::size_t t = 0; t < ranks.size(); ++t) sums[t] += ranks[t];
    }
    for (double& sum : sums) sum /= static_cast<double>(blocks.size());
    return sums;
}

std::optional<FriedmanResult> friedmanTest(const std::vector<std::vector<double>>& blocks) {
    if (blocks.empty() || blocks.front().size() < 3) return std::nullopt;
    statistics::requireEqualSizes(blocks);
    const double k = static_cast<double>(blocks.front().size());
    const double n = static_cast<double>(blocks.size());
    std::vector<double> rankSums(blocks.front().size(), 0.0);
    double ties = 0;
    for (const auto& block : blocks) {
        const statistics::Ranked ranked = statistics::rankWithTies(block);
        ties += ranked.tieTerm;
        for (std::size_t t = 0; t < rankSums.size(); ++t) rankSums[t] += ranked.ranks[t];
    }
    // scipy's arithmetic, in its order.
    const double c = 1 - ties / (k * (k * k - 1) * n);
    if (c <= 0) return std::nullopt;
    double squares = 0;
    for (const double sum : rankSums) squares += sum * sum;
    FriedmanResult result;
    result.statistic = (12.0 / (k * n * (k + 1)) * squares - 3 * n * (k + 1)) / c;
    result.pValue = result.statistic <= 0 ? 1.0
                                          : boost::math::cdf(boost::math::complement(
                                                boost::math::chi_squared(k - 1), result.statistic));
    return result;
}

}  // namespace bench_mpi
