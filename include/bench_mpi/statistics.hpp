#pragma once
// The statistics of a study's results: intervals for a success rate, a median and a mean,
// box-plot numbers, time to solve as a Kaplan-Meier curve, and the tests that compare two
// planners (Mann-Whitney U with Vargha-Delaney A12, Fisher's exact test, Holm's correction), and
// those over a problem set (ranks, Friedman's test, Wilcoxon's signed-rank test, Nemenyi's
// critical difference, performance and data profiles, PAR10).
// Each is defined exactly as scipy 1.10.1 (Debian 12's python3-scipy) computes it, and the
// tests check it against scipy; docs/statistics.md states every definition. Pure functions on
// plain numbers: no database, no OMPL. Confidence levels are 95% throughout.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bench_mpi {

struct Interval {
    double low = 0;
    double high = 0;
};

// Wilson score interval of the success rate successes/trials, as
// scipy.stats.binomtest(k, n).proportion_ci(method='wilson'): low is exactly 0 when
// successes == 0 and high exactly 1 when successes == trials. None when trials == 0.
std::optional<Interval> wilsonInterval(std::uint64_t successes, std::uint64_t trials);

// The median (numpy.median: the mean of the two middle values for an even count) and its
// distribution-free interval [x(j), x(m-j+1)] of the sorted values, j the largest with
// P(B <= j-1) <= 0.025 for B ~ Binomial(m, 1/2), so coverage >= 95%. The interval is none when
// m < 6 (no j exists); the whole is none for no values.
struct MedianEstimate {
    double median = 0;
    std::optional<Interval> interval;
};
std::optional<MedianEstimate> medianWithInterval(std::vector<double> values);

// The mean and its Student-t 95% interval, mean -/+ t(0.975, m-1) * s / sqrt(m) with s the
// sample standard deviation (scipy.stats.t.interval(0.95, m-1, loc=mean, scale=sem)). For
// regression bars and the progress band, where Planner Arena bootstraps: this one is
// deterministic. The interval is none when m < 2 (a zero-width one when all values are equal);
// the whole is none for no values.
struct MeanEstimate {
    double mean = 0;
    std::optional<Interval> interval;
};
std::optional<MeanEstimate> meanWithInterval(const std::vector<double>& values);

// The q-quantile (0 <= q <= 1) of values sorted ascending, by numpy.quantile's default
// ('linear'): position (m-1)q between the neighbouring order statistics. NaN when empty.
double quantileOfSorted(const std::vector<double>& sorted, double q);

// Tukey's box plot: quartiles by quantileOfSorted, whiskers at the most extreme values within
// 1.5 IQR of the box, every value beyond them an outlier (ascending). None for no values.
struct BoxStatistics {
    std::size_t count = 0;
    double lowerWhisker = 0;
    double firstQuartile = 0;
    double median = 0;
    double thirdQuartile = 0;
    double upperWhisker = 0;
    std::vector<double> outliers;
};
std::optional<BoxStatistics> boxStatistics(std::vector<double> values);

// Kaplan-Meier estimate of time to an event (a run solving), an observation without the event
// censored at its time (a run that did not solve, normally at the time limit). One step per
// distinct event time t, in ascending order: survival S(t) = prod over event times ti <= t of
// (1 - di/ni), ni the observations with time >= ti ("at risk"), di the events at ti; the
// probability of the event by t is 1 - S(t). Greenwood's variance S(t)^2 sum di/(ni(ni-di)),
// taken as 0 once S(t) reaches 0.
struct SurvivalObservation {
    double time = 0;
    bool event = false;
};
struct SurvivalStep {
    double time = 0;
    double survival = 1;
    double greenwoodVariance = 0;
    std::uint64_t atRisk = 0;
    std::uint64_t events = 0;
};
std::vector<SurvivalStep> kaplanMeier(std::vector<SurvivalObservation> observations);

// Mann-Whitney U, two-sided, as scipy.stats.mannwhitneyu(x, y, alternative='two-sided',
// method='auto'): mid-ranks for ties; the exact null distribution when either sample has at
// most 8 values and there are no ties, else the normal approximation with tie correction and
// continuity correction. u is the statistic of x (U_x = R_x - n_x(n_x+1)/2).
// Throws std::invalid_argument when either sample is empty.
enum class MannWhitneyMethod { Exact, Asymptotic };
struct MannWhitneyResult {
    double u = 0;
    double pValue = 1;
    MannWhitneyMethod method = MannWhitneyMethod::Asymptotic;
};
MannWhitneyResult mannWhitneyU(const std::vector<double>& x, const std::vector<double>& y);
std::string methodName(MannWhitneyMethod method);  // "exact", "asymptotic"

// Vargha-Delaney A12 = P(X > Y) + P(X = Y)/2 = U_x / (n_x n_y): 0.5 is no effect, above 0.5 the
// values of x tend to be larger. Throws std::invalid_argument when either sample is empty.
double varghaDelaneyA12(const std::vector<double>& x, const std::vector<double>& y);
// By |A12 - 0.5|: below 0.06 negligible, then small, from 0.14 medium, from 0.21 large.
enum class EffectSize { Negligible, Small, Medium, Large };
EffectSize effectSizeOfA12(double a12);
std::string effectSizeName(EffectSize size);  // "negligible", "small", "medium", "large"

// Fisher's exact test, two-sided, on the table [[a, b], [c, d]] as scipy.stats.fisher_exact:
// the probability of the tables with the same margins no more likely than the observed one
// (within a relative 1e-14); 1 when a row or a column sums to 0.
double fisherExactTwoSided(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d);

