#pragma once
// Holm's correction over one family of tests, then each test's verdict: how every family of
// compare's is corrected (per experiment and measure, and the paired tests over a problem set).

#include <functional>
#include <vector>

#include "bench_mpi/comparison.hpp"

namespace bench_mpi::comparison {

constexpr double kSignificance = 0.05;

// Holm over the tested entries of one family (each has a p-value), then each entry's verdict.
template <class Change>
void adjustFamily(const std::vector<Change*>& family,
                  const std::function<double(const Change&)>& pValue,
                  const std::function<Verdict(const Change&)>& verdict) {
    std::vector<double> pValues;
    for (const Change* change : family) pValues.push_back(pValue(*change));
    const std::vector<double> adjusted = holmAdjusted(pValues);
    for (std::size_t i = 0; i < family.size(); ++i) {
        family[i]->adjustedPValue = adjusted[i];
        family[i]->verdict = verdict(*family[i]);
    }
}

}  // namespace bench_mpi::comparison
