// The Suite section's model: a suite's curves at bounded steps, the critical-difference
// diagram's cliques, and the suites of a study as the page gets them.

#include <gtest/gtest.h>

#include <cmath>

#include "report_databases.hpp"
#include "report_model.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

using Cliques = std::vector<std::pair<std::size_t, std::size_t>>;

TEST(SuiteSection, ProfileCurveStepsAtEachRatioFromOne) {
    PerformanceProfile profile;
    profile.problems = 4;
    profile.ratios = {{1, 1, 2}, {1.5, 3}};
    const report::FractionCurve best = report::profileCurve(profile, 0, 10);
    EXPECT_EQ(best.x, (std::vector<double>{1, 2}));
    EXPECT_EQ(best.y, (std::vector<double>{0.5, 0.75}));
    const report::FractionCurve other = report::profileCurve(profile, 1, 10);
    EXPECT_EQ(other.x, (std::vector<double>{1, 1.5, 3}));
    EXPECT_EQ(other.y, (std::vector<double>{0, 0.25, 0.5}));
    // At most one step: the last one, from (1, 0).
    const report::FractionCurve bounded = report::profileCurve(profile, 1, 1);
    EXPECT_EQ(bounded.x, (std::vector<double>{1, 3}));
    EXPECT_EQ(bounded.y, (std::vector<double>{0, 0.5}));
}

TEST(SuiteSection, EcdfCurveIsAFractionOfAllTrials) {
    RuntimeEcdf ecdf;
    ecdf.trials = 5;
    ecdf.times = {0.1, 0.2, 0.2, 0.5};
    const report::FractionCurve curve = report::ecdfCurve(ecdf, 10);
    EXPECT_EQ(curve.x, (std::vector<double>{0.1, 0.2, 0.5}));
    EXPECT_EQ(curve.y, (std::vector<double>{0.2, 0.6, 0.8}));
    EXPECT_TRUE(report::ecdfCurve(RuntimeEcdf{}, 10).x.empty());
}

TEST(SuiteSection, CliquesAreTheMaximalRunsWithinTheCriticalDifference) {
    EXPECT_EQ(report::rankCliques({1.0, 1.5, 2.2, 3.0, 3.1}, 1.0),
              (Cliques{{0, 1}, {1, 2}, {2, 4}}));
    EXPECT_EQ(report::rankCliques({2, 2}, 0.5), (Cliques{{0, 1}}));
    EXPECT_TRUE(report::rankCliques({1, 2, 3}, 0.5).empty());
    EXPECT_EQ(report::rankCliques({1, 2, 3}, 5), (Cliques{{0, 2}}));
}

TEST(SuiteSection, TheRichStudysProblemSet) {
    const test::ScratchDir scratch;
    const Study study = Study::open(test::writeRichStudy(scratch.path() / "rich.db"));
    const std::vector<SuiteMembers> members = suitesOf(study);
    ASSERT_FALSE(members.empty());
    ASSERT_EQ(members[0].name, "maze");
    const Suite suite = readSuites(study, {members[0]}).front();
    const report::SuiteModel model = report::suiteModel(suite, report::Detail{});
    EXPECT_EQ(model.problems,
              (std::vector<std::string>{"maze_passage=1", "maze_passage=2", "maze_passage=4"}));
    ASSERT_EQ(model.planners.size(), 4u);
    EXPECT_EQ(model.rankedProblems, 3u);
    // Best first, and the cliques are those of the ranks in that order.
    std::vector<double> ranks;
    for (const std::size_t s : model.rankOrder) ranks.push_back(model.planners[s].averageRank);
    EXPECT_TRUE(std::is_sorted(ranks.begin(), ranks.end()));
    ASSERT_TRUE(model.criticalDifference);
    EXPECT_EQ(model.cliques, report::rankCliques(ranks, *model.criticalDifference));
    for (std::size_t s = 0; s < model.planners.size(); ++s) {
        const report::SuitePlannerModel& planner = model.planners[s];
        EXPECT_EQ(planner.name, suite.planners[s].label);
        EXPECT_EQ(planner.runs, 24u);
        ASSERT_EQ(planner.profileAtTaus.size(), report::kProfileTaus.size());
        for (std::size_t k = 0; k < report::kProfileTaus.size(); ++k)
            EXPECT_EQ(planner.profileAtTaus[k], suite.profile.fraction(s, report::kProfileTaus[k]));
        EXPECT_EQ(planner.trials, 24u);
        // Only RRTstar has best-cost progress.
        EXPECT_EQ(planner.targetsReachedBy.has_value(), planner.name == "RRTstar") << planner.name;
        EXPECT_EQ(planner.anytimeCost.empty(), planner.name != "RRTstar") << planner.name;
    }
    ASSERT_EQ(model.cells.size(), 3u);
    EXPECT_EQ(model.cells[0][0].runs, 8u);
    EXPECT_EQ(model.hardestFirst.size(), 3u);
    EXPECT_EQ(model.pairs.size(), 6u);
}

// Each planner's runs over the set whose path the check refused, from the study's
// correct_solution; unknown without that column.
TEST(SuiteSection, PlannersCountThePathsTheCheckRefused) {
    const test::ScratchDir scratch;
    std::vector<Study> studies;
    studies.push_back(Study::open(test::writeRichStudy(scratch.path() / "rich.db")));
    const report::ReportModel rich = report::reportModel(studies, "today");
    ASSERT_FALSE(rich.suites.empty());
    ASSERT_EQ(rich.suites[0].name, "maze");
    ASSERT_EQ(rich.suites[0].planners.size(), 4u);
    for (const report::SuitePlannerModel& planner : rich.suites[0].planners)
        EXPECT_EQ(planner.refusedPaths,
                  std::optional<std::uint64_t>(planner.name == "RRT range=4" ? 3 : 0))
            << planner.name;

    studies.clear();
    studies.push_back(Study::open(test::writeProblemSet(scratch.path() / "set.db", 3, 2, 4)));
    const report::ReportModel set = report::reportModel(studies, "today");
    ASSERT_EQ(set.suites.size(), 1u);
    for (const report::SuitePlannerModel& planner : set.suites[0].planners)
        EXPECT_FALSE(planner.refusedPaths) << planner.name;
}

TEST(SuiteSection, SuitesOfTwoDatabasesNameTheirFile) {
    const test::ScratchDir scratch;
    std::vector<Study> studies;
    studies.push_back(Study::open(test::writeRichStudy(scratch.path() / "a.db")));
    studies.push_back(Study::open(test::writePlainStudy(scratch.path() / "b.db", "OMPL 1.5.2")));
    const report::ReportModel model = report::reportModel(studies, "today");
    ASSERT_FALSE(model.suites.empty());
    EXPECT_EQ(model.suites[0].name, "maze (a.db)");
    EXPECT_EQ(model.suites[0].version, "OMPL 1.5.2 (a.db)");
    // The plain study has one experiment: no problem set.
    for (const report::SuiteModel& suite : model.suites)
        EXPECT_NE(suite.name.find("(a.db)"), std::string::npos) << suite.name;
}

}  // namespace
}  // namespace bench_mpi