// Holm's step-down adjustment of m p-values, in their given order: with p(1) <= ... <= p(m),
// adjusted p(i) = max over j <= i of min(1, (m - j + 1) p(j)).
std::vector<double> holmAdjusted(const std::vector<double>& pValues);

// ---- Over a problem set: planners (treatments) compared across problems (blocks). ----

// Mid-ranks, as scipy.stats.rankdata(values) ('average'): 1 the smallest, equal values share the
// mean of their ranks. +/-infinity rank as numbers do; NaN throws std::invalid_argument.
std::vector<double> midRanks(const std::vector<double>& values);

// Each treatment's mean mid-rank over the blocks: blocks[b][t] the value of treatment t in block
// b, ranked within the block (smaller value, smaller rank). Every block has the same size;
// throws std::invalid_argument otherwise. Empty for no blocks.
std::vector<double> averageRanks(const std::vector<std::vector<double>>& blocks);

// Friedman's test of k treatments over n blocks, as scipy.stats.friedmanchisquare(*treatments)
// with the tie correction: chi2 = (12 / (n k (k+1)) sum_t R_t^2 - 3 n (k+1)) / C,
// C = 1 - sum over groups of equal values in a block of (t^3 - t) / (n (k^3 - k)), R_t the rank
// sums; p = P(chi2(k-1) >= chi2). None when k < 3 (scipy refuses), n = 0, or every block is all
// ties (C = 0: scipy divides by zero).
struct FriedmanResult {
    double statistic = 0;
    double pValue = 1;
};
std::optional<FriedmanResult> friedmanTest(const std::vector<std::vector<double>>& blocks);

// Wilcoxon's signed-rank test, two-sided, of paired differences d (new - base; +/-infinity
// allowed). The zero differences are discarded first (zero_method 'wilcox'); on the n that
// remain: exact when n <= 50 and no two |d| are equal, else the normal approximation with the
// tie correction and without continuity correction. That is scipy.stats.wilcoxon(d_nonzero,
// zero_method='wilcox', correction=False, method='exact' or 'approx' by that rule). None when no
// difference is nonzero (scipy: nan). statistic = min(R+, R-), as scipy's two-sided.
enum class WilcoxonMethod { Exact, Asymptotic };
struct WilcoxonResult {
    std::size_t nonzero = 0;     // n: the differences ranked
    double rankSumPositive = 0;  // R+: of the d > 0 (new larger)
    double rankSumNegative = 0;  // R-
    double statistic = 0;
    double pValue = 1;
    WilcoxonMethod method = WilcoxonMethod::Exact;
};
std::optional<WilcoxonResult> wilcoxonSignedRank(const std::vector<double>& differences);
std::string methodName(WilcoxonMethod method);  // "exact", "asymptotic"

// The range of k >= 2 independent standard normals (the studentized range with infinite degrees
// of freedom): P(Q <= q) = k * integral of phi(z) (Phi(z) - Phi(z - q))^(k-1) dz, by adaptive
// Gauss-Kronrod quadrature; its quantile by root finding. Throws std::invalid_argument for k < 2
// or p outside (0, 1).
double studentizedRangeCdf(double q, std::size_t k);
double studentizedRangeQuantile(double p, std::size_t k);

// Nemenyi's critical difference of average ranks of k >= 2 treatments over n >= 1 blocks at
// level alpha: q_alpha sqrt(k (k+1) / (6 n)), q_alpha = studentized_range.ppf(1 - alpha, k, inf)
// / sqrt(2) (Demsar 2006). Throws std::invalid_argument for k < 2 or n = 0.
double nemenyiCriticalDifference(std::size_t k, std::size_t n, double alpha);

// Dolan and More's performance profile. costs[p][s] >= 0 is solver s's cost on problem p,
// +infinity where it failed. r(p, s) = costs[p][s] / min_s costs[p][.], 1 where the cost is the
// minimum (also 0 of 0), infinite where it failed or where the minimum is 0 and it is not; a
// problem no solver solves has r = infinity for all and stays in the set. rho_s(tau) is the
// fraction of the problems with r(p, s) <= tau. Throws std::invalid_argument for a negative or
// NaN cost or rows of different sizes.
struct PerformanceProfile {
    std::size_t problems = 0;
    std::vector<std::vector<double>> ratios;  // per solver, its finite r(p, s), ascending
    double fraction(std::size_t solver, double tau) const;  // rho_s(tau); 0 without problems
};
PerformanceProfile performanceProfile(const std::vector<std::vector<double>>& costs);

// An empirical runtime distribution (a data profile, COCO's runtime ECDF): of `trials` attempts
// (problem and run pairs, or problem, run and target triples), the times at which those that
// succeeded did. fractionBy(t) = #(times <= t) / trials; 0 without trials.
struct RuntimeEcdf {
    std::uint64_t trials = 0;
    std::vector<double> times;  // ascending
    double fractionBy(double t) const;
};

// PAR10, the penalized average runtime of algorithm selection: the mean over runs of the time
// of a solved run and 10 times the time limit of an unsolved one. NaN without runs.
class Par10 {
  public:
    void addSolved(double time);
    void addUnsolved(double timeLimit, std::uint64_t count = 1);
    void add(const Par10& other);  // the runs of both
    std::uint64_t runs() const { return runs_; }
    double value() const;

  private:
    double sum_ = 0;
    std::uint64_t runs_ = 0;
};

}  // namespace bench_mpi
