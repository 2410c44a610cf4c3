#include <boost/math/distributions/normal.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bench_mpi/statistics.hpp"

namespace bench_mpi {
namespace statistics {
namespace {

void requireTwoOrMore(std::size_t k) {
    if (k < 2) throw std::invalid_argument("the studentized range needs k >= 2");
}

// Phi(z) - Phi(z - q) for q >= 0, from the nearer tail so that it keeps its digits far out.
double probabilityBetween(double z, double q) {
    const boost::math::normal normal;
    if (z - q / 2 > 0)
        return boost::math::cdf(boost::math::complement(normal, z - q)) -
               boost::math::cdf(boost::math::complement(normal, z));
    return boost::math::cdf(normal, z) - boost::math::cdf(normal, z - q);
}

}  // namespace
}  // namespace statistics

double studentizedRangeCdf(double q, std::size_t k) {
    statistics::requireTwoOrMore(k);
    if (!(q > 0)) return 0;
    if (std::isinf(q)) return 1;
    const boost::math::normal normal;
    const double kk = static_cast<double>(k);
    // Below z = -12 phi(z) < 1e-32, above z = q + 12 Phi(z) - Phi(z - q) < 1e-32: the finite
    // interval loses nothing in double precision.
    const auto integrand = [&](double z) {
        const double between = statistics::probabilityBetween(z, q);
        return between <= 0 ? 0.0 : boost::math::pdf(normal, z) * std::pow(between, kk - 1);
    };
    const double cdf = kk * boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
                                integrand, -12.0, q + 12, 15, 1e-15);
    return std::min(cdf, 1.0);
}

double studentizedRangeQuantile(double p, std::size_t k) {
    statistics::requireTwoOrMore(k);
    if (!(p > 0 && p < 1)) throw std::invalid_argument("a quantile needs 0 < p < 1");
    const auto gap = [&](double q) { return studentizedRangeCdf(q, k) - p; };
    double high = 1;
    while (gap(high) < 0) high *= 2;
    std::uintmax_t iterations = 200;
    const auto [low, upper] = boost::math::tools::toms748_solve(
        gap, 0.0, high, -p, gap(high), boost::math::tools::eps_tolerance<double>(52), iterations);
    return (low + upper) / 2;
}

double nemenyiCriticalDifference(std::size_t k, std::size_t n, double alpha) {
    statistics::requireTwoOrMore(k);
    if (n == 0) throw std::invalid_argument("a critical difference needs a block");
    const double q = studentizedRangeQuantile(1 - alpha, k) / std::sqrt(2.0);
    const double kk = static_cast<double>(k);
    return q * std::sqrt(kk * (kk + 1) / (6 * static_cast<double>(n)));
}

}  // namespace bench_mpi
