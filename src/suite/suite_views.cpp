// The views of a suite, computed from what the passes gathered (suite_read.cpp).

#include <algorithm>
#include <cmath>
#include <numeric>

#include "suite_data.hpp"

namespace bench_mpi {
namespace suite {
namespace {

// A value relative to the best, as a performance ratio: 1 at the best (0 of 0 too), infinite
// where the best is 0 or infinite and the value is not the best.
double relativeToBest(double value, double best) {
    if (value == best) return std::isinf(best) ? kUnsolved : 1.0;
    if (best == 0 || std::isinf(best)) return kUnsolved;
    return value / best;
}

SuiteCell cellOf(const CellRuns& runs) {
    SuiteCell cell;
    cell.runs = runs.solved + runs.unsolved;
    cell.solved = runs.solved;
    cell.cost = medianWithInfinities(runs.solvedCosts, runs.unsolved);
    if (!runs.solvedTimes.empty())
        cell.medianSolvedTime = medianWithInfinities(runs.solvedTimes, 0);
    return cell;
}

// Each problem's best cost: the lowest best cost so far of any run.
std::vector<double> bestCosts(const SuiteRuns& runs) {
    std::vector<double> best(runs.problems.size(), kUnsolved);
    for (std::size_t p = 0; p < runs.problems.size(); ++p)
        for (const CellRuns& cell : runs.cells[p])
            for (const auto& [time, cost] : cell.improvements) best[p] = std::min(best[p], cost);
    return best;
}

// The first time each run's best cost reached each target: one time per run and target reached.
RuntimeEcdf targetsReached(const SuiteRuns& runs, std::size_t planner,
                           const std::vector<double>& best, const std::vector<double>& targets) {
    RuntimeEcdf ecdf;
    for (std::size_t p = 0; p < runs.problems.size(); ++p) {
        const CellRuns& cell = runs.cells[p][planner];
        ecdf.trials += cell.allRuns() * targets.size();
        for (std::size_t r = 0; r < cell.runsWithCost(); ++r) {
            const auto [first, last] = cell.run(r);
            for (const double target : targets) {
                const auto reached = std::find_if(first, last, [&](const auto& improvement) {
                    return improvement.second <= target * best[p];
                });
                if (reached != last) ecdf.times.push_back(reached->first);
            }
        }
    }
    std::sort(ecdf.times.begin(), ecdf.times.end());
    return ecdf;
}

// The median of values (numpy.median; +infinity counts as the largest value).
double medianOf(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return medianWithInfinities(values, 0);
}

// The median over the problems the planner ran of its runs' median best cost so far relative to
// the problem's best, at each time.
std::vector<double> anytimeCost(const SuiteRuns& runs, std::size_t planner,
                                const std::vector<double>& best, const std::vector<double>& times) {
    std::vector<std::vector<double>> perTime(times.size());  // a value per problem
    std::vector<double> ofRuns;
    for (std::size_t p = 0; p < runs.problems.size(); ++p) {
        const CellRuns& cell = runs.cells[p][planner];
        if (cell.allRuns() == 0) continue;
        // ofRuns[t * runs + r]: run r's best cost so far at times[t].
        const std::size_t runCount = cell.runsWithCost();
        ofRuns.assign(times.size() * runCount, kUnsolved);
        for (std::size_t r = 0; r < runCount; ++r) {
            auto [step, last] = cell.run(r);
            double soFar = kUnsolved;
            for (std::size_t t = 0; t < times.size(); ++t) {
                for (; step != last && step->first <= times[t]; ++step) soFar = step->second;
                ofRuns[t * runCount + r] = soFar;
            }
        }
        const std::uint64_t withoutCost = cell.allRuns() - runCount;
        for (std::size_t t = 0; t < times.size(); ++t) {
            std::vector<double> values(
                ofRuns.begin() + static_cast<std::ptrdiff_t>(t * runCount),
                ofRuns.begin() + static_cast<std::ptrdiff_t>((t + 1) * runCount));
            std::sort(values.begin(), values.end());
            perTime[t].push_back(
                relativeToBest(medianWithInfinities(values, withoutCost), best[p]));
        }
    }
    std::vector<double> cost;
    for (std::vector<double>& values : perTime) cost.push_back(medianOf(std::move(values)));
    return cost;
}

// The ranks' values on one problem: planners with equal (success rate, cost) share a value, a
// higher rate or, at an equal rate, a lower cost a lower one.
std::vector<double> rankKeys(const std::vector<SuiteCell>& cells) {
    std::vector<std::pair<double, double>> keys;
    for (const SuiteCell& cell : cells) keys.emplace_back(-cell.successRate(), cell.cost);
    std::vector<std::pair<double, double>> distinct = keys;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::vector<double> ordinals;
    for (const auto& key : keys)
        ordinals.push_back(static_cast<double>(
            std::lower_bound(distinct.begin(), distinct.end(), key) - distinct.begin()));
    return ordinals;
}

std::vector<std::size_t> hardestFirst(const Suite& suite) {
    std::vector<double> success(suite.problems.size()), best(suite.problems.size(), kUnsolved);
    for (std::size_t p = 0; p < suite.problems.size(); ++p) {
        std::uint64_t runs = 0, solved = 0;
        for (const SuiteCell& cell : suite.cells[p]) {
            runs += cell.runs;
            solved += cell.solved;
            if (cell.runs > 0) best[p] = std::min(best[p], cell.cost);
        }
        success[p] = runs == 0 ? 2.0 : static_cast<double>(solved) / static_cast<double>(runs);
    }
    std::vector<std::size_t> order(suite.problems.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (success[a] != success[b]) return success[a] < success[b];
        return best[a] > best[b];
    });
    return order;
}

std::vector<SuitePair> pairsOf(const Suite& suite) {
    std::vector<SuitePair> pairs;
    std::vector<PairedSamples> family;
    for (std::size_t i = 0; i < suite.planners.size(); ++i) {
        for (std::size_t j = i + 1; j < suite.planners.size(); ++j) {
            PairedSamples samples;
            for (std::size_t p = 0; p < suite.problems.size(); ++p) {
                if (suite.cells[p][i].runs == 0 || suite.cells[p][j].runs == 0) continue;
                samples.base.push_back(suite.cells[p][i].cost);
                samples.candidate.push_back(suite.cells[p][j].cost);
            }
            if (samples.base.empty()) continue;  // no problem in common: nothing to pair
            family.push_back(std::move(samples));
            pairs.push_back({i, j, {}});
        }
    }
    const std::vector<PairedChange> changes = comparePaired(family);
    for (std::size_t i = 0; i < pairs.size(); ++i) pairs[i].change = changes[i];
    return pairs;
}

}  // namespace

Suite suiteOf(const std::string& name, const SuiteRuns& runs, const SuiteOptions& options) {
    Suite result;
    result.name = name;
    result.costLabel = runs.costLabel;
    result.problems = runs.problems;
    result.alpha = options.alpha;
    result.targets = options.targets;
    for (const auto& row : runs.cells) {
        std::vector<SuiteCell> cells;
        for (const CellRuns& cell : row) cells.push_back(cellOf(cell));
        result.cells.push_back(std::move(cells));
    }
    result.bestCosts = bestCosts(runs);
    // An optimizing planner: one with a best cost in its progress on a problem of the suite.
    std::vector<bool> optimizing(runs.planners.size(), false);
    for (const auto& row : runs.cells)
        for (std::size_t s = 0; s < row.size(); ++s)
            optimizing[s] = optimizing[s] || row[s].costProgress;
    const bool anyOptimizing =
        std::find(optimizing.begin(), optimizing.end(), true) != optimizing.end();
    const double longest = runs.timeLimits.empty()
                               ? 0
                               : *std::max_element(runs.timeLimits.begin(), runs.timeLimits.end());
    if (anyOptimizing && options.anytimePoints > 0 && longest > 0)
        for (std::size_t i = 1; i <= options.anytimePoints; ++i)
            result.anytimeTimes.push_back(longest * static_cast<double>(i) /
                                          static_cast<double>(options.anytimePoints));

    for (std::size_t s = 0; s < runs.planners.size(); ++s) {
        SuitePlanner planner;
        planner.name = runs.planners[s].first;
        planner.label = runs.planners[s].second;
        Par10 par10;
        for (std::size_t p = 0; p < runs.problems.size(); ++p) {
            const CellRuns& cell = runs.cells[p][s];
            par10.add(cell.par10);
            planner.runs += cell.solved + cell.unsolved;
            planner.solved += cell.solved;
            planner.solvedBy.trials += cell.solved + cell.unsolved;
            planner.solvedBy.times.insert(planner.solvedBy.times.end(), cell.solvedTimes.begin(),
                                          cell.solvedTimes.end());
        }
        std::sort(planner.solvedBy.times.begin(), planner.solvedBy.times.end());
        planner.success = wilsonInterval(planner.solved, planner.runs);
        planner.par10 = par10.value();
        if (optimizing[s]) {
            planner.targetsReachedBy = targetsReached(runs, s, result.bestCosts, options.targets);
            if (!result.anytimeTimes.empty())
                planner.anytimeCost = anytimeCost(runs, s, result.bestCosts, result.anytimeTimes);
        }
        result.planners.push_back(std::move(planner));
    }

    std::vector<std::vector<double>> costs, keys;
    for (std::size_t p = 0; p < result.problems.size(); ++p) {
        const auto& cells = result.cells[p];
        if (cells.empty() ||
            std::any_of(cells.begin(), cells.end(), [](const SuiteCell& c) { return c.runs == 0; }))
            continue;
        result.rankedProblems.push_back(p);
        std::vector<double> row;
        for (const SuiteCell& cell : cells) row.push_back(cell.cost);
        result.unsolvedByAll +=
            std::all_of(row.begin(), row.end(), [](double cost) { return std::isinf(cost); });
        costs.push_back(std::move(row));
        keys.push_back(rankKeys(cells));
    }
    result.profile = performanceProfile(costs);
    const std::vector<double> ranks = averageRanks(keys);
    for (std::size_t s = 0; s < ranks.size(); ++s) result.planners[s].averageRank = ranks[s];
    result.friedman = friedmanTest(keys);
    if (result.planners.size() >= 2 && !keys.empty())
        result.criticalDifference =
            nemenyiCriticalDifference(result.planners.size(), keys.size(), options.alpha);
    result.hardestFirst = hardestFirst(result);
    result.pairs = pairsOf(result);
    return result;
}

}  // namespace suite

Suite readSuite(const std::string& name, const std::vector<SuiteSource>& sources,
                const SuiteOptions& options) {
    return suite::suiteOf(name, suite::readSuiteRuns(sources, options), options);
}

std::vector<Suite> readSuites(const Study& study, const std::vector<SuiteMembers>& suites,
                              const SuiteOptions& options) {
    std::vector<std::size_t> rows;
    for (const SuiteMembers& members : suites)
        rows.insert(rows.end(), members.experiments.begin(), members.experiments.end());
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    const suite::SuiteRuns all = suite::readSuiteRuns({{&study, rows}}, options);
    std::vector<Suite> result;
    for (const SuiteMembers& members : suites) {
        std::vector<std::string> problems;
        for (const std::size_t row : members.experiments) {
            const std::string& name = study.experiments().at(row).name;
            if (std::find(problems.begin(), problems.end(), name) == problems.end())
                problems.push_back(name);
        }
        result.push_back(suite::suiteOf(members.name, suite::subsetOf(all, problems), options));
    }
    return result;
}

}  // namespace bench_mpi
