// The statistics against scipy: scipy_cases.py, run by Debian's /usr/bin/python3, makes random
// data sets and writes scipy's values for them; these tests compute the same and compare.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_mpi/statistics.hpp"

namespace bench_mpi {
namespace {

constexpr double relativeTolerance = 1e-9;
constexpr double pValueTolerance = 1e-12;

struct Case {
    int line = 0;
    std::vector<std::string> fields;  // fields[0] is the kind
};

// Every case scipy_cases.py wrote (CTest runs it first: the fixture statistics_scipy_cases).
const std::vector<Case>& scipyCases() {
    static const std::vector<Case> cases = [] {
        std::ifstream file(BENCH_MPI_SCIPY_CASES_FILE);
        std::vector<Case> read;
        if (!file) {
            ADD_FAILURE() << BENCH_MPI_SCIPY_CASES_FILE
                          << " is missing: the test statistics.scipy_cases writes it with "
                             "/usr/bin/python3 and python3-scipy (cluster/install-debian-deps.sh)";
            return read;
        }
        std::string line;
        for (int number = 1; std::getline(file, line); ++number) {
            Case c{number, {}};
            std::istringstream fields(line);
            for (std::string field; std::getline(fields, field, '\t');) {
                c.fields.push_back(field);
            }
            read.push_back(c);
        }
        return read;
    }();
    return cases;
}

std::vector<const Case*> casesOf(const std::string& kind) {
    std::vector<const Case*> found;
    for (const Case& c : scipyCases()) {
        if (c.fields.at(0) == kind) {
            found.push_back(&c);
        }
    }
    return found;
}

// strtod, not stod: a p-value may be subnormal (stod throws out_of_range for one).
double number(const std::string& field) {
    char* end = nullptr;
    const double value = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0') {
        throw std::invalid_argument("not a number: '" + field + "'");
    }
    return value;
}

std::vector<double> numbers(const std::string& field) {
    std::vector<double> values;
    if (field == "-") {
        return values;
    }
    std::istringstream list(field);
    for (std::string item; std::getline(list, item, ',');) {
        values.push_back(number(item));
    }
    return values;
}

void expectClose(double expected, double actual, const std::string& what, int line) {
    EXPECT_NEAR(actual, expected, relativeTolerance * std::max(1.0, std::abs(expected)))
        << what << " of case line " << line;
}

void expectPValue(double expected, double actual, int line) {
    EXPECT_NEAR(actual, expected, pValueTolerance) << "p-value of case line " << line;
}

// The value is there exactly when scipy's is (a field other than "none"); true if both are.
template <class T>
bool presentAsExpected(const std::optional<T>& value, const std::string& expected, int line) {
    EXPECT_EQ(value.has_value(), expected != "none") << "case line " << line;
    return value.has_value() && expected != "none";
}

void expectInterval(const std::optional<Interval>& interval, const std::string& low,
                    const std::string& high, int line) {
    if (!presentAsExpected(interval, low, line)) {
        return;
    }
    expectClose(number(low), interval->low, "low end", line);
    expectClose(number(high), interval->high, "high end", line);
}

TEST(ScipyOracle, IsDebiansScipy) {
    ASSERT_FALSE(scipyCases().empty());
    EXPECT_EQ(scipyCases().front().fields.at(1), "1.10.1") << "the scipy the definitions follow";
}

TEST(ScipyOracle, WilsonInterval) {
    const auto cases = casesOf("wilson");
    ASSERT_GE(cases.size(), 100u);
    for (const Case* c : cases) {
        const auto& f = c->fields;
        expectInterval(wilsonInterval(std::stoull(f[1]), std::stoull(f[2])), f[3], f[4], c->line);
    }
}

TEST(ScipyOracle, MedianAndItsInterval) {
    const auto cases = casesOf("median");
    ASSERT_GE(cases.size(), 100u);
    for (const Case* c : cases) {
        const auto& f = c->fields;
        const auto estimate = medianWithInterval(numbers(f[1]));
        if (!presentAsExpected(estimate, f[2], c->line)) {
            continue;
        }
        expectClose(number(f[2]), estimate->median, "median", c->line);
        expectInterval(estimate->interval, f[3], f[4], c->line);
    }
}

TEST(ScipyOracle, MeanAndItsInterval) {
    const auto cases = casesOf("mean");
    ASSERT_GE(cases.size(), 100u);
    for (const Case* c : cases) {
        const auto& f = c->fields;
        const auto estimate = meanWithInterval(numbers(f[1]));
        if (!presentAsExpected(estimate, f[2], c->line)) {
            continue;
        }
        expectClose(number(f[2]), estimate->mean, "mean", c->line);
        if (!presentAsExpected(estimate->interval, f[3], c->line)) {
            continue;
        }
        // scipy 1.10.1's t.ppf is off by up to 4.1e-9 relative for 1..1000 degrees of freedom
        // (against mpmath at 30 digits; Boost's is within 1e-16), so the ends may differ by
        // that much of the half width.
        const double halfWidth = (number(f[4]) - number(f[3])) / 2;
        for (const auto& [expected, actual] : {std::pair{number(f[3]), estimate->interval->low},
                                               std::pair{number(f[4]), estimate->interval->high}}) {
            EXPECT_NEAR(actual, expected,
                        relativeTolerance * std::max(1.0, std::abs(expected)) + 1e-8 * halfWidth)
                << "interval end of case line " << c->line;
        }
    }
}

TEST(ScipyOracle, BoxStatistics) {
    const auto cases = casesOf("box");
    ASSERT_GE(cases.size(), 100u);
    for (const Case* c : cases) {
        const auto& f = c->fields;
        const std::vector<double> values = numbers(f[1]);
        const auto box = boxStatistics(values);
        if (!presentAsExpected(box, f[2], c->line)) {
            continue;
        }
        const std::vector<double> expected = numbers(f[2]);
        EXPECT_EQ(box->count, values.size());
        expectClose(expected[0], box->lowerWhisker, "lower whisker", c->line);
        expectClose(expected[1], box->firstQuartile, "first quartile", c->line);
        expectClose(expected[2], box->median, "median", c->line);
        expectClose(expected[3], box->thirdQuartile, "third quartile", c->line);
        expectClose(expected[4], box->upperWhisker, "upper whisker", c->line);
        EXPECT_EQ(box->outliers, numbers(f[3])) << "outliers of case line " << c->line;
    }
}

TEST(ScipyOracle, MannWhitneyUAndA12) {
    const auto cases = casesOf("mannwhitney");
    ASSERT_GE(cases.size(), 100u);
    std::size_t exact = 0;
    for (const Case* c : cases) {
        const auto& f = c->fields;
        const std::vector<double> x = numbers(f[1]);
        const std::vector<double> y = numbers(f[2]);
        const MannWhitneyResult result = mannWhitneyU(x, y);
        expectClose(number(f[3]), result.u, "U", c->line);
        expectPValue(number(f[4]), result.pValue, c->line);
        EXPECT_EQ(methodName(result.method), f[5]) << "method of case line " << c->line;
        exact += result.method == MannWhitneyMethod::Exact;
        const double sizes = static_cast<double>(x.size()) * static_cast<double>(y.size());
        expectClose(number(f[3]) / sizes, varghaDelaneyA12(x, y), "A12", c->line);
    }
    EXPECT_GE(exact, 10u) << "too few cases for the exact distribution";
}

TEST(ScipyOracle, FisherExactTwoSided) {
    const auto cases = casesOf("fisher");
    ASSERT_GE(cases.size(), 100u);
    for (const Case* c : cases) {
        const auto& f = c->fields;
        expectPValue(number(f[5]),
                     fisherExactTwoSided(std::stoull(f[1]), std::stoull(f[2]), std::stoull(f[3]),
                                         std::stoull(f[4])),
                     c->line);
    }
}

TEST(ScipyOracle, HolmAdjustment) {
    const auto cases = casesOf("holm");
    ASSERT_GE(cases.size(), 50u);
    for (const Case* c : cases) {
        const std::vector<double> expected = numbers(c->fields[2]);
        const std::vector<double> adjusted = holmAdjusted(numbers(c->fields[1]));
        ASSERT_EQ(adjusted.size(), expected.size()) << "case line " << c->line;
        for (std::size_t i = 0; i < expected.size(); ++i) {
            expectPValue(expected[i], adjusted[i], c->line);
        }
    }
}

std::vector<std::vector<double>> blocks(const std::string& field) {
    std::vector<std::vector<double>> read;
    std::istringstream list(field);
    for (std::string block; std::getline(list, block, ';');) read.push_back(numbers(block));
    return read;
}

TEST(ScipyOracle, MidRanks) {
    const auto cases = casesOf("ranks");
    ASSERT_GE(cases.size(), 100u);
    for (const Case* c : cases) {
        const std::vector<double> expected = numbers(c->fields[2]);
        const std::vector<double> ranks = midRanks(numbers(c->fields[1]));
        ASSERT_EQ(ranks.size(), expected.size()) << "case line " << c->line;
        for (std::size_t i = 0; i < ranks.size(); ++i)
            expectClose(expected[i], ranks[i], "rank", c->line);
    }
}

TEST(ScipyOracle, AverageRanksAndFriedman) {
    const auto cases = casesOf("friedman");
    ASSERT_GE(cases.size(), 100u);
    std::size_t tested = 0;
    for (const Case* c : cases) {
        const auto& f = c->fields;
        const auto data = blocks(f[1]);
        const std::vector<double> expected = numbers(f[2]);
        const std::vector<double> average = averageRanks(data);
        ASSERT_EQ(average.size(), expected.size()) << "case line " << c->line;
        for (std::size_t i = 0; i < average.size(); ++i)
            expectClose(expected[i], average[i], "average rank", c->line);
        const auto result = friedmanTest(data);
        if (!presentAsExpected(result, f[3], c->line)) continue;
        ++tested;
        expectClose(number(f[3]), result->statistic, "chi-square", c->line);
        expectPValue(number(f[4]), result->pValue, c->line);
    }
    EXPECT_GE(tested, 100u);
}

TEST(ScipyOracle, WilcoxonSignedRank) {
    const auto cases = casesOf("wilcoxon");
    ASSERT_GE(cases.size(), 100u);
    std::size_t exact = 0, asymptotic = 0;
    for (const Case* c : cases) {
        const auto& f = c->fields;
        const auto result = wilcoxonSignedRank(numbers(f[1]));
        if (!presentAsExpected(result, f[2], c->line)) continue;
        EXPECT_EQ(result->nonzero, std::stoull(f[2])) << "case line " << c->line;
        expectClose(number(f[3]), result->rankSumPositive, "R+", c->line);
        expectClose(number(f[4]), result->statistic, "statistic", c->line);
        expectPValue(number(f[5]), result->pValue, c->line);
        EXPECT_EQ(methodName(result->method), f[6]) << "method of case line " << c->line;
        (result->method == WilcoxonMethod::Exact ? exact : asymptotic) += 1;
    }
    EXPECT_GE(exact, 50u);
    EXPECT_GE(asymptotic, 50u);
}

TEST(ScipyOracle, StudentizedRangeQuantileAndCdf) {
    const auto quantiles = casesOf("studentized_range");
    ASSERT_GE(quantiles.size(), 50u);
    for (const Case* c : quantiles) {
        const auto& f = c->fields;
        expectClose(number(f[3]), studentizedRangeQuantile(number(f[2]), std::stoull(f[1])),
                    "quantile", c->line);
    }
    const auto cdfs = casesOf("studentized_range_cdf");
    ASSERT_GE(cdfs.size(), 100u);
    for (const Case* c : cdfs) {
        const auto& f = c->fields;
        expectPValue(number(f[3]), studentizedRangeCdf(number(f[2]), std::stoull(f[1])), c->line);
    }
}

TEST(ScipyOracle, NemenyiCriticalDifference) {
    const auto cases = casesOf("critical_difference");
    ASSERT_GE(cases.size(), 100u);
    for (const Case* c : cases) {
        const auto& f = c->fields;
        expectClose(number(f[4]),
                    nemenyiCriticalDifference(std::stoull(f[1]), std::stoull(f[2]), number(f[3])),
                    "critical difference", c->line);
    }
}

}  // namespace
}  // namespace bench_mpi
