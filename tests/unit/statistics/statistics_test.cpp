// The statistics on hand-worked examples and at their edges; scipy_oracle_test checks the
// values on many data sets against scipy.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace bench_mpi
