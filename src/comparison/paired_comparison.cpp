// Two planners' costs per problem, paired: Wilcoxon's signed-rank test over the problems.

#include <cmath>
#include <stdexcept>

#include "bench_mpi/comparison.hpp"
#include "holm_family.hpp"

namespace bench_mpi {
namespace comparison {
namespace {

PairedChange testPaired(const PairedSamples& pair) {
    if (pair.base.size() != pair.candidate.size())
        throw std::invalid_argument("paired samples of different sizes");
    PairedChange change;
    change.problems = pair.base.size();
    std::vector<double> differences;
    for (std::size_t p = 0; p < pair.base.size(); ++p) {
        const double base = pair.base[p];
        const double candidate = pair.candidate[p];
        // Unsolved by both: equal, not NaN.
        const double difference = candidate == base ? 0.0 : candidate - base;
        differences.push_back(difference);
        (difference < 0 ? change.better : difference > 0 ? change.worse : change.tied) += 1;
    }
    change.test = wilcoxonSignedRank(differences);
    return change;
}

Verdict pairedVerdict(const PairedChange& change) {
    if (change.problems == 0) return Verdict::Untested;
    if (!change.test || change.adjustedPValue >= kSignificance) return Verdict::Unchanged;
    if (change.test->rankSumPositive > change.test->rankSumNegative) return Verdict::Worse;
    if (change.test->rankSumPositive < change.test->rankSumNegative) return Verdict::Better;
    return Verdict::Unchanged;
}

}  // namespace
}  // namespace comparison

std::vector<PairedChange> comparePaired(const std::vector<PairedSamples>& family) {
    std::vector<PairedChange> changes;
    for (const PairedSamples& pair : family) changes.push_back(comparison::testPaired(pair));
    // Holm over the pairs with a test: one that ties everywhere tests nothing.
    std::vector<PairedChange*> tested;
    for (PairedChange& change : changes) {
        if (change.test)
            tested.push_back(&change);
        else
            change.verdict = comparison::pairedVerdict(change);
    }
    comparison::adjustFamily<PairedChange>(
        tested, [](const PairedChange& change) { return change.test->pValue; },
        comparison::pairedVerdict);
    return changes;
}

bool anyRegression(const std::vector<PairedChange>& changes) {
    for (const PairedChange& change : changes)
        if (change.verdict == Verdict::Worse) return true;
    return false;
}

}  // namespace bench_mpi
