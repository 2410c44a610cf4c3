#pragma once
// What the passes over a suite's runs and progress gather (suite_read.cpp), before the views
// are computed from it (suite_views.cpp).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bench_mpi/statistics.hpp"
#include "bench_mpi/suite.hpp"

namespace bench_mpi::suite {

// One planner's runs on one problem.
struct CellRuns {
    std::uint64_t solved = 0, unsolved = 0, unknown = 0;
    std::vector<double> solvedTimes;  // ascending once read
    std::vector<double> solvedCosts;  // the cost attribute of the solved runs, ascending
    // The runs with a best cost in their progress: each run's improvements (time, best cost so
    // far, strictly decreasing), runs one after another from runStarts[i].
    std::vector<std::pair<double, double>> improvements;
    std::vector<std::size_t> runStarts;
    bool costProgress = false;  // a progress sample of best cost (a value, finite or not)
    Par10 par10;

    std::uint64_t allRuns() const { return solved + unsolved + unknown; }
    std::size_t runsWithCost() const { return runStarts.size(); }
    // The improvements of run i (of those with a cost).
    std::pair<const std::pair<double, double>*, const std::pair<double, double>*> run(
        std::size_t i) const {
        const std::size_t end = i + 1 < runStarts.size() ? runStarts[i + 1] : improvements.size();
        return {improvements.data() + runStarts[i], improvements.data() + end};
    }
};

struct SuiteRuns {
    std::string costLabel;
    std::vector<std::string> problems;
    std::vector<double> timeLimits;                             // per problem, the longest
    std::vector<std::pair<std::string, std::string>> planners;  // name, label
    std::vector<std::vector<CellRuns>> cells;                   // [problem][planner]
};

// The passes over the sources: every planner with runs in their rows.
SuiteRuns readSuiteRuns(const std::vector<SuiteSource>& sources, const SuiteOptions& options);

// These problems (names of runs' problems) of runs, and the planners that ran any of them.
SuiteRuns subsetOf(const SuiteRuns& runs, const std::vector<std::string>& problems);

// The views of the runs.
Suite suiteOf(const std::string& name, const SuiteRuns& runs, const SuiteOptions& options);

// The median of values ascending and `infinite` more values that are +infinity (numpy.median
// of them all); +infinity for no values at all.
double medianWithInfinities(const std::vector<double>& ascending, std::uint64_t infinite);

}  // namespace bench_mpi::suite
