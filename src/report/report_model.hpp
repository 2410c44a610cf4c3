#pragma once
// The report's data as plain values: what each section of the page draws, aggregated from the
// studies. Each section's numbers come from one function here, tested in tests/unit/report;
// report_json.cpp writes them under the keys docs/report-data.md defines, and page.js draws
// them. docs/report.md says how a plot is added.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "bench_mpi/comparison.hpp"
#include "bench_mpi/statistics.hpp"
#include "bench_mpi/study.hpp"
#include "bench_mpi/suite.hpp"

namespace bench_mpi::report {

// How much of a curve or a list one plot gets, whatever the number of runs.
struct Detail {
    std::size_t curvePoints = 200;  // ECDF and Kaplan-Meier steps
    std::size_t outliers = 100;
    std::size_t progressBins = 100;
    std::size_t progressSamples = 1000;  // individual samples shown per planner
    std::size_t profilePoints = 1000;    // a performance profile's steps
    // The run and progress attributes shown (their columns); empty: all of them.
    std::vector<std::string> attributes;
};

// A study of many experiments cannot show each at full detail in a page of a few MB: the groups
// of one experiment share kFullDetailCells (group, planner) pairs' worth of curve points,
// outliers and progress samples, and beyond that show only kKeyAttributes (with the time
// column). A base name's group (several experiments) always gets Detail{}.
inline constexpr std::size_t kFullDetailCells = 64;
inline const std::vector<std::string> kKeyAttributes{"solved", "best_cost"};
// The detail of each group of one experiment, when they have `cells` (group, planner) pairs.
Detail experimentDetail(std::size_t cells, const std::string& timeColumn);

// Indices 0..size-1, or `count` of them evenly spread, the first and the last included.
std::vector<std::size_t> spreadIndices(std::size_t size, std::size_t count);

// "OMPL 1.10.2" after "OMPL 1.9.0": runs of digits compare as numbers.
bool naturalLess(const std::string& a, const std::string& b);

// ---- one attribute over some runs ----

struct BoxNumbers {
    double low = 0, q1 = 0, median = 0, q3 = 0, high = 0;  // whiskers at 1.5 IQR
};

// A numeric attribute: box plot, mean with its interval, outliers, ECDF.
struct NumberSummary {
    std::uint64_t runs = 0;  // the runs it is of
    std::uint64_t present = 0;
    std::uint64_t missing = 0;
    std::optional<BoxNumbers> box;  // none without values
    std::optional<MeanEstimate> mean;
    std::vector<double> outliers;  // at most Detail::outliers, evenly spread, extremes included
    std::uint64_t outlierCount = 0;
    // The ECDF at at most Detail::curvePoints values: x[i] with the fraction p[i] of values <= it.
    std::vector<double> ecdfX, ecdfP;
};
NumberSummary numberSummary(std::uint64_t runs, const Distribution& distribution,
                            const Detail& detail);

// A boolean or enum attribute: how many runs had each value.
struct CountSummary {
    std::uint64_t runs = 0;
    std::uint64_t present = 0;
    std::uint64_t missing = 0;
    std::vector<std::pair<std::string, std::uint64_t>> counts;  // label, runs; ascending value
};
CountSummary countSummary(std::uint64_t runs, const Distribution& distribution);

using Summary = std::variant<NumberSummary, CountSummary>;
Summary summaryOf(const Attribute& attribute, std::uint64_t runs, const Distribution& distribution,
                  const Detail& detail);

// ---- time to solve ----

// 1 - S(t) of Kaplan-Meier, "the probability of having solved by t", with Greenwood's 95% band,
// at at most Detail::curvePoints steps; from (0, 0), and on to the last run's end.
struct SolvedCurve {
    std::vector<double> t, p, low, high;
};
SolvedCurve solvedCurve(std::vector<SurvivalObservation> runs, const Detail& detail);

// ---- progress ----

// One planner's progress samples over some runs, and the runs with a value in each second.
struct ProgressSamples {
    std::vector<std::pair<float, float>> samples;  // (time, value), in the order they came
    std::vector<std::uint64_t> runsPerSecond;      // runs with a value in [s, s + 1)
};

// Bins centred on multiples of `width`: the mean of each bin's values with its Student-t
// interval (the mean alone for one value), at most Detail::progressSamples samples, runs per
// second.
struct ProgressCurve {
    std::vector<double> t, mean, low, high, n;  // n: the bin's values
    std::vector<double> sampleT, sampleV;
    std::vector<double> countT, count;
};
// The bins' width: the sampling interval, but at most Detail::progressBins + 1 bins up to `end`.
double progressBinWidth(double end, double samplingInterval, const Detail& detail);
ProgressCurve progressCurve(const ProgressSamples& samples, double end, double width,
                            const Detail& detail);

// ---- a study, passed over once ----

// One study's runs aggregated once for every group: a pass over runs for every attribute but
// text ones, one for each run's time and solved, one by node (with a node table), one over
// progress (its samples binned per experiments row and planner as they stream by).
class StudyRuns {
  public:
    explicit StudyRuns(const Study& study);

