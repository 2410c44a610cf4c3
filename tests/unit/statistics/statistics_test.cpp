// The statistics on hand-worked examples and at their edges; scipy_oracle_test checks the
// values on many data sets against scipy.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "bench_mpi/statistics.hpp"

namespace bench_mpi {
namespace {

void expectStep(const SurvivalStep& step, double time, std::uint64_t atRisk, std::uint64_t events,
                double survival, double variance) {
    EXPECT_EQ(step.time, time);
    EXPECT_EQ(step.atRisk, atRisk);
    EXPECT_EQ(step.events, events);
    EXPECT_NEAR(step.survival, survival, 1e-15);
    EXPECT_NEAR(step.greenwoodVariance, variance, 1e-15);
}

// Seven runs: solved at 1, 3, 3 and 5; unsolved (censored) at 2, 3 and 6.
//   t = 1: 7 at risk, 1 solves: S = 6/7,             Greenwood sum 1/(7*6) = 1/42
//   t = 3: 5 at risk (the one at 2 is gone, the censored one at 3 still counts), 2 solve:
//          S = 6/7 * 3/5 = 18/35,                   sum 1/42 + 2/(5*3) = 11/70
//   t = 5: 2 at risk, 1 solves: S = 18/35 * 1/2 = 9/35, sum 11/70 + 1/(2*1) = 23/35
//   t = 6: censored, no step.
TEST(KaplanMeier, HandWorkedExampleWithCensoring) {
    const std::vector<SurvivalObservation> runs{{3, true},  {1, true}, {2, false}, {3, false},
                                                {6, false}, {3, true}, {5, true}};
    const std::vector<SurvivalStep> steps = kaplanMeier(runs);
    ASSERT_EQ(steps.size(), 3u);
    expectStep(steps[0], 1, 7, 1, 6.0 / 7, (36.0 / 49) / 42);
    expectStep(steps[1], 3, 5, 2, 18.0 / 35, (324.0 / 1225) * 11 / 70);
    expectStep(steps[2], 5, 2, 1, 9.0 / 35, (81.0 / 1225) * 23 / 35);
}

TEST(KaplanMeier, AllSolvedReachesCertaintyWithNoVariance) {
    const std::vector<SurvivalStep> steps = kaplanMeier({{2, true}, {1, true}});
    ASSERT_EQ(steps.size(), 2u);
    expectStep(steps[0], 1, 2, 1, 0.5, 0.25 * (1.0 / 2));
    expectStep(steps[1], 2, 1, 1, 0, 0);
}

TEST(KaplanMeier, NoneSolvedHasNoSteps) {
    EXPECT_TRUE(kaplanMeier({{10, false}, {10, false}}).empty());
    EXPECT_TRUE(kaplanMeier({}).empty());
}

TEST(WilsonInterval, NoTrialsHaveNoInterval) { EXPECT_FALSE(wilsonInterval(0, 0).has_value()); }

TEST(WilsonInterval, EndsAreExactAtNoneAndAll) {
    EXPECT_EQ(wilsonInterval(0, 10)->low, 0.0);
    EXPECT_EQ(wilsonInterval(10, 10)->high, 1.0);
}

TEST(MedianInterval, NeedsSixValues) {
    EXPECT_FALSE(medianWithInterval({1, 2, 3, 4, 5})->interval.has_value());
    // m = 6: P(B <= 0) = 1/64 <= 0.025 < P(B <= 1) = 7/64, so j = 1: the extremes.
    const auto six = medianWithInterval({6, 1, 5, 2, 4, 3});
    EXPECT_EQ(six->median, 3.5);
    ASSERT_TRUE(six->interval.has_value());
    EXPECT_EQ(six->interval->low, 1);
    EXPECT_EQ(six->interval->high, 6);
    EXPECT_FALSE(medianWithInterval({}).has_value());
}

TEST(MeanInterval, OneValueHasNoIntervalAndEqualValuesAZeroWidthOne) {
    EXPECT_FALSE(meanWithInterval({4})->interval.has_value());
    const auto equal = meanWithInterval({2, 2, 2});
    EXPECT_EQ(equal->interval->low, 2);
    EXPECT_EQ(equal->interval->high, 2);
}

TEST(Quantile, IsNumpysLinearInterpolation) {
    // Position (m-1)q = 0.75 between 1 and 2.
    EXPECT_DOUBLE_EQ(quantileOfSorted({1, 2, 4, 8}, 0.25), 1.75);
    EXPECT_EQ(quantileOfSorted({1, 2, 4, 8}, 1), 8);
}

TEST(BoxStatistics, TukeyWhiskersAndOutliers) {
    // Quartiles 2 and 4 (IQR 2): whiskers reach 2 - 3 and 4 + 3, so 20 is an outlier.
    const auto box = boxStatistics({1, 2, 3, 4, 20, 2, 4, 3, 3});
    ASSERT_TRUE(box.has_value());
    EXPECT_EQ(box->firstQuartile, 2);
    EXPECT_EQ(box->median, 3);
    EXPECT_EQ(box->thirdQuartile, 4);
    EXPECT_EQ(box->lowerWhisker, 1);
    EXPECT_EQ(box->upperWhisker, 4);
    EXPECT_EQ(box->outliers, std::vector<double>{20});
}

TEST(MannWhitney, EmptySamplesAreRefused) {
    EXPECT_THROW(mannWhitneyU({}, {1}), std::invalid_argument);
    EXPECT_THROW(varghaDelaneyA12({1}, {}), std::invalid_argument);
}

TEST(VarghaDelaney, CountsTiesHalf) {
    // Pairs (x, y): 2 > 1, 2 = 2, 3 > 1, 3 > 2: (3 + 0.5) / 4.
    EXPECT_EQ(varghaDelaneyA12({2, 3}, {1, 2}), 3.5 / 4);
}

TEST(VarghaDelaney, EffectSizeThresholds) {
    EXPECT_EQ(effectSizeOfA12(0.5), EffectSize::Negligible);
    EXPECT_EQ(effectSizeOfA12(0.44), EffectSize::Small);
    EXPECT_EQ(effectSizeOfA12(0.65), EffectSize::Medium);
    EXPECT_EQ(effectSizeOfA12(0.71), EffectSize::Large);
    EXPECT_EQ(effectSizeName(EffectSize::Medium), "medium");
}

TEST(Fisher, EmptyMarginIsNoEvidence) { EXPECT_EQ(fisherExactTwoSided(0, 0, 3, 4), 1.0); }

TEST(Holm, StepDownInTheGivenOrder) {
    // Sorted 0.01, 0.03, 0.04 times 3, 2, 1: 0.03, 0.06, then max(0.06, 0.04).
    const std::vector<double> adjusted = holmAdjusted({0.01, 0.04, 0.03});
    ASSERT_EQ(adjusted.size(), 3u);
    EXPECT_DOUBLE_EQ(adjusted[0], 0.03);
    EXPECT_DOUBLE_EQ(adjusted[1], 0.06);
    EXPECT_DOUBLE_EQ(adjusted[2], 0.06);
    EXPECT_TRUE(holmAdjusted({}).empty());
}

// Four problems, three planners (costs; inf: not solved):
//   P1: 2, 4, inf    best 2: r = 1, 2, inf
//   P2: 3, 1, 1.5    best 1: r = 3, 1, 1.5
//   P3: 5, 10, 5     best 5: r = 1, 2, 1
//   P4: inf x 3      nobody solves it: r = inf for all, and it stays among the 4 problems
// A's ratios 1, 1, 3; B's 1, 2, 2; C's 1, 1.5.
TEST(PerformanceProfile, HandWorkedExample) {
    const double inf = std::numeric_limits<double>::infinity();
    const PerformanceProfile profile =
        performanceProfile({{2, 4, inf}, {3, 1, 1.5}, {5, 10, 5}, {inf, inf, inf}});
    EXPECT_EQ(profile.problems, 4u);
    EXPECT_EQ(profile.ratios.at(0), (std::vector<double>{1, 1, 3}));
    EXPECT_EQ(profile.ratios.at(1), (std::vector<double>{1, 2, 2}));
    EXPECT_EQ(profile.ratios.at(2), (std::vector<double>{1, 1.5}));
    EXPECT_EQ(profile.fraction(0, 1), 0.5);
    EXPECT_EQ(profile.fraction(0, 2.9), 0.5);
    EXPECT_EQ(profile.fraction(0, 3), 0.75);
    EXPECT_EQ(profile.fraction(1, 1), 0.25);
    EXPECT_EQ(profile.fraction(1, 2), 0.75);
    EXPECT_EQ(profile.fraction(2, 1.49), 0.25);
    EXPECT_EQ(profile.fraction(2, 1.5), 0.5);
    EXPECT_EQ(profile.fraction(2, inf), 0.5);
    EXPECT_EQ(profile.fraction(0, 0.99), 0.0);
}

TEST(PerformanceProfile, ZeroCostsAndDegenerateSets) {
    const double inf = std::numeric_limits<double>::infinity();
    // A best cost of 0: the planners at 0 have r = 1, the others r = infinity.
    const PerformanceProfile zero = performanceProfile({{0, 0, 1}});
    EXPECT_EQ(zero.ratios.at(0), std::vector<double>{1});
    EXPECT_EQ(zero.ratios.at(1), std::vector<double>{1});
    EXPECT_TRUE(zero.ratios.at(2).empty());
    // One planner: it is the best wherever it solves.
    const PerformanceProfile single = performanceProfile({{4}, {inf}, {2}});
    EXPECT_EQ(single.ratios.at(0), (std::vector<double>{1, 1}));
    EXPECT_DOUBLE_EQ(single.fraction(0, 1), 2.0 / 3);
    // All ties: every planner is the best everywhere.
    const PerformanceProfile ties = performanceProfile({{3, 3}, {3, 3}});
    EXPECT_EQ(ties.fraction(0, 1), 1.0);
    EXPECT_EQ(ties.fraction(1, 1), 1.0);
    EXPECT_EQ(performanceProfile({}).fraction(0, 1), 0.0);
    EXPECT_THROW(performanceProfile({{1, -1}}), std::invalid_argument);
    EXPECT_THROW(performanceProfile({{1, 2}, {1}}), std::invalid_argument);
}

TEST(RuntimeEcdf, FractionOfTrialsByTime) {
    const RuntimeEcdf ecdf{5, {0.5, 1, 1, 3}};
    EXPECT_EQ(ecdf.fractionBy(0.4), 0.0);
    EXPECT_DOUBLE_EQ(ecdf.fractionBy(1), 0.6);
    EXPECT_DOUBLE_EQ(ecdf.fractionBy(3), 0.8);
    EXPECT_DOUBLE_EQ(ecdf.fractionBy(100), 0.8);
    EXPECT_EQ(RuntimeEcdf{}.fractionBy(1), 0.0);
}

TEST(Par10, UnsolvedRunsCountTenTimesTheirLimit) {
    Par10 par10;
    EXPECT_TRUE(std::isnan(par10.value()));
    par10.addSolved(1);
    par10.addSolved(2);
    par10.addUnsolved(5, 2);  // (1 + 2 + 50 + 50) / 4
    EXPECT_EQ(par10.runs(), 4u);
    EXPECT_DOUBLE_EQ(par10.value(), 25.75);
    Par10 more;
    more.addSolved(4);
    par10.add(more);  // (103 + 4) / 5
    EXPECT_DOUBLE_EQ(par10.value(), 21.4);
}

// Wilcoxon's own example (scipy's documentation): T = 24, exact p = 0.041259765625.
TEST(Wilcoxon, WilcoxonsExample) {
    const auto result =
        wilcoxonSignedRank({6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->statistic, 24);
    EXPECT_EQ(result->rankSumPositive, 96);
    EXPECT_EQ(result->method, WilcoxonMethod::Exact);
    EXPECT_NEAR(result->pValue, 0.041259765625, 1e-15);
}

TEST(Wilcoxon, ZerosAreDiscardedAndAllZerosAreNoTest) {
    EXPECT_FALSE(wilcoxonSignedRank({}));
    EXPECT_FALSE(wilcoxonSignedRank({0, 0, 0}));
    const double inf = std::numeric_limits<double>::infinity();
    // Two infinite differences tie (mid-rank 2.5 of 3 and 4): the normal approximation.
    const auto result = wilcoxonSignedRank({0, 1, inf, inf, -0.5});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->nonzero, 4u);
    EXPECT_EQ(result->rankSumPositive, 2 + 3.5 + 3.5);
    EXPECT_EQ(result->method, WilcoxonMethod::Asymptotic);
    EXPECT_THROW(wilcoxonSignedRank({std::nan("")}), std::invalid_argument);
}

// One problem, three planners: ranks 1, 2, 3, chi2 = 12 / (3 * 1 * 4) * 14 - 3 * 1 * 4 = 2,
// p = P(chi2(2) >= 2) = exp(-1).
TEST(Friedman, OneProblemAndDegenerateSets) {
    const auto one = friedmanTest({{0.5, 2, 7}});
    ASSERT_TRUE(one);
    EXPECT_NEAR(one->statistic, 2, 1e-12);
    EXPECT_NEAR(one->pValue, std::exp(-1.0), 1e-12);
    EXPECT_FALSE(friedmanTest({{1, 1, 1}, {2, 2, 2}})) << "all ties";
    EXPECT_FALSE(friedmanTest({{1, 2}, {2, 1}})) << "two planners";
    EXPECT_FALSE(friedmanTest({})) << "no problem";
    EXPECT_EQ(averageRanks({{5}, {3}}), std::vector<double>{1}) << "a single planner";
    EXPECT_EQ(averageRanks({{1, 1, 2}, {3, 2, 1}}), (std::vector<double>{2.25, 1.75, 2}));
    EXPECT_THROW(averageRanks({{1, 2}, {1}}), std::invalid_argument);
}

// k = 2: the range of two normals is sqrt(2) |N(0, 1)|, so q / sqrt(2) is the normal quantile
// 1.959964 at alpha 0.05; with n = 1, CD = 1.959964 * sqrt(2 * 3 / 6).
TEST(Nemenyi, TwoPlannersGiveTheNormalQuantile) {
    EXPECT_NEAR(nemenyiCriticalDifference(2, 1, 0.05), 1.959963984540054, 1e-12);
    EXPECT_NEAR(studentizedRangeCdf(2.771807648699355, 2), 0.95, 1e-14);
    EXPECT_EQ(studentizedRangeCdf(0, 5), 0.0);
    EXPECT_THROW(nemenyiCriticalDifference(1, 10, 0.05), std::invalid_argument);
    EXPECT_THROW(nemenyiCriticalDifference(3, 0, 0.05), std::invalid_argument);
    EXPECT_THROW(studentizedRangeQuantile(1, 3), std::invalid_argument);
}

}  // namespace
}  // namespace bench_mpi
