// bench_mpi summary DB --suite: per suite, the planners over the set (success with its Wilson
// interval, PAR10, average rank, the performance profile at a few tau), Friedman's test and
// Nemenyi's critical difference, every two planners paired, and the hardest problems.

#include <algorithm>
#include <cmath>
#include <numeric>

#include "bench_mpi/suite.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bench_mpi::cli {

namespace {

constexpr std::size_t kHardestShown = 10;
const std::vector<double> kProfileTaus{1, 1.5, 2, 5, 10};

std::string counted(std::size_t count, const std::string& what) {
    return std::to_string(count) + " " + what + (count == 1 ? "" : "s");
}

std::string successText(std::uint64_t solved, std::uint64_t runs) {
    if (runs == 0) return "-";
    return std::to_string(solved) + "/" + std::to_string(runs) + " (" +
           percent(static_cast<double>(solved) / static_cast<double>(runs)) + ")";
}

// The planners, best average rank first.
std::vector<std::size_t> byRank(const Suite& suite) {
    std::vector<std::size_t> order(suite.planners.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const double ra = suite.planners[a].averageRank, rb = suite.planners[b].averageRank;
        return !std::isnan(ra) && (std::isnan(rb) || ra < rb);
    });
    return order;
}

void printPlanners(const Suite& suite, std::ostream& out) {
    TableRows rows{{"planner", "solved", "solved 95%", "PAR10", "mean rank"}};
    for (const double tau : kProfileTaus) rows[0].push_back("rho(" + number(tau) + ")");
    for (const std::size_t s : byRank(suite)) {
        const SuitePlanner& planner = suite.planners[s];
        std::vector<std::string> row{planner.label, successText(planner.solved, planner.runs)};
        row.push_back(planner.success ? "[" + percent(planner.success->low) + ", " +
                                            percent(planner.success->high) + "]"
                                      : "-");
        row.push_back(std::isnan(planner.par10) ? "-" : number(planner.par10));
        row.push_back(std::isnan(planner.averageRank) ? "-" : number(planner.averageRank));
        for (const double tau : kProfileTaus)
            row.push_back(suite.rankedProblems.empty() ? "-"
                                                       : number(suite.profile.fraction(s, tau)));
        rows.push_back(std::move(row));
    }
    printTable(rows, ColumnAlignment::kInnerToRight, out);
}

void printRankTests(const Suite& suite, std::ostream& out) {
    const std::size_t k = suite.planners.size();
    out << "ranks on the " << counted(suite.rankedProblems.size(), "problem")
        << " every planner ran (by success rate, then " << suite.costLabel
        << "; ties share their mean):\n  Friedman ";
    if (suite.friedman)
        out << "chi2 " << number(suite.friedman->statistic) << " (" << k - 1 << " df), p "
            << formatted("%.3g", suite.friedman->pValue);
    else
        out << (k < 3 ? "needs 3 planners or more" : "- (no problem, or all ties on each)");
    out << "; Nemenyi critical difference ";
    if (suite.criticalDifference)
        out << number(*suite.criticalDifference) << " (alpha " << number(suite.alpha) << ")\n"
            << "  mean ranks further apart than the critical difference differ significantly\n";
    else
        out << "-\n";
    out << "  rho(tau): the share of those problems where a planner's cost is within tau x the "
           "best one's\n";
    if (suite.unsolvedByAll > 0)
        out << "  " << counted(suite.unsolvedByAll, "problem")
            << " no planner solved: no rho counts them\n";
}

void printPairs(const Suite& suite, std::ostream& out) {
    if (suite.pairs.empty()) return;
    const auto tested = std::count_if(suite.pairs.begin(), suite.pairs.end(),
                                      [](const SuitePair& pair) { return pair.change.test; });
    out << "paired on the problems both ran (Wilcoxon signed-rank test of new - base "
        << suite.costLabel << ",\nHolm over the "
        << counted(static_cast<std::size_t>(tested), "pair") << " with a difference):\n";
    TableRows rows{{"base", "new", "problems", "new better", "worse", "tied", "p", "Holm p", ""}};
    for (const SuitePair& pair : suite.pairs) {
        const PairedChange& change = pair.change;
        rows.push_back({suite.planners[pair.base].label, suite.planners[pair.candidate].label,
                        std::to_string(change.problems), std::to_string(change.better),
                        std::to_string(change.worse), std::to_string(change.tied),
                        change.test ? formatted("%.3g", change.test->pValue) : "-",
                        formatted("%.3g", change.adjustedPValue), verdictName(change.verdict)});
    }
    printTable(rows, ColumnAlignment::kLeft, out);
}

void printHardest(const Suite& suite, std::ostream& out) {
    const std::size_t shown = std::min(kHardestShown, suite.hardestFirst.size());
    out << "the hardest problems (" << shown << " of " << suite.problems.size()
        << ": lowest success over all planners, then highest best cost):\n";
    TableRows rows{{"problem", "solved", "best " + suite.costLabel, "by"}};
    for (std::size_t i = 0; i < shown; ++i) {
        const std::size_t p = suite.hardestFirst[i];
        std::uint64_t runs = 0, solved = 0;
        double best = kUnsolved;
        for (const SuiteCell& cell : suite.cells[p]) {
            runs += cell.runs;
            solved += cell.solved;
            if (cell.runs > 0) best = std::min(best, cell.cost);
        }
        std::string by;
        for (std::size_t s = 0; s < suite.planners.size() && std::isfinite(best); ++s)
            if (suite.cells[p][s].runs > 0 && suite.cells[p][s].cost == best)
                by += (by.empty() ? "" : ", ") + suite.planners[s].label;
        rows.push_back({suite.problems[p], successText(solved, runs),
                        std::isfinite(best) ? number(best) : "-", by.empty() ? "-" : by});
    }
    printTable(rows, ColumnAlignment::kLeft, out);
}

}  // namespace

void printSuiteSummary(const Suite& suite, std::ostream& out) {
    out << "suite " << suite.name << ": " << counted(suite.problems.size(), "problem") << ", "
        << counted(suite.planners.size(), "planner") << "; a problem's cost: the median "
        << suite.costLabel << " of its runs,\nan unsolved run infinite\n";
    printPlanners(suite, out);
    printRankTests(suite, out);
    printPairs(suite, out);
    printHardest(suite, out);
}

}  // namespace bench_mpi::cli
