#include <functional>
#include <map>

#include "bench_mpi/comparison.hpp"
#include "holm_family.hpp"

namespace bench_mpi {
namespace comparison {
namespace {

constexpr double kSmallEffect = 0.06;  // |A12 - 0.5| of a small effect (docs/statistics.md)

double rate(std::uint64_t solved, std::uint64_t runs) {
    return static_cast<double>(solved) / static_cast<double>(runs);
}

std::optional<SuccessChange> testSuccess(const MatchedPlanner& pair) {
    if (!pair.base.solved || !pair.candidate.solved || pair.base.runs == 0 ||
        pair.candidate.runs == 0) {
        return std::nullopt;
    }
    SuccessChange change;
    change.baseSolved = *pair.base.solved;
    change.baseRuns = pair.base.runs;
    change.candidateSolved = *pair.candidate.solved;
    change.candidateRuns = pair.candidate.runs;
    change.baseInterval = wilsonInterval(change.baseSolved, change.baseRuns);
    change.candidateInterval = wilsonInterval(change.candidateSolved, change.candidateRuns);
    change.pValue =
        fisherExactTwoSided(change.baseSolved, change.baseRuns - change.baseSolved,
                            change.candidateSolved, change.candidateRuns - change.candidateSolved);
    return change;
}

ValueChange testValues(const std::vector<double>& base, const std::vector<double>& candidate) {
    ValueChange change;
    change.base = medianWithInterval(base);
    change.candidate = medianWithInterval(candidate);
    if (!base.empty() && !candidate.empty()) {
        change.test = mannWhitneyU(candidate, base);
        change.a12 = varghaDelaneyA12(candidate, base);
    }
    return change;
}

Verdict successVerdict(const SuccessChange& change) {
    if (change.adjustedPValue >= kSignificance) {
        return Verdict::Unchanged;
    }
    const double before = rate(change.baseSolved, change.baseRuns);
    const double after = rate(change.candidateSolved, change.candidateRuns);
    return after < before ? Verdict::Worse : after > before ? Verdict::Better : Verdict::Unchanged;
}

// Larger times and costs are worse.
Verdict valueVerdict(const ValueChange& change) {
    if (change.adjustedPValue >= kSignificance) {
        return Verdict::Unchanged;
    }
    if (change.a12 > 0.5 + kSmallEffect) {
        return Verdict::Worse;
    }
    return change.a12 < 0.5 - kSmallEffect ? Verdict::Better : Verdict::Unchanged;
}

}  // namespace
}  // namespace comparison

std::string verdictName(Verdict verdict) {
    switch (verdict) {
        case Verdict::Unchanged:
            return "";
        case Verdict::Better:
            return "better";
        case Verdict::Worse:
            return "WORSE";
        case Verdict::Untested:
            return "untested";
    }
    return "";
}

std::vector<PlannerChange> comparePlanners(const std::vector<MatchedPlanner>& pairs) {
    std::vector<PlannerChange> changes;
    for (const MatchedPlanner& pair : pairs) {
        PlannerChange change{pair.experiment, pair.planner, comparison::testSuccess(pair),
                             comparison::testValues(pair.base.times, pair.candidate.times),
                             std::nullopt};
        if (!pair.base.finalCosts.empty() || !pair.candidate.finalCosts.empty()) {
            change.finalCost =
                comparison::testValues(pair.base.finalCosts, pair.candidate.finalCosts);
        }
        changes.push_back(std::move(change));
    }
    // The families: per experiment, the success tests, the time tests, the cost tests.
    struct Families {
        std::vector<SuccessChange*> success;
        std::vector<ValueChange*> time, cost;
    };
    std::map<std::string, Families> byExperiment;
    for (PlannerChange& change : changes) {
        Families& families = byExperiment[change.experiment];
        if (change.success) {
            families.success.push_back(&*change.success);
        }
        if (change.time.test) {
            families.time.push_back(&change.time);
        }
        if (change.finalCost && change.finalCost->test) {
            families.cost.push_back(&*change.finalCost);
        }
    }
    const std::function<double(const ValueChange&)> valueP = [](const ValueChange& change) {
        return change.test->pValue;
    };
    for (auto& [experiment, families] : byExperiment) {
        comparison::adjustFamily<SuccessChange>(
            families.success, [](const SuccessChange& change) { return change.pValue; },
            comparison::successVerdict);
        comparison::adjustFamily<ValueChange>(families.time, valueP, comparison::valueVerdict);
        comparison::adjustFamily<ValueChange>(families.cost, valueP, comparison::valueVerdict);
    }
    return changes;
}

bool anyRegression(const std::vector<PlannerChange>& changes) {
    for (const PlannerChange& change : changes) {
        if ((change.success && change.success->verdict == Verdict::Worse) ||
            change.time.verdict == Verdict::Worse ||
            (change.finalCost && change.finalCost->verdict == Verdict::Worse)) {
            return true;
        }
    }
    return false;
}

}  // namespace bench_mpi
