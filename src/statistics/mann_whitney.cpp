#include "bench_mpi/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace bench_mpi {
namespace statistics {
namespace {

struct RankSums {
    double firstSample = 0;  // sum of the mid-ranks of x in the pooled sample
    double tieTerm = 0;      // sum over groups of equal values of t^3 - t
};

RankSums rankSums(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<std::pair<double, bool>> pooled;  // value, from x
    pooled.reserve(x.size() + y.size());
    for (const double value : x) {
        pooled.emplace_back(value, true);
    }
    for (const double value : y) {
        pooled.emplace_back(value, false);
    }
    std::sort(pooled.begin(), pooled.end());
    RankSums sums;
    for (std::size_t first = 0; first < pooled.size();) {
        std::size_t last = first + 1;
        while (last < pooled.size() && pooled[last].first == pooled[first].first) {
            ++last;
        }
        const double midRank = static_cast<double>(first + 1 + last) / 2;
        const double t = static_cast<double>(last - first);
        sums.tieTerm += t * t * t - t;
        for (std::size_t i = first; i < last; ++i) {
            if (pooled[i].second) {
                sums.firstSample += midRank;
            }
        }
        first = last;
    }
    return sums;
}

// P(U <= k) under the null for samples of sizes m and n without ties. The number of
// arrangements with U = j is the coefficient of q^j in the Gaussian binomial [m+n choose s]_q,
// s = min(m, n), built as the product over i = 1..s of (1 - q^(L+i)) / (1 - q^i), L = max(m, n);
// the polynomial is cut at degree k (both steps only look down). Long double keeps the
// cancellation in the subtraction far below scipy's double-precision recursion.
double exactNullCdf(std::size_t m, std::size_t n, std::size_t k) {
    const std::size_t small = std::min(m, n);
    const std::size_t large = std::max(m, n);
    std::vector<long double> counts(k + 1, 0.0L);
    counts[0] = 1;
    long double total = 1;  // C(large + i, i)
    for (std::size_t i = 1; i <= small; ++i) {
        const std::size_t factor = large + i;
        for (std::size_t j = k + 1; j-- > factor;) {
            counts[j] -= counts[j - factor];
        }
        for (std::size_t j = i; j <= k; ++j) {
            counts[j] += counts[j - i];
        }
        total = total * static_cast<long double>(factor) / static_cast<long double>(i);
    }
    const long double below = std::accumulate(counts.begin(), counts.end(), 0.0L);
    return static_cast<double>(below / total);
}

}  // namespace
}  // namespace statistics

MannWhitneyResult mannWhitneyU(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.empty() || y.empty()) {
        throw std::invalid_argument("Mann-Whitney U needs two non-empty samples");
    }
    const double n1 = static_cast<double>(x.size());
    const double n2 = static_cast<double>(y.size());
    const statistics::RankSums sums = statistics::rankSums(x, y);
    MannWhitneyResult result;
    result.u = sums.firstSample - n1 * (n1 + 1) / 2;
    const double u = std::max(result.u, n1 * n2 - result.u);
    // scipy's _mwu_choose_method: asymptotic when both samples exceed 8 values or any tie.
    const bool bothLarge = x.size() > 8 && y.size() > 8;
    result.method =
        bothLarge || sums.tieTerm > 0 ? MannWhitneyMethod::Asymptotic : MannWhitneyMethod::Exact;
    double p = 1;
    if (result.method == MannWhitneyMethod::Exact) {
        // The survival function at u, by symmetry the cdf at n1 n2 - u.
        p = 2 * statistics::exactNullCdf(x.size(), y.size(), static_cast<std::size_t>(n1 * n2 - u));
    } else {
        const double n = n1 + n2;
        const double deviation = std::sqrt(n1 * n2 / 12 * ((n + 1) - sums.tieTerm / (n * (n - 1))));
        // All values equal: no spread, and u is the mean, so nothing to see (scipy: z = -inf).
        if (deviation > 0) {
            const double z = (u - n1 * n2 / 2 - 0.5) / deviation;
            p = 2 * boost::math::cdf(boost::math::complement(boost::math::normal(), z));
        }
    }
    result.pValue = std::clamp(p, 0.0, 1.0);
    return result;
}

std::string methodName(MannWhitneyMethod method) {
    return method == MannWhitneyMethod::Exact ? "exact" : "asymptotic";
}

double varghaDelaneyA12(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.empty() || y.empty()) {
        throw std::invalid_argument("A12 needs two non-empty samples");
    }
    const double n1 = static_cast<double>(x.size());
    const double n2 = static_cast<double>(y.size());
    return (statistics::rankSums(x, y).firstSample - n1 * (n1 + 1) / 2) / (n1 * n2);
}

EffectSize effectSizeOfA12(double a12) {
    // A12 is a ratio of integers: 71/100 is large although 0.71 - 0.5 < 0.21 in doubles.
    const double distance = std::abs(a12 - 0.5) + 1e-12;
    if (distance >= 0.21) {
        return EffectSize::Large;
    }
    if (distance >= 0.14) {
        return EffectSize::Medium;
    }
    if (distance >= 0.06) {
        return EffectSize::Small;
    }
    return EffectSize::Negligible;
}

std::string effectSizeName(EffectSize size) {
    switch (size) {
        case EffectSize::Negligible:
            return "negligible";
        case EffectSize::Small:
            return "small";
        case EffectSize::Medium:
            return "medium";
        case EffectSize::Large:
            return "large";
    }
    return "";
}

}  // namespace bench_mpi
