#include "bench_mpi/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/hypergeometric.hpp>
#include <cmath>
#include <functional>

namespace bench_mpi {
namespace statistics {
namespace {

// scipy.stats.hypergeom(M = total, n = good, N = draws), which calls Boost's distribution,
// with scipy's values outside the support [max(0, draws - (total - good)), min(good, draws)].
class Hypergeometric {
  public:
    Hypergeometric(std::int64_t total, std::int64_t good, std::int64_t draws)
        : distribution_(static_cast<unsigned>(good), static_cast<unsigned>(draws),
                        static_cast<unsigned>(total)),
          lowest_(std::max<std::int64_t>(0, draws - (total - good))),
          highest_(std::min(good, draws)) {}

    double pmf(std::int64_t k) const {
        return k < lowest_ || k > highest_
                   ? 0.0
                   : boost::math::pdf(distribution_, static_cast<unsigned>(k));
    }
    double cdf(std::int64_t k) const {
        if (k < lowest_) {
            return 0;
        }
        return k >= highest_ ? 1.0 : boost::math::cdf(distribution_, static_cast<unsigned>(k));
    }
    double sf(std::int64_t k) const {
        if (k < lowest_) {
            return 1;
        }
        return k >= highest_ ? 0.0
                             : boost::math::cdf(boost::math::complement(distribution_,
                                                                        static_cast<unsigned>(k)));
    }

  private:
    boost::math::hypergeometric_distribution<double> distribution_;
    std::int64_t lowest_;
    std::int64_t highest_;
};

// scipy's _binary_search_for_binom_tst: the i in [low, high] with a(i) <= d < a(i+1), for a
// ascending on that range.
std::int64_t binarySearch(const std::function<double(std::int64_t)>& a, double d, std::int64_t low,
                          std::int64_t high) {
    while (low < high) {
        const std::int64_t middle = low + (high - low) / 2;
        const double value = a(middle);
        if (value < d) {
            low = middle + 1;
        } else if (value > d) {
            high = middle - 1;
        } else {
            return middle;
        }
    }
    return a(low) <= d ? low : low - 1;
}

}  // namespace
}  // namespace statistics

double fisherExactTwoSided(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d) {
    if (a + b == 0 || c + d == 0 || a + c == 0 || b + d == 0) {
        return 1;
    }
    // scipy.stats.fisher_exact's two-sided branch, step by step.
    const auto n1 = static_cast<std::int64_t>(a + b);
    const auto n2 = static_cast<std::int64_t>(c + d);
    const auto n = static_cast<std::int64_t>(a + c);
    const auto observed = static_cast<std::int64_t>(a);
    const statistics::Hypergeometric h(n1 + n2, n1, n);
    const auto mode =
        static_cast<std::int64_t>(static_cast<double>(n + 1) * static_cast<double>(n1 + 1) /
                                  static_cast<double>(n1 + n2 + 2));
    const double pExact = h.pmf(observed);
    const double pMode = h.pmf(mode);
    const double epsilon = 1e-14;
    const double gamma = 1 + epsilon;
    if (std::abs(pExact - pMode) / std::max(pExact, pMode) <= epsilon) {
        return 1;
    }
    double p = 0;
    if (observed < mode) {
        const double lower = h.cdf(observed);
        if (h.pmf(n) > pExact * gamma) {
            return std::min(lower, 1.0);
        }
        const std::int64_t guess = statistics::binarySearch(
            [&](std::int64_t x) { return -h.pmf(x); }, -pExact * gamma, mode, n);
        p = lower + h.sf(guess);
    } else {
        const double upper = h.sf(observed - 1);
        if (h.pmf(0) > pExact * gamma) {
            return std::min(upper, 1.0);
        }
        const std::int64_t guess = statistics::binarySearch(
            [&](std::int64_t x) { return h.pmf(x); }, pExact * gamma, 0, mode);
        p = upper + h.cdf(guess);
    }
    return std::min(p, 1.0);
}

}  // namespace bench_mpi