    const Study& study() const { return study_; }
    // The run attributes summarized, in the runs table's order; indices into them below.
    const std::vector<Attribute>& attributes() const { return attributes_; }
    std::optional<std::size_t> attributeIndex(const std::string& column) const;
    const std::string& timeColumn() const { return timeColumn_; }  // "" without one
    std::uint64_t runs() const { return runs_; }

    const RunGroup* runGroup(std::size_t row, std::size_t planner) const;
    std::uint64_t runsOf(std::size_t planner, const std::vector<std::size_t>& rows) const;
    // An attribute pooled over rows for one planner (computed once per rows and planner).
    const Distribution& distributionOf(const std::vector<std::size_t>& rows, std::size_t planner,
                                       std::size_t attribute) const;
    std::vector<SurvivalObservation> timesOf(const std::vector<std::size_t>& rows,
                                             std::size_t planner) const;
    const std::vector<NodeDistribution>& nodeTimes() const { return nodeTimes_; }

    struct Progress {
        Attribute attribute;
        std::map<std::pair<std::size_t, std::size_t>, ProgressSamples> samples;  // row, planner
        double samplingInterval = 0;  // the median time between a run's samples
    };
    const std::vector<Progress>& progress() const { return progress_; }

  private:
    void readProgress();

    const Study& study_;
    std::vector<Attribute> attributes_;
    std::string timeColumn_;
    std::uint64_t runs_ = 0;
    std::map<std::pair<std::size_t, std::size_t>, RunGroup> runGroups_;
    std::map<std::pair<std::size_t, std::size_t>, std::vector<RunTime>> runTimes_;
    std::vector<NodeDistribution> nodeTimes_;
    std::vector<Progress> progress_;
    mutable std::map<std::tuple<std::vector<std::size_t>, std::size_t, std::size_t>, Distribution>
        pooled_;
};

// ---- the groups: one choice of experiment and version on the page ----

// The experiments rows of one name and version label, or of a problem sweep's base name
// ("narrow" of "narrow_world=a.obj", when it has two rows or more): a row can be in two.
struct Group {
    std::string experiment;
    std::string version;
    std::vector<std::size_t> rows;      // indices into Study::experiments()
    std::vector<std::size_t> planners;  // indices into Study::planners() with runs here
};
// In order of their first row, a base name's group before its rows' own; groups without runs
// (an experiment announced, nothing stored yet) left out.
std::vector<Group> groupsOf(const StudyRuns& runs,
                            const std::function<std::string(const Experiment&)>& versionLabel);

// ---- each section of a group; a vector of per-planner values is in Group::planners order ----

// Overall performance: per attribute, each planner's summary over the rows, and with two rows
// or more each row's own.
struct AttributeSection {
    Attribute attribute;
    std::string simplified;  // "simplified_<column>" when the runs have it, else ""
    std::vector<Summary> aggregate;
    struct Row {
        std::string label;  // "param=value, ..." or "#id"
        std::vector<Summary> planners;
    };
    std::vector<Row> separate;
};
std::vector<AttributeSection> attributeSections(const StudyRuns& runs, const Group& group,
                                                const Detail& detail);

// Success and median time.
struct SuccessRow {
    std::uint64_t runs = 0;
    std::uint64_t solved = 0;
    std::optional<Interval> successInterval;  // Wilson
    std::optional<MedianEstimate> medianTime;
    std::vector<std::pair<std::string, std::uint64_t>> endings;  // in Study::endings() order
    std::optional<double> finalCost;                             // median best_cost
    std::optional<std::uint64_t> refusedPaths;  // refusedPaths(); none without correct_solution
};
std::vector<SuccessRow> successRows(const StudyRuns& runs, const Group& group);

// The runs of a planner over rows whose path OMPL's check of every state and motion refused
// (correct_solution = 0: for collision_checker = vamp, FCL on the meshes); none when the runs
// have no correct_solution column, which is not the same as none refused.
std::optional<std::uint64_t> refusedPaths(const StudyRuns& runs,
                                          const std::vector<std::size_t>& rows,
                                          std::size_t planner);

// Time to solve.
std::vector<SolvedCurve> solvedCurves(const StudyRuns& runs, const Group& group,
                                      const Detail& detail);

// Pairwise tests: every pair of the group's planners (a before b), as comparison's
// comparePlanners tests a candidate (a) against a base (b), Holm's correction over the group's
// pairs.
struct PairTest {
    std::size_t a = 0, b = 0;  // indices into Group::planners
    PlannerChange change;
};
std::vector<PairTest> pairTests(const StudyRuns& runs, const Group& group);

// Progress: per numeric progress attribute with samples in the group, each planner's curve.
struct ProgressSection {
    Attribute attribute;
    std::vector<ProgressCurve> planners;
};
std::vector<ProgressSection> progressSections(const StudyRuns& runs, const Group& group,
                                              const Detail& detail);

// Sweeps: Study::sweeps of the group's rows, each point's success and per attribute shown (as
// attributeSections) its median with its interval and how many values it is of.
struct SweepPointStats {
    double x = 0;
    std::uint64_t runs = 0;
    std::uint64_t solved = 0, withSolved = 0;  // of the runs with a `solved` value
    std::optional<Interval> successInterval;
    struct Median {
        MedianEstimate estimate;
        std::uint64_t values = 0;
    };
    std::vector<std::optional<Median>> medians;  // none: not numeric, or no values
};
struct SweepSection {
    SweepSource source = SweepSource::ExperimentParameter;
    std::string key, label;
    std::vector<std::string> pooledOver;
    struct Line {
        std::string name;
        std::vector<SweepPointStats> points;  // by value, ascending
    };
    std::vector<Line> lines;
};
std::vector<SweepSection> sweepSections(const StudyRuns& runs, const Group& group,
                                        const Detail& detail);

// Time by node: per node of bench_nodes with runs of the group, each planner's time summary.
struct NodeSection {
    std::string node;  // its hostname, with " #id" when two nodes share it
    std::vector<NumberSummary> planners;
};
std::vector<NodeSection> nodeSections(const StudyRuns& runs, const Group& group,
                                      const Detail& detail);

struct GroupModel {
    Group group;
    // Less than Detail{}: what it shows (experimentDetail), and how many groups share it.
    std::optional<Detail> reduced;
    std::size_t sharedBy = 0;
    std::vector<std::string> planners;  // display names
    std::string timeColumn;
    std::vector<AttributeSection> attributes;
    std::vector<SuccessRow> success;
    std::vector<SolvedCurve> survival;
    std::vector<PairTest> comparisons;
    std::vector<ProgressSection> progress;
    std::vector<SweepSection> sweeps;
    std::vector<NodeSection> nodes;
};
GroupModel groupModel(const StudyRuns& runs, const Group& group, const Detail& detail);

// ---- the Suite section: each problem set of a study, as the suite module reads it ----

// Fractions at steps, as a plot draws them: y[i] holds from x[i] on.
struct FractionCurve {
    std::vector<double> x, y;
};
// rho_s(tau) at each of the planner's finite ratios, at most `points` of them (evenly spread,
// the first and the last kept); from (1, rho_s(1)) when it has any.
FractionCurve profileCurve(const PerformanceProfile& profile, std::size_t solver,
                           std::size_t points);
// A runtime ECDF's fraction solved by each of its times, at most `points` of them.
FractionCurve ecdfCurve(const RuntimeEcdf& ecdf, std::size_t points);

// The cliques of a critical-difference diagram: the average ranks ascending, each maximal run
// [first, last] of two or more (indices into them) whose ranks differ by less than `cd`.
std::vector<std::pair<std::size_t, std::size_t>> rankCliques(const std::vector<double>& ascending,
                                                             double cd);

// The values of tau at which the Suite table gives each planner's rho_s(tau).
inline const std::vector<double> kProfileTaus{1, 2, 5, 10};

struct SuitePlannerModel {
    std::string name;  // its label: "RRTConnect"
    std::uint64_t runs = 0, solved = 0;
    std::optional<Interval> success;  // Wilson
    // Over its problems, as SuccessRow's; reportModel counts it from the study's runs.
    std::optional<std::uint64_t> refusedPaths;
    double par10 = 0;                   // NaN without runs
    double averageRank = 0;             // NaN: no ranked problems
    std::vector<double> profileAtTaus;  // rho_s at kProfileTaus
    FractionCurve profile;
    std::uint64_t trials = 0;  // of solvedBy: its (problem, run) pairs
    FractionCurve solvedBy;
    std::uint64_t targetTrials = 0;  // of targetsReachedBy: (problem, run, target) triples
    std::optional<FractionCurve> targetsReachedBy;  // optimizing planners only
    std::vector<double> anytimeCost;                // at SuiteModel::anytimeTimes; or empty
};

struct SuiteModel {
    std::string name;     // the suite's, with " (FILE)" when there are several databases
    std::string version;  // the version label of its first experiment: where a problem opens
    std::string costLabel;
    std::vector<std::string> problems;
    std::size_t rankedProblems = 0;
    std::size_t unsolvedByAll = 0;
    std::vector<SuitePlannerModel> planners;
    std::optional<FriedmanResult> friedman;
    std::optional<double> criticalDifference;
    double alpha = 0.05;
    std::vector<std::size_t> rankOrder;  // planners by average rank, best first
    std::vector<std::pair<std::size_t, std::size_t>> cliques;  // ranges of rankOrder
    std::vector<std::size_t> hardestFirst;
    std::vector<std::vector<SuiteCell>> cells;  // [problem][planner]
    std::vector<double> targets;
    std::vector<double> anytimeTimes;
    std::vector<SuitePair> pairs;
};
SuiteModel suiteModel(const Suite& suite, const Detail& detail);

// ---- the page ----

struct DatabaseModel {
    std::string file;
    std::uint64_t runs = 0;
    std::string state;  // bench_job's state: running, stopped, complete; "" without
};

// The setup tables: every experiment, planner configuration and node of each database, and
// the first runs of each that did not end normally.
struct SetupModel {
    struct ExperimentRow {
        std::size_t database = 0;
        Experiment experiment;
        std::string parameters;  // "label=value, ..."
    };
    struct PlannerRow {
        std::size_t database = 0;
        std::string name, settings;
    };
    struct NodeRow {
        std::size_t database = 0;
        Node node;
    };
    struct AbnormalRow {
        std::size_t database = 0;
        std::string experiment, planner;
        AbnormalRun run;
    };
    std::vector<ExperimentRow> experiments;
    std::vector<PlannerRow> planners;
    std::vector<NodeRow> nodes;
    std::vector<std::uint64_t> abnormalTotals;  // per database
    std::vector<AbnormalRow> abnormal;          // at most kAbnormalRunsShown per database
};
inline constexpr std::size_t kAbnormalRunsShown = 20;
SetupModel setupModel(const std::vector<Study>& studies);

struct ReportModel {
    std::string created;
    std::vector<DatabaseModel> databases;
    std::vector<std::string> versions;  // natural order
    std::vector<GroupModel> groups;     // the first database's, then the next one's, ...
    std::vector<SuiteModel> suites;     // each database's suites (suitesOf), in that order
    SetupModel setup;
};
// The version label names its database too when several databases have that version.
ReportModel reportModel(const std::vector<Study>& studies, const std::string& created);

}  // namespace bench_mpi::report
