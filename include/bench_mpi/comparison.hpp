#pragma once
// What changed between two studies of the same planners (`bench_mpi compare BASE.db NEW.db`),
// on plain samples: per experiment and planner, success by Fisher's exact test, time and final
// cost by Mann-Whitney U with Vargha-Delaney A12, each family of tests Holm-corrected, and a
// verdict per measure; and over a problem set, two planners' costs per problem paired (Wilcoxon's
// signed-rank test, Holm-corrected). The definitions are in docs/statistics.md ("compare").

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench_mpi/statistics.hpp"

namespace bench_mpi {

// One planner in one experiment of one study.
struct PlannerSample {
    std::uint64_t runs = 0;               // the runs with a `solved` value: the success rate's n
    std::optional<std::uint64_t> solved;  // none: the database has no `solved`
    std::vector<double> times;            // one per run that has a time
    std::vector<double> finalCosts;       // one per run that ended with a finite best cost
};

// The same experiment and planner (matched by name) in the base study and the new one.
struct MatchedPlanner {
    std::string experiment;
    std::string planner;
    PlannerSample base;
    PlannerSample candidate;  // the new study's
};

// Worse: significantly (Holm-adjusted p < 0.05) lower success, or times or costs that are
// significantly larger with at least a small effect (A12 of new against base > 0.56);
// Better likewise the other way. Untested: a side has no values.
enum class Verdict { Unchanged, Better, Worse, Untested };
std::string verdictName(Verdict verdict);  // "", "better", "WORSE", "untested"

struct SuccessChange {
    std::uint64_t baseSolved = 0, baseRuns = 0;
    std::uint64_t candidateSolved = 0, candidateRuns = 0;
    std::optional<Interval> baseInterval, candidateInterval;  // Wilson
    double pValue = 1;                                        // Fisher, two-sided
    double adjustedPValue = 1;                                // Holm
    Verdict verdict = Verdict::Untested;
};

struct ValueChange {
    std::optional<MedianEstimate> base, candidate;
    std::optional<MannWhitneyResult> test;  // none when a side has no values
    double a12 = 0.5;                       // of the new values against the base's
    double adjustedPValue = 1;              // Holm
    Verdict verdict = Verdict::Untested;
};

struct PlannerChange {
    std::string experiment;
    std::string planner;
    std::optional<SuccessChange> success;  // none without `solved` on either side
    ValueChange time;
    std::optional<ValueChange> finalCost;  // none when neither side has a cost
};

// Tests every pair; Holm's correction runs over the planners of one experiment, separately for
// success, time and final cost. In the order of the pairs given.
std::vector<PlannerChange> comparePlanners(const std::vector<MatchedPlanner>& pairs);

// True if any verdict is Worse.
bool anyRegression(const std::vector<PlannerChange>& changes);

// Two planners, or two versions of one, over the same problems: one cost per problem each, in
// the same order (a suite's t(p, s): lower is better, +infinity where unsolved).
struct PairedSamples {
    std::vector<double> base;
    std::vector<double> candidate;
};

// Over the problems: on how many the candidate is better (lower cost), worse, tied (equal, both
// unsolved too); Wilcoxon's signed-rank test of candidate - base (two infinities differ by 0:
// tied), Holm-adjusted over the pairs of the family that have a test; the verdict Worse when the
// adjusted p < 0.05 and the candidate's costs rank higher (R+ > R-), Better the other way,
// Unchanged otherwise or when every problem ties, Untested without problems. Docs:
// docs/statistics.md ("paired").
struct PairedChange {
    std::size_t problems = 0;
    std::uint64_t better = 0, worse = 0, tied = 0;
    std::optional<WilcoxonResult> test;  // none when every problem ties
    double adjustedPValue = 1;           // 1 without a test
    Verdict verdict = Verdict::Untested;
};

// Tests every pair of the family and corrects over them all; in the order given. Throws
// std::invalid_argument for a pair whose sides have different sizes.
std::vector<PairedChange> comparePaired(const std::vector<PairedSamples>& family);

// True if any verdict is Worse.
bool anyRegression(const std::vector<PairedChange>& changes);

}  // namespace bench_mpi
