#include "bench_mpi/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>

namespace bench_mpi {

std::optional<Interval> wilsonInterval(std::uint64_t successes, std::uint64_t trials) {
    if (trials == 0) {
        return std::nullopt;
    }
    // The arithmetic in scipy's order (_binom_wilson_conf_int, after Newcombe 1998).
    const double z = boost::math::quantile(boost::math::normal(), 0.975);
    const double n = static_cast<double>(trials);
    const double p = static_cast<double>(successes) / n;
    const double q = 1 - p;
    const double denominator = 2 * (n + z * z);
    const double centre = (2 * n * p + z * z) / denominator;
    const double delta = z / denominator * std::sqrt(4 * n * p * q + z * z);
    return Interval{successes == 0 ? 0.0 : centre - delta,
                    successes == trials ? 1.0 : centre + delta};
}

double quantileOfSorted(const std::vector<double>& sorted, double q) {
    if (sorted.empty()) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const double position = static_cast<double>(sorted.size() - 1) * q;
    const auto below = static_cast<std::size_t>(std::floor(position));
    if (below + 1 >= sorted.size()) {
        return sorted.back();
    }
    // numpy's _lerp: from the nearer end, so that q = 1 gives the last value exactly.
    const double fraction = position - static_cast<double>(below);
    const double a = sorted[below];
    const double b = sorted[below + 1];
    return fraction >= 0.5 ? b - (b - a) * (1 - fraction) : a + (b - a) * fraction;
}

std::optional<MedianEstimate> medianWithInterval(std::vector<double> values) {
    if (values.empty()) {
        return std::nullopt;
    }
    std::sort(values.begin(), values.end());
    const std::size_t m = values.size();
    MedianEstimate estimate;
    estimate.median = m % 2 == 1 ? values[m / 2] : (values[m / 2 - 1] + values[m / 2]) / 2;
    // The largest j with P(B <= j-1) <= 0.025: the cdf grows with j, so a binary search over
    // 1..m/2 (j = 1 needs 0.5^m <= 0.025, that is m >= 6).
    const boost::math::binomial half(static_cast<double>(m), 0.5);
    const auto admissible = [&](std::size_t j) {
        return boost::math::cdf(half, static_cast<double>(j - 1)) <= 0.025;
    };
    if (m >= 6 && admissible(1)) {
        std::size_t good = 1;
        std::size_t bad = m / 2 + 1;
        while (bad - good > 1) {
            const std::size_t middle = good + (bad - good) / 2;
            (admissible(middle) ? good : bad) = middle;
        }
        estimate.interval = Interval{values[good - 1], values[m - good]};
    }
    return estimate;
}

std::optional<MeanEstimate> meanWithInterval(const std::vector<double>& values) {
    if (values.empty()) {
        return std::nullopt;
    }
    const double m = static_cast<double>(values.size());
    MeanEstimate estimate;
    estimate.mean = std::accumulate(values.begin(), values.end(), 0.0) / m;
    if (values.size() >= 2) {
        double squares = 0;
        for (const double value : values) {
            squares += (value - estimate.mean) * (value - estimate.mean);
        }
        const double standardError = std::sqrt(squares / (m - 1)) / std::sqrt(m);
        const double t = boost::math::quantile(boost::math::students_t(m - 1), 0.975);
        estimate.interval =
            Interval{estimate.mean - t * standardError, estimate.mean + t * standardError};
    }
    return estimate;
}

}  // namespace bench_mpi
