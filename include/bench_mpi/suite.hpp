#pragma once
// Over a problem set: which planner is best across two or more problems (experiments), by how
// much, and whether that holds up. A suite is read from one or more studies in a pass over runs
// (Study::solvedRuns) and one over progress, holding numbers per run, never rows; its views are
// plain values: the cost table t(p, s), performance and data profiles, ranks with Friedman's
// test and Nemenyi's critical difference, PAR10, success with its Wilson interval, the problem x
// planner map in a difficulty order, anytime cost over the set, and paired comparisons of every
// two planners. Each is defined in docs/statistics.md ("Over a problem set").

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bench_mpi/comparison.hpp"
#include "bench_mpi/statistics.hpp"
#include "bench_mpi/study.hpp"

namespace bench_mpi {

// The experiments rows of one study that form a suite.
struct SuiteMembers {
    std::string name;                      // the base name ("narrow"), or kAllExperiments
    std::vector<std::size_t> experiments;  // rows of Study::experiments(), of two names or more
};

inline const std::string kAllExperiments = "all experiments";

// A study's suites: each base name that experiments of two or more names share (a problem
// sweep's experiments, a problem set's: Experiment::baseName), in the order of its first row;
// then, when the study holds experiments of two or more names and they are not all one suite
// already, every experiment as kAllExperiments. Empty for a study of one experiment name.
std::vector<SuiteMembers> suitesOf(const Study& study);

// Where a suite's runs come from: rows of one study. A suite of several sources (databases)
// matches problems by experiment name and planners by name; runs of the same problem and
// planner in two sources are pooled, as `merge` would pool them.
struct SuiteSource {
    const Study* study = nullptr;
    std::vector<std::size_t> experiments;  // rows of study->experiments()
};

struct SuiteOptions {
    // The run attribute whose median over a problem's runs, an unsolved run counted as
    // infinite, is the cost t(p, s) (lower is better); empty: the time (Study::timeAttribute()).
    std::string costColumn;
    // The data profile of optimizing planners: these factors of each problem's best cost.
    std::vector<double> targets{2, 1.5, 1.2, 1.1, 1.05};
    // Anytime cost: evaluated at i / anytimePoints of the longest time limit, i = 1 ..
    // anytimePoints.
    std::size_t anytimePoints = 50;
    double alpha = 0.05;  // the level of Nemenyi's critical difference
};

// The progress column of an optimizing planner's best cost so far (OMPL's "best cost").
inline const std::string kBestCostColumn = "best_cost";

constexpr double kUnsolved = std::numeric_limits<double>::infinity();

// One planner on one problem: all runs of that experiment name and planner name.
struct SuiteCell {
    std::uint64_t runs = 0;    // with a solved value (solved + unsolved); 0: it did not run it
    std::uint64_t solved = 0;  // solved = 1
    double cost = kUnsolved;   // t(p, s): the median cost, unsolved runs infinite
    double medianSolvedTime = std::numeric_limits<double>::quiet_NaN();  // of the solved runs
    double successRate() const {
        return runs == 0 ? std::numeric_limits<double>::quiet_NaN()
                         : static_cast<double>(solved) / static_cast<double>(runs);
    }
};

// One planner over the suite.
struct SuitePlanner {
    std::string name;                    // plannerConfigs.name: "geometric_RRTConnect"
    std::string label;                   // without geometric_ / control_: "RRTConnect"
    std::uint64_t runs = 0, solved = 0;  // over every problem it ran, runs with a solved value
    std::optional<Interval> success;     // Wilson, of solved / runs
    double par10 = std::numeric_limits<double>::quiet_NaN();        // runs with a time (Par10)
    double averageRank = std::numeric_limits<double>::quiet_NaN();  // over rankedProblems
    RuntimeEcdf solvedBy;  // of its (problem, run) pairs, solved by time t
    // An optimizing planner's (one with best-cost progress): of its (problem, run, target)
    // triples, the time its best cost so far first reached target x the problem's best cost.
    std::optional<RuntimeEcdf> targetsReachedBy;
    // An optimizing planner's anytime cost at Suite::anytimeTimes: the median over the problems
    // it ran of (the median over its runs of the best cost so far) / the problem's best cost,
    // no cost yet counted as infinite. Empty for the others.
    std::vector<double> anytimeCost;
};

// Planner `candidate` against planner `base` on the problems both ran.
struct SuitePair {
    std::size_t base = 0;
    std::size_t candidate = 0;
    PairedChange change;
};

struct Suite {
    std::string name;
    std::string costLabel;              // the cost's attribute label: "time", "best cost"
    std::vector<std::string> problems;  // experiment names, in order of first row
    std::vector<SuitePlanner> planners;
    std::vector<std::vector<SuiteCell>> cells;  // [problem][planner]
    // The problems every planner ran (all of them, but in a running or partial study): the
    // profile, the ranks, Friedman and the critical difference are over these.
    std::vector<std::size_t> rankedProblems;
    std::size_t unsolvedByAll = 0;  // ranked problems that no planner solved (r = infinity)
    // rankedProblems' costs: solver s is planners[s].
    PerformanceProfile profile;
    // On each ranked problem the planners are ranked by success rate (higher first), then by
    // cost (lower first), ties sharing their mean rank.
    std::optional<FriedmanResult> friedman;    // none for fewer than 3 planners
    std::optional<double> criticalDifference;  // Nemenyi at alpha; none for a single planner
    double alpha = 0.05;
    // Every problem, hardest first: the lowest success rate over all planners' runs pooled,
    // then the highest best cost (min over planners of t(p, s)), then in problems' order.
    std::vector<std::size_t> hardestFirst;
    std::vector<double> targets;       // of targetsReachedBy
    std::vector<double> bestCosts;     // per problem, the best cost any run reached (inf: none)
    std::vector<double> anytimeTimes;  // of anytimeCost; empty without optimizing planners
    // Every two planners i < j (base i, candidate j) that ran a problem in common, on the
    // problems both ran: Wilcoxon on their costs, Holm-corrected over the pairs tested.
    std::vector<SuitePair> pairs;
};

// Reads and computes the suite. Throws StudyError when the cost column is not a numeric run
// attribute of every source's runs or has a negative value, or a source has no time attribute.
Suite readSuite(const std::string& name, const std::vector<SuiteSource>& sources,
                const SuiteOptions& options = {});

// Several suites of one study (suitesOf's, say) in one pass over its runs and progress.
std::vector<Suite> readSuites(const Study& study, const std::vector<SuiteMembers>& suites,
                              const SuiteOptions& options = {});

}  // namespace bench_mpi
