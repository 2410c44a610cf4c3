// The Suite section's model: a problem set's views (the suite module's Suite) as the page draws
// them: curves at a bounded number of steps, the planners in the order of their ranks and the
// cliques of the critical-difference diagram.

#include <algorithm>
#include <cmath>
#include <numeric>

#include "report_model.hpp"

namespace bench_mpi::report {

namespace {

// Of values ascending, the last index of each distinct value.
std::vector<std::size_t> lastOfEachValue(const std::vector<double>& ascending) {
    std::vector<std::size_t> last;
    for (std::size_t i = 0; i < ascending.size(); ++i)
        if (i + 1 == ascending.size() || ascending[i + 1] != ascending[i]) last.push_back(i);
    return last;
}

// The steps of an ECDF of `total` trials whose successes came at `ascending`: at most `points`.
FractionCurve stepsOf(const std::vector<double>& ascending, std::uint64_t total,
                      std::size_t points) {
    FractionCurve curve;
    if (total == 0) return curve;
    const std::vector<std::size_t> steps = lastOfEachValue(ascending);
    for (const std::size_t k : spreadIndices(steps.size(), points)) {
        curve.x.push_back(ascending[steps[k]]);
        curve.y.push_back(static_cast<double>(steps[k] + 1) / static_cast<double>(total));
    }
    return curve;
}

}  // namespace

FractionCurve profileCurve(const PerformanceProfile& profile, std::size_t solver,
                           std::size_t points) {
    const std::vector<double>& ratios = profile.ratios[solver];
    FractionCurve curve = stepsOf(ratios, profile.problems, points);
    if (profile.problems > 0 && (curve.x.empty() || curve.x.front() > 1)) {
        curve.x.insert(curve.x.begin(), 1);
        curve.y.insert(curve.y.begin(), 0);
    }
    return curve;
}

FractionCurve ecdfCurve(const RuntimeEcdf& ecdf, std::size_t points) {
    return stepsOf(ecdf.times, ecdf.trials, points);
}

std::vector<std::pair<std::size_t, std::size_t>> rankCliques(const std::vector<double>& ascending,
                                                             double cd) {
    std::vector<std::pair<std::size_t, std::size_t>> cliques;
    std::size_t reached = 0;  // the last planner of the cliques so far
    for (std::size_t i = 0; i < ascending.size(); ++i) {
        std::size_t j = i;
        while (j + 1 < ascending.size() && ascending[j + 1] - ascending[i] < cd) ++j;
        if (j > i && j > reached) cliques.emplace_back(i, j);
        reached = std::max(reached, j);
    }
    return cliques;
}

SuiteModel suiteModel(const Suite& suite, const Detail& detail) {
    SuiteModel model;
    model.name = suite.name;
    model.costLabel = suite.costLabel;
    model.problems = suite.problems;
    model.rankedProblems = suite.rankedProblems.size();
    model.unsolvedByAll = suite.unsolvedByAll;
    for (std::size_t s = 0; s < suite.planners.size(); ++s) {
        const SuitePlanner& planner = suite.planners[s];
        SuitePlannerModel shown;
        shown.name = planner.label;
        shown.runs = planner.runs;
        shown.solved = planner.solved;
        shown.success = planner.success;
        shown.par10 = planner.par10;
        shown.averageRank = planner.averageRank;
        for (const double tau : kProfileTaus)
            shown.profileAtTaus.push_back(suite.profile.fraction(s, tau));
        shown.profile = profileCurve(suite.profile, s, detail.profilePoints);
        shown.trials = planner.solvedBy.trials;
        shown.solvedBy = ecdfCurve(planner.solvedBy, detail.curvePoints);
        if (planner.targetsReachedBy) {
            shown.targetTrials = planner.targetsReachedBy->trials;
            shown.targetsReachedBy = ecdfCurve(*planner.targetsReachedBy, detail.curvePoints);
        }
        shown.anytimeCost = planner.anytimeCost;
        model.planners.push_back(std::move(shown));
    }
    model.friedman = suite.friedman;
    model.criticalDifference = suite.criticalDifference;
    model.alpha = suite.alpha;
    model.rankOrder.resize(suite.planners.size());
    std::iota(model.rankOrder.begin(), model.rankOrder.end(), 0);
    // No rank (NaN) goes last.
    const auto rankOf = [&](std::size_t s) {
        const double rank = suite.planners[s].averageRank;
        return std::isnan(rank) ? HUGE_VAL : rank;
    };
    std::stable_sort(model.rankOrder.begin(), model.rankOrder.end(),
                     [&](std::size_t a, std::size_t b) { return rankOf(a) < rankOf(b); });
    if (suite.criticalDifference) {
        std::vector<double> ranks;
        for (const std::size_t s : model.rankOrder)
            if (!std::isnan(suite.planners[s].averageRank)) ranks.push_back(rankOf(s));
        model.cliques = rankCliques(ranks, *suite.criticalDifference);
    }
    model.hardestFirst = suite.hardestFirst;
    model.cells = suite.cells;
    model.targets = suite.targets;
    model.anytimeTimes = suite.anytimeTimes;
    model.pairs = suite.pairs;
    return model;
}

}  // namespace bench_mpi::report
