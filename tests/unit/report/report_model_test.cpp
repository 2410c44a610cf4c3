// The report's model without a browser: each section's numbers from a database written by
// report_databases.cpp, against values worked out by hand from how the database was made.

#include "report_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "report_databases.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

using report::Detail;
using report::Group;
using report::StudyRuns;

const report::NumberSummary& numbers(const report::Summary& summary) {
    return std::get<report::NumberSummary>(summary);
}

TEST(ReportSummaries, SpreadIndicesKeepTheEnds) {
    EXPECT_EQ(report::spreadIndices(10, 4), (std::vector<std::size_t>{0, 3, 6, 9}));
    EXPECT_EQ(report::spreadIndices(3, 5), (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(report::spreadIndices(5, 1), std::vector<std::size_t>{4});
    EXPECT_TRUE(report::spreadIndices(5, 0).empty());
}

TEST(ReportSummaries, VersionsInNaturalOrder) {
    EXPECT_TRUE(report::naturalLess("OMPL 1.9.0", "OMPL 1.10.2"));
    EXPECT_FALSE(report::naturalLess("OMPL 1.10.2", "OMPL 1.9.0"));
    EXPECT_TRUE(report::naturalLess("v2", "v10"));
    EXPECT_TRUE(report::naturalLess("a", "a1"));
    EXPECT_FALSE(report::naturalLess("a", "a"));
}

TEST(ReportSummaries, NumberSummaryHasTheBoxTheMeanAndABoundedEcdf) {
    Distribution distribution;
    distribution.values = {1, 2, 3, 4, 5, 6, 7, 8, 9, 100};
    distribution.missing = 2;
    Detail detail;
    detail.curvePoints = 4;
    detail.outliers = 5;
    const report::NumberSummary summary = report::numberSummary(12, distribution, detail);
    EXPECT_EQ(summary.runs, 12u);
    EXPECT_EQ(summary.present, 10u);
    EXPECT_EQ(summary.missing, 2u);
    // numpy.quantile: q1 at position 2.25, q3 at 6.75; the fence 7.75 + 1.5 * 4.5 = 14.5.
    ASSERT_TRUE(summary.box);
    EXPECT_DOUBLE_EQ(summary.box->q1, 3.25);
    EXPECT_DOUBLE_EQ(summary.box->median, 5.5);
    EXPECT_DOUBLE_EQ(summary.box->q3, 7.75);
    EXPECT_DOUBLE_EQ(summary.box->low, 1);
    EXPECT_DOUBLE_EQ(summary.box->high, 9);
    EXPECT_EQ(summary.outliers, std::vector<double>{100});
    EXPECT_EQ(summary.outlierCount, 1u);
    ASSERT_TRUE(summary.mean);
    EXPECT_DOUBLE_EQ(summary.mean->mean, 14.5);
    EXPECT_EQ(summary.ecdfX, (std::vector<double>{1, 4, 7, 100}));
    EXPECT_EQ(summary.ecdfP, (std::vector<double>{0.1, 0.4, 0.7, 1.0}));
}

TEST(ReportSummaries, OutliersAreSpreadWithTheExtremes) {
    Distribution distribution;
    for (int i = 0; i < 20; ++i) distribution.values.push_back(1);
    for (int i = 1; i <= 9; ++i) distribution.values.push_back(100 * i);
    Detail detail;
    detail.outliers = 3;
    const report::NumberSummary summary = report::numberSummary(29, distribution, detail);
    // The quartiles 1 and 200: beyond 498.5, five outliers.
    EXPECT_EQ(summary.outlierCount, 5u);
    EXPECT_EQ(summary.outliers, (std::vector<double>{500, 700, 900}));
}

TEST(ReportSummaries, NoValuesNoBoxNoMean) {
    Distribution distribution;
    distribution.missing = 3;
    const report::NumberSummary summary = report::numberSummary(3, distribution, Detail{});
    EXPECT_FALSE(summary.box);
    EXPECT_FALSE(summary.mean);
    EXPECT_TRUE(summary.ecdfX.empty());
    EXPECT_EQ(summary.missing, 3u);
}

TEST(ReportSummaries, CountSummaryCountsEachLabel) {
    Distribution distribution;
    distribution.counts = {{0, "false", 2}, {1, "true", 5}};
    distribution.missing = 1;
    const report::CountSummary summary = report::countSummary(8, distribution);
    EXPECT_EQ(summary.present, 7u);
    EXPECT_EQ(summary.missing, 1u);
    using Counts = std::vector<std::pair<std::string, std::uint64_t>>;
    EXPECT_EQ(summary.counts, (Counts{{"false", 2}, {"true", 5}}));
}

TEST(ReportSummaries, SolvedCurveStartsAtZeroAndGoesOnToTheLastRun) {
    // Kaplan-Meier: at t = 1, 4 at risk, 1 solves: S = 3/4; at t = 2, 3 at risk: S = 1/2.
    const report::SolvedCurve curve =
        report::solvedCurve({{1, true}, {3, false}, {2, true}, {3, false}}, Detail{});
    EXPECT_EQ(curve.t, (std::vector<double>{0, 1, 2, 3}));
    EXPECT_EQ(curve.p, (std::vector<double>{0, 0.25, 0.5, 0.5}));
    // Greenwood at t = 1: S^2 / (4 * 3); the band is clipped at 0.
    const double halfWidth = 1.959963984540054 * std::sqrt(0.5625 / 12);
    EXPECT_EQ(curve.low[1], 0);
    EXPECT_DOUBLE_EQ(curve.high[1], 0.25 + halfWidth);
    EXPECT_EQ(curve.low.back(), curve.low[2]);
}

TEST(ReportSummaries, ProgressBinsAreTheSamplingIntervalButBounded) {
    Detail detail;
    detail.progressBins = 100;
    EXPECT_DOUBLE_EQ(report::progressBinWidth(10, 0.01, detail), 0.1);
    EXPECT_DOUBLE_EQ(report::progressBinWidth(10, 0.5, detail), 0.5);
    EXPECT_DOUBLE_EQ(report::progressBinWidth(0, 0.5, detail), 1);
}

TEST(ReportSummaries, ProgressCurveIsEachBinsMean) {
    report::ProgressSamples samples;
    samples.samples = {{0.1f, 5}, {0.2f, 4}, {0.1f, 7}, {0.2f, 6}};
    samples.runsPerSecond = {2};
    Detail detail;
    detail.progressSamples = 2;
    const report::ProgressCurve curve = report::progressCurve(samples, 0.2, 0.1, detail);
    ASSERT_EQ(curve.t.size(), 2u);  // the first bin, around 0, has no sample
    EXPECT_DOUBLE_EQ(curve.t[0], 0.1);
    EXPECT_DOUBLE_EQ(curve.t[1], 0.2);
    EXPECT_EQ(curve.mean, (std::vector<double>{6, 5}));
    EXPECT_EQ(curve.n, (std::vector<double>{2, 2}));
    EXPECT_LT(curve.low[0], 6);
    EXPECT_GT(curve.high[0], 6);
    EXPECT_EQ(curve.sampleV, (std::vector<double>{5, 6}));  // the first and the last
    EXPECT_EQ(curve.countT, std::vector<double>{0});
    EXPECT_EQ(curve.count, std::vector<double>{2});
}

class ReportModelOfRichStudy : public ::testing::Test {
  protected:
    ReportModelOfRichStudy()
        : study_(Study::open(test::writeRichStudy(scratch_.path() / "rich.db"))), runs_(study_) {}

    // The group of that experiment name (or base name).
    Group group(const std::string& experiment) const {
        for (const Group& g :
             report::groupsOf(runs_, [](const Experiment& e) { return e.version; }))
            if (g.experiment == experiment) return g;
        ADD_FAILURE() << "no group " << experiment;
        return {};
    }

    test::ScratchDir scratch_;
    Study study_;
    StudyRuns runs_;
};

TEST_F(ReportModelOfRichStudy, GroupsABaseNameBeforeItsExperiments) {
    std::vector<std::string> names;
    for (const Group& g : report::groupsOf(runs_, [](const Experiment& e) { return e.version; }))
        names.push_back(g.experiment);
    // "announced" has no runs.
    EXPECT_EQ(names, (std::vector<std::string>{"maze", "maze_passage=1", "maze_passage=2",
                                               "maze_passage=4"}));
    EXPECT_EQ(group("maze").rows, (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(group("maze_passage=2").rows, std::vector<std::size_t>{1});
    EXPECT_EQ(group("maze").planners, (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(ReportModel, ABaseNameOfOneExperimentIsNoGroup) {
    const test::ScratchDir scratch;
    const Study study = Study::open(test::writeDatabase(
        scratch.path() / "lone.db",
        test::omplTables("passage REAL", "time REAL") +
            "INSERT INTO experiments (name, version, passage) VALUES ('lone_passage=2', 'v', 2);"
            "INSERT INTO plannerConfigs (name) VALUES ('geometric_RRT');"
            "INSERT INTO runs (experimentid, plannerid, time) VALUES (1, 1, 0.5);"));
    const StudyRuns runs(study);
    const auto groups = report::groupsOf(runs, [](const Experiment& e) { return e.version; });
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].experiment, "lone_passage=2");
}

TEST_F(ReportModelOfRichStudy, AttributesPoolTheRowsAndShowThemSeparate) {
    const auto sections = report::attributeSections(runs_, group("maze"), Detail{});
    std::vector<std::string> columns;
    for (const auto& section : sections) columns.push_back(section.attribute.column);
    // Every attribute but the text one.
    EXPECT_EQ(columns,
              (std::vector<std::string>{"solved", "time", "status", "termination", "best_cost",
                                        "solution_length", "simplified_solution_length",
                                        "correct_solution", "graph_states", "node_id"}));
    const auto& time = sections[1];
    EXPECT_EQ(time.simplified, "");
    EXPECT_EQ(sections[5].simplified, "simplified_solution_length");
    ASSERT_EQ(time.aggregate.size(), 4u);
    // RRT range=4 has one run without a time (k = 3) in each of the three experiments.
    EXPECT_EQ(numbers(time.aggregate[1]).runs, 24u);
    EXPECT_EQ(numbers(time.aggregate[1]).missing, 3u);
    ASSERT_EQ(time.separate.size(), 3u);
    EXPECT_EQ(time.separate[2].label, "passage=4.0, world=a.obj");
    // RRT range=2 at passage 1: 0.05 + 0.01 k + 0.02, the last one 3 s.
    const auto& first = numbers(time.separate[0].planners[0]);
    EXPECT_EQ(first.present, 8u);
    EXPECT_DOUBLE_EQ(first.box->low, 0.07);
    EXPECT_EQ(first.outliers, std::vector<double>{3});
    const auto& solved = std::get<report::CountSummary>(sections[0].aggregate[0]);
    using Counts = std::vector<std::pair<std::string, std::uint64_t>>;
    EXPECT_EQ(solved.counts, (Counts{{"false", 6}, {"true", 18}}));  // k = 3 and 7 unsolved
    const auto& status = std::get<report::CountSummary>(sections[2].aggregate[0]);
    EXPECT_EQ(status.counts, (Counts{{"Timeout", 6}, {"Exact solution", 18}}));
}

TEST_F(ReportModelOfRichStudy, SuccessRowsCountSolvedRunsAndEndings) {
    const auto rows = report::successRows(runs_, group("maze_passage=1"));
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[0].runs, 8u);
    EXPECT_EQ(rows[0].solved, 6u);
    ASSERT_TRUE(rows[0].successInterval);
    EXPECT_NEAR(rows[0].successInterval->low, 0.409, 1e-3);  // Wilson of 6/8
    using Counts = std::vector<std::pair<std::string, std::uint64_t>>;
    EXPECT_EQ(rows[0].endings, (Counts{{"completed", 8}}));
    EXPECT_EQ(rows[3].endings, (Counts{{"completed", 7}, {"hard timeout", 1}}));
    // RRT range=2: times 0.07 + 0.01 k, k = 0..6, and 3: the median of the middle two.
    ASSERT_TRUE(rows[0].medianTime);
    EXPECT_DOUBLE_EQ(rows[0].medianTime->median, (0.10 + 0.11) / 2);
    // Best cost 10 / (1 + k) + 1 of the solved runs (k = 0, 1, 2, 4, 5, 6): median of 10/3 + 1
    // and 10/5 + 1.
    ASSERT_TRUE(rows[0].finalCost);
    EXPECT_DOUBLE_EQ(*rows[0].finalCost, (10.0 / 3 + 1 + 10.0 / 5 + 1) / 2);
}

// correct_solution 0 counted per planner, over the rows; unknown (no column) is not none.
TEST_F(ReportModelOfRichStudy, SuccessRowsCountThePathsTheCheckRefused) {
    const auto one = report::successRows(runs_, group("maze_passage=1"));
    ASSERT_EQ(one.size(), 4u);
    // RRT range=4's first run refused; the others' solved runs accepted, unsolved ones NULL.
    EXPECT_EQ(one[0].refusedPaths, std::optional<std::uint64_t>(0));
    EXPECT_EQ(one[1].refusedPaths, std::optional<std::uint64_t>(1));
    EXPECT_EQ(one[1].solved, 6u);  // success is still `solved`, refused paths included
    const auto pooled = report::successRows(runs_, group("maze"));
    EXPECT_EQ(pooled[1].refusedPaths, std::optional<std::uint64_t>(3));
    EXPECT_EQ(pooled[3].refusedPaths, std::optional<std::uint64_t>(0));

    const Study plain = Study::open(test::writePlainStudy(scratch_.path() / "plain.db", "v"));
    const StudyRuns plainRuns(plain);
    const auto groups = report::groupsOf(plainRuns, [](const Experiment& e) { return e.version; });
    ASSERT_EQ(groups.size(), 1u);
    for (const report::SuccessRow& row : report::successRows(plainRuns, groups[0]))
        EXPECT_FALSE(row.refusedPaths);
}

TEST_F(ReportModelOfRichStudy, PairTestsAreComparisonsWithHolmOverTheGroup) {
    const Group g = group("maze_passage=1");
    const auto pairs = report::pairTests(runs_, g);
    ASSERT_EQ(pairs.size(), 6u);
    EXPECT_EQ(pairs[0].a, 0u);
    EXPECT_EQ(pairs[0].b, 1u);
    EXPECT_EQ(pairs[5].a, 2u);
    EXPECT_EQ(pairs[5].b, 3u);
    std::vector<double> pValues;
    for (const auto& pair : pairs) {
        ASSERT_TRUE(pair.change.time.test);
        pValues.push_back(pair.change.time.test->pValue);
    }
    const std::vector<double> holm = holmAdjusted(pValues);
    for (std::size_t k = 0; k < pairs.size(); ++k)
        EXPECT_DOUBLE_EQ(pairs[k].change.time.adjustedPValue, holm[k]);
    // A12 of a against b: RRT range=2 is faster than PRM but for its one 3 s run.
    const auto& time = runs_.distributionOf(g.rows, 0, *runs_.attributeIndex("time")).values;
    const auto& prm = runs_.distributionOf(g.rows, 3, *runs_.attributeIndex("time")).values;
    EXPECT_DOUBLE_EQ(pairs[2].change.time.a12, varghaDelaneyA12(time, prm));
    EXPECT_LT(pairs[2].change.time.a12, 0.5);
    ASSERT_TRUE(pairs[2].change.success);
    EXPECT_EQ(pairs[2].change.success->candidateSolved, 6u);  // a is the candidate
}

TEST_F(ReportModelOfRichStudy, ProgressIsBinnedAtTheSamplingInterval) {
    const auto sections = report::progressSections(runs_, group("maze_passage=1"), Detail{});
    ASSERT_EQ(sections.size(), 2u);
    EXPECT_EQ(sections[0].attribute.column, "best_cost");
    EXPECT_EQ(sections[1].attribute.column, "iterations");
    ASSERT_EQ(sections[0].planners.size(), 4u);
    EXPECT_TRUE(sections[0].planners[0].t.empty());
    // RRTstar solves for k = 0, 2, 3, 4, 6, 7, sampled at 0.2 j (j = 1..5) with cost 20/j + k.
    const report::ProgressCurve& star = sections[0].planners[2];
    ASSERT_EQ(star.t.size(), 5u);
    for (std::size_t j = 1; j <= 5; ++j) {
        EXPECT_NEAR(star.t[j - 1], 0.2 * static_cast<double>(j), 1e-6);
        EXPECT_NEAR(star.mean[j - 1], 20.0 / static_cast<double>(j) + 22.0 / 6, 1e-5);
        EXPECT_EQ(star.n[j - 1], 6);
    }
    // Samples at 0.2 ... 0.8 s in second 0 and at 1.0 s in second 1: six runs in each.
    EXPECT_EQ(star.count, (std::vector<double>{6, 6}));
}

TEST_F(ReportModelOfRichStudy, SweepsOfTheBaseName) {
    const auto sweeps = report::sweepSections(runs_, group("maze"), Detail{});
    ASSERT_EQ(sweeps.size(), 2u);
    EXPECT_EQ(sweeps[0].source, SweepSource::ExperimentParameter);
    EXPECT_EQ(sweeps[0].key, "passage");
    ASSERT_EQ(sweeps[0].lines.size(), 4u);
    ASSERT_EQ(sweeps[0].lines[0].points.size(), 3u);
    EXPECT_EQ(sweeps[0].lines[0].points[2].x, 4);
    EXPECT_EQ(sweeps[0].lines[0].points[2].runs, 8u);
    EXPECT_EQ(sweeps[0].lines[0].points[2].withSolved, 8u);
    EXPECT_EQ(sweeps[0].lines[0].points[2].solved, 6u);
    const auto time = *runs_.attributeIndex("time");
    ASSERT_TRUE(sweeps[0].lines[0].points[2].medians[time]);
    EXPECT_EQ(sweeps[0].lines[0].points[2].medians[time]->values, 8u);
    EXPECT_FALSE(sweeps[0].lines[0].points[2].medians[*runs_.attributeIndex("solved")]);
    EXPECT_EQ(sweeps[1].source, SweepSource::PlannerName);
    EXPECT_EQ(sweeps[1].key, "range");
    ASSERT_EQ(sweeps[1].lines.size(), 1u);
    EXPECT_EQ(sweeps[1].lines[0].name, "RRT");
    EXPECT_EQ(sweeps[1].lines[0].points[1].runs, 24u);  // range=4 over the three experiments
}

TEST_F(ReportModelOfRichStudy, NodesOfOneHostnameAreToldApart) {
    const auto nodes = report::nodeSections(runs_, group("maze_passage=1"), Detail{});
    ASSERT_EQ(nodes.size(), 2u);
    EXPECT_EQ(nodes[0].node, "node-a #1");
    EXPECT_EQ(nodes[1].node, "node-a #2");
    ASSERT_EQ(nodes[0].planners.size(), 4u);
    EXPECT_EQ(nodes[0].planners[0].present, 4u);  // k even
}

TEST_F(ReportModelOfRichStudy, SetupListsTheAbnormalRunWithItsConsole) {
    const std::vector<Study> studies = [&] {
        std::vector<Study> one;
        one.push_back(Study::open(scratch_.path() / "rich.db"));
        return one;
    }();
    const report::SetupModel setup = report::setupModel(studies);
    EXPECT_EQ(setup.experiments.size(), 4u);
    EXPECT_EQ(setup.experiments[0].parameters, "passage=1.0, world=a.obj");
    EXPECT_EQ(setup.planners.size(), 4u);
    EXPECT_EQ(setup.nodes.size(), 2u);
    EXPECT_EQ(setup.abnormalTotals, std::vector<std::uint64_t>{1});
    ASSERT_EQ(setup.abnormal.size(), 1u);
    EXPECT_EQ(setup.abnormal[0].planner, "PRM");
    EXPECT_EQ(setup.abnormal[0].run.ending, "hard timeout");
    EXPECT_EQ(setup.abnormal[0].run.console, "planning...\nkilled at the time limit");
}

TEST(ReportModel, ManyExperimentsShareTheDetailOfAFew) {
    EXPECT_TRUE(report::experimentDetail(64, "time").attributes.empty());
    const Detail shared = report::experimentDetail(6400, "time");
    EXPECT_EQ(shared.curvePoints, 10u);  // 200 / 100, but at least 10
    EXPECT_EQ(shared.outliers, 1u);
    EXPECT_EQ(shared.progressBins, 10u);
    EXPECT_EQ(shared.progressSamples, 10u);
    EXPECT_EQ(shared.attributes, (std::vector<std::string>{"time", "solved", "best_cost"}));
    // 20 experiments of 4 planners: each shows the key attributes at a fourth of the steps.
    const test::ScratchDir scratch;
    std::vector<Study> studies;
    studies.push_back(Study::open(test::writeProblemSet(scratch.path() / "set.db", 20, 4, 5)));
    const report::ReportModel model = report::reportModel(studies, "today");
    ASSERT_EQ(model.groups.size(), 20u);
    ASSERT_TRUE(model.groups[0].reduced);
    EXPECT_EQ(model.groups[0].sharedBy, 20u);
    EXPECT_EQ(model.groups[0].reduced->curvePoints, 160u);
    std::vector<std::string> columns;
    for (const auto& section : model.groups[0].attributes)
        columns.push_back(section.attribute.column);
    EXPECT_EQ(columns, (std::vector<std::string>{"solved", "time", "best_cost"}));
    ASSERT_EQ(model.suites.size(), 1u);
    EXPECT_EQ(model.suites[0].name, kAllExperiments);
    EXPECT_EQ(model.suites[0].problems.size(), 20u);
}

TEST(ReportModel, AVersionOfTwoDatabasesNamesEach) {
    const test::ScratchDir scratch;
    std::vector<Study> studies;
    studies.push_back(Study::open(test::writePlainStudy(scratch.path() / "a.db", "OMPL 1.10.0")));
    studies.push_back(Study::open(test::writePlainStudy(scratch.path() / "b.db", "OMPL 1.10.0")));
    studies.push_back(Study::open(test::writePlainStudy(scratch.path() / "c.db", "OMPL 1.9.0")));
    const report::ReportModel model = report::reportModel(studies, "today");
    EXPECT_EQ(model.versions,
              (std::vector<std::string>{"OMPL 1.9.0", "OMPL 1.10.0 (a.db)", "OMPL 1.10.0 (b.db)"}));
    ASSERT_EQ(model.groups.size(), 3u);
    EXPECT_EQ(model.groups[1].group.version, "OMPL 1.10.0 (b.db)");
    EXPECT_EQ(model.groups[0].planners, (std::vector<std::string>{"RRTConnect", "KPIECE1"}));
    ASSERT_EQ(model.databases.size(), 3u);
    EXPECT_EQ(model.databases[0].runs, 20u);
    EXPECT_EQ(model.databases[0].state, "");
}

}  // namespace
}  // namespace bench_mpi
