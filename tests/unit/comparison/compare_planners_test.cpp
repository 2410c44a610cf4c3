// compare's tests and verdicts on plain samples.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "bench_mpi/comparison.hpp"

namespace bench_mpi {
namespace {

std::vector<double> timesFrom(double first, double step, std::size_t count) {
    std::vector<double> times;
    for (std::size_t i = 0; i < count; ++i) {
        times.push_back(first + step * static_cast<double>(i));
    }
    return times;
}

PlannerSample sample(std::uint64_t runs, std::uint64_t solved, std::vector<double> times) {
    return PlannerSample{runs, solved, std::move(times), {}};
}

TEST(ComparePlanners, ThreeTimesSlowerIsWorse) {
    const std::vector<PlannerChange> changes =
        comparePlanners({{"maze", "RRT", sample(20, 20, timesFrom(1, 0.1, 20)),
                          sample(20, 20, timesFrom(3, 0.3, 20))}});
    ASSERT_EQ(changes.size(), 1u);
    EXPECT_EQ(changes[0].time.verdict, Verdict::Worse);
    EXPECT_EQ(changes[0].time.a12, 1.0);  // every new time above every base time
    EXPECT_EQ(changes[0].success->verdict, Verdict::Unchanged);
    EXPECT_FALSE(changes[0].finalCost.has_value());
    EXPECT_TRUE(anyRegression(changes));
}

TEST(ComparePlanners, FasterIsBetterAndNoRegression) {
    const auto changes = comparePlanners({{"maze", "RRT", sample(20, 20, timesFrom(3, 0.3, 20)),
                                           sample(20, 20, timesFrom(1, 0.1, 20))}});
    EXPECT_EQ(changes[0].time.verdict, Verdict::Better);
    EXPECT_FALSE(anyRegression(changes));
}

TEST(ComparePlanners, InterleavedTimesAreUnchanged) {
    // 1, 1.2, 1.4, ... against 1.1, 1.3, ...: A12 near 0.5.
    const auto changes = comparePlanners({{"maze", "RRT", sample(30, 30, timesFrom(1, 0.2, 30)),
                                           sample(30, 30, timesFrom(1.1, 0.2, 30))}});
    EXPECT_EQ(changes[0].time.verdict, Verdict::Unchanged);
    EXPECT_GT(changes[0].time.adjustedPValue, 0.05);
    EXPECT_FALSE(anyRegression(changes));
}

TEST(ComparePlanners, FewerSolvedIsWorse) {
    // Fisher on [[30, 0], [10, 20]]: p = 1.43e-8 (scipy).
    const auto changes = comparePlanners({{"maze", "RRT", sample(30, 30, timesFrom(1, 0.2, 30)),
                                           sample(30, 10, timesFrom(1.1, 0.2, 30))}});
    ASSERT_TRUE(changes[0].success.has_value());
    EXPECT_NEAR(changes[0].success->pValue, 1.4334985450146899e-08, 1e-15);
    EXPECT_EQ(changes[0].success->verdict, Verdict::Worse);
    EXPECT_TRUE(anyRegression(changes));
}

// 10 of 10 solved, then 5 of 10: Fisher p = 0.0325 (scipy). Alone it is a regression; two such
// planners in one experiment are one family, adjusted 2 x 0.0325 = 0.065, and not.
TEST(ComparePlanners, HolmRunsOverThePlannersOfOneExperiment) {
    const MatchedPlanner first{"maze", "RRT", sample(10, 10, {1}), sample(10, 5, {1})};
    MatchedPlanner second = first;
    second.planner = "EST";
    const auto alone = comparePlanners({first});
    EXPECT_NEAR(alone[0].success->adjustedPValue, 0.032507739938080496, 1e-15);
    EXPECT_EQ(alone[0].success->verdict, Verdict::Worse);

    const auto together = comparePlanners({first, second});
    EXPECT_NEAR(together[0].success->adjustedPValue, 2 * 0.032507739938080496, 1e-15);
    EXPECT_EQ(together[0].success->verdict, Verdict::Unchanged);
    EXPECT_EQ(together[1].success->verdict, Verdict::Unchanged);

    second.experiment = "cubicles";
    const auto apart = comparePlanners({first, second});
    EXPECT_EQ(apart[0].success->verdict, Verdict::Worse);
    EXPECT_EQ(apart[1].success->verdict, Verdict::Worse);
}

TEST(ComparePlanners, NoValuesOnOneSideIsUntested) {
    const auto changes =
        comparePlanners({{"maze", "RRT", sample(5, 5, {1, 2, 3, 4, 5}), sample(5, 0, {})}});
    EXPECT_EQ(changes[0].time.verdict, Verdict::Untested);
    EXPECT_FALSE(changes[0].time.test.has_value());
    EXPECT_FALSE(changes[0].time.candidate.has_value());
}

TEST(ComparePlanners, HigherFinalCostIsWorse) {
    MatchedPlanner pair{"maze", "RRTstar", sample(20, 20, timesFrom(5, 0, 20)),
                        sample(20, 20, timesFrom(5, 0, 20))};
    pair.base.finalCosts = timesFrom(10, 0.1, 20);
    pair.candidate.finalCosts = timesFrom(20, 0.1, 20);
    const auto changes = comparePlanners({pair});
    EXPECT_EQ(changes[0].time.verdict, Verdict::Unchanged);  // all equal: p = 1
    ASSERT_TRUE(changes[0].finalCost.has_value());
    EXPECT_EQ(changes[0].finalCost->verdict, Verdict::Worse);
}

TEST(ComparePlanners, WithoutSolvedThereIsNoSuccessTest) {
    MatchedPlanner pair{"maze", "RRT", sample(3, 3, {1, 2, 3}), sample(3, 3, {1, 2, 3})};
    pair.base.solved.reset();
    EXPECT_FALSE(comparePlanners({pair})[0].success.has_value());
}

constexpr double kUnsolved = std::numeric_limits<double>::infinity();

// Eight problems, each twice as slow: d = 1 .. 8, all positive, R+ = 36; exact p = 2 / 2^8.
TEST(ComparePaired, SlowerOnEveryProblemIsWorse) {
    const std::vector<double> base = timesFrom(1, 1, 8);
    const std::vector<double> slower = timesFrom(2, 2, 8);
    const auto changes = comparePaired({{base, slower}, {slower, base}});
    ASSERT_EQ(changes.size(), 2u);
    EXPECT_EQ(changes[0].worse, 8u);
    EXPECT_EQ(changes[0].better, 0u);
    EXPECT_EQ(changes[0].test->rankSumPositive, 36);
    EXPECT_DOUBLE_EQ(changes[0].test->pValue, 2.0 / 256);
    EXPECT_DOUBLE_EQ(changes[0].adjustedPValue, 4.0 / 256);  // Holm over the two
    EXPECT_EQ(changes[0].verdict, Verdict::Worse);
    EXPECT_EQ(changes[1].better, 8u);
    EXPECT_EQ(changes[1].verdict, Verdict::Better);
    EXPECT_TRUE(anyRegression(changes));
}

// Six problems all worse: p = 2 / 2^6 = 0.03125 alone, 0.0625 after Holm over two such pairs.
TEST(ComparePaired, HolmsCorrectionCanRemoveAVerdict) {
    const std::vector<double> base = timesFrom(1, 1, 6);
    const std::vector<double> slower = timesFrom(2, 2, 6);
    EXPECT_EQ(comparePaired({{base, slower}})[0].verdict, Verdict::Worse);
    const auto two = comparePaired({{base, slower}, {base, slower}});
    EXPECT_DOUBLE_EQ(two[0].adjustedPValue, 0.0625);
    EXPECT_EQ(two[0].verdict, Verdict::Unchanged);
    EXPECT_FALSE(anyRegression(two));
    // A pair that ties everywhere has no test and is not in the family.
    const auto withTies = comparePaired({{base, slower}, {base, base}});
    EXPECT_DOUBLE_EQ(withTies[0].adjustedPValue, 0.03125);
    EXPECT_EQ(withTies[0].verdict, Verdict::Worse);
    EXPECT_EQ(withTies[1].adjustedPValue, 1.0);
}

TEST(ComparePaired, UnsolvedProblemsTieOrCountAsWorse) {
    // Both unsolved: tied. Unsolved by the candidate only: worse, by an infinite difference.
    const auto changes = comparePaired({{{kUnsolved, 1, 2}, {kUnsolved, kUnsolved, 2}}});
    EXPECT_EQ(changes[0].tied, 2u);
    EXPECT_EQ(changes[0].worse, 1u);
    EXPECT_EQ(changes[0].test->nonzero, 1u);
    EXPECT_EQ(changes[0].verdict, Verdict::Unchanged);  // one problem: p = 1
    const auto allTied = comparePaired({{{1, kUnsolved}, {1, kUnsolved}}});
    EXPECT_FALSE(allTied[0].test);
    EXPECT_EQ(allTied[0].verdict, Verdict::Unchanged);
    EXPECT_EQ(comparePaired({{{}, {}}})[0].verdict, Verdict::Untested);
    EXPECT_THROW(comparePaired({{{1, 2}, {1}}}), std::invalid_argument);
}

}  // namespace
}  // namespace bench_mpi
