// Study::sweeps: the sweeps found in experiments' parameters and planners' names, and each swept
// value's runs pooled, checked against scipy: sweep_cases.py, run by Debian's /usr/bin/python3,
// makes the database and writes scipy's median, its interval and the Wilson interval of each
// value's runs (CTest runs it first: the fixture study_sweep_cases).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "bench_mpi/statistics.hpp"
#include "bench_mpi/study.hpp"

namespace bench_mpi {
namespace {

struct Expected {
    std::uint64_t runs = 0;
    std::optional<double> median, low, high;
    std::uint64_t successes = 0, withSolved = 0;
    std::optional<double> wilsonLow, wilsonHigh;
};
using PointKey = std::tuple<std::string, std::string, std::string, double>;  // source, key, line, x

std::optional<double> numberOrNone(const std::string& text) {
    if (text == "none") return std::nullopt;
    return std::stod(text);
}

std::map<PointKey, Expected> expectedPoints() {
    std::ifstream file(BENCH_MPI_SWEEP_CASES_EXPECTED);
    if (!file)
        ADD_FAILURE() << BENCH_MPI_SWEEP_CASES_EXPECTED
                      << " is missing: the test study.sweep_cases writes it with /usr/bin/python3 "
                         "and python3-scipy (cluster/install-debian-deps.sh)";
    std::map<PointKey, Expected> points;
    for (std::string line; std::getline(file, line);) {
        std::vector<std::string> f;
        std::stringstream fields(line);
        for (std::string field; std::getline(fields, field, '\t');) f.push_back(field);
        if (f.size() != 12) {
            ADD_FAILURE() << "not a case: " << line;
            continue;
        }
        points[{f[0], f[1], f[2], std::stod(f[3])}] = {
            std::stoull(f[4]), numberOrNone(f[5]), numberOrNone(f[6]),  numberOrNone(f[7]),
            std::stoull(f[8]), std::stoull(f[9]),  numberOrNone(f[10]), numberOrNone(f[11])};
    }
    return points;
}

void expectSame(const std::optional<double>& ours, const std::optional<double>& scipy,
                const std::string& what) {
    ASSERT_EQ(ours.has_value(), scipy.has_value()) << what;
    if (ours) {
        EXPECT_NEAR(*ours, *scipy, 1e-9 * std::max(1.0, std::abs(*scipy))) << what;
    }
}

// The study's run groups (time, solved) and the sweeps among these rows.
struct Found {
    std::vector<RunGroup> groups;
    std::vector<StudySweep> sweeps;
};
Found sweepsOf(const Study& study, const std::vector<std::size_t>& rows) {
    Found found{study.runGroups({"time", "solved"}), {}};
    std::vector<const RunGroup*> groups;
    for (const RunGroup& group : found.groups) groups.push_back(&group);
    found.sweeps = study.sweeps(rows, groups);
    return found;
}

std::vector<std::size_t> allRows(const Study& study) {
    std::vector<std::size_t> rows(study.experiments().size());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
    return rows;
}

std::vector<std::string> lineNames(const StudySweep& sweep) {
    std::vector<std::string> names;
    for (const SweepLine& line : sweep.lines) names.push_back(line.name);
    return names;
}

TEST(StudySweeps, FindsNumericParametersAndPlannerKeysWithTwoValues) {
    const Study study = Study::open(BENCH_MPI_SWEEP_CASES_DATABASE);
    const Found found = sweepsOf(study, allRows(study));
    // constant (one value), world (text), goal_theta (one value) and goal_bias (one value)
    // are not sweeps; KPIECE1's range=wide is not a number.
    ASSERT_EQ(found.sweeps.size(), 3u);
    const StudySweep& count = found.sweeps[0];
    EXPECT_EQ(count.source, SweepSource::ExperimentParameter);
    EXPECT_EQ(count.key, "count");
    EXPECT_EQ(count.pooledOver, (std::vector<std::string>{"passage", "world"}));
    const StudySweep& passage = found.sweeps[1];
    EXPECT_EQ(passage.key, "passage");
    EXPECT_EQ(passage.pooledOver, std::vector<std::string>{"count"});  // world goes with it
    EXPECT_EQ(lineNames(passage),
              (std::vector<std::string>{"RRT range=2", "RRT range=4", "RRT range=8",
                                        "RRT goal_bias=0.05 range=4", "RRT fast",
                                        "KPIECE1 range=wide", "RRTConnect"}));
    ASSERT_EQ(passage.lines[0].points.size(), 3u);
    EXPECT_EQ(passage.lines[0].points[0].value, 1.5);
    EXPECT_EQ(passage.lines[0].points[2].value, 3);
    const StudySweep& range = found.sweeps[2];
    EXPECT_EQ(range.source, SweepSource::PlannerName);
    EXPECT_EQ(range.key, "range");
    EXPECT_TRUE(range.pooledOver.empty());
    EXPECT_EQ(lineNames(range), (std::vector<std::string>{"RRT", "RRT goal_bias=0.05"}));
}

TEST(StudySweeps, PoolsEachValuesRunsAsScipyCountsThem) {
    const Study study = Study::open(BENCH_MPI_SWEEP_CASES_DATABASE);
    const Found found = sweepsOf(study, allRows(study));
    const auto expected = expectedPoints();
    ASSERT_FALSE(expected.empty());
    std::size_t compared = 0;
    for (const StudySweep& sweep : found.sweeps)
        for (const SweepLine& line : sweep.lines)
            for (const SweepPoint& point : line.points) {
                const std::string source =
                    sweep.source == SweepSource::PlannerName ? "planner" : "parameter";
                const std::string what = source + " " + sweep.key + ", " + line.name + " at " +
                                         std::to_string(point.value);
                const auto scipy = expected.find({source, sweep.key, line.name, point.value});
                ASSERT_NE(scipy, expected.end()) << "not in scipy's cases: " << what;
                ++compared;
                EXPECT_EQ(point.runs, scipy->second.runs) << what;
                const auto median = medianWithInterval(point.attributes[0].values);
                expectSame(median ? std::optional(median->median) : std::nullopt,
                           scipy->second.median, what + ": median");
                std::optional<double> low, high;
                if (median && median->interval) {
                    low = median->interval->low;
                    high = median->interval->high;
                }
                expectSame(low, scipy->second.low, what + ": median's interval");
                expectSame(high, scipy->second.high, what + ": median's interval");
                std::uint64_t successes = 0, withSolved = 0;
                for (const ValueCount& count : point.attributes[1].counts) {
                    withSolved += count.count;
                    if (count.value == 1) successes += count.count;
                }
                EXPECT_EQ(successes, scipy->second.successes) << what;
                EXPECT_EQ(withSolved, scipy->second.withSolved) << what;
                const auto wilson = wilsonInterval(successes, withSolved);
                expectSame(wilson ? std::optional(wilson->low) : std::nullopt,
                           scipy->second.wilsonLow, what + ": Wilson interval");
                expectSame(wilson ? std::optional(wilson->high) : std::nullopt,
                           scipy->second.wilsonHigh, what + ": Wilson interval");
            }
    EXPECT_EQ(compared, expected.size());
}

TEST(StudySweeps, LooksOnlyAtTheRowsAskedFor) {
    const Study study = Study::open(BENCH_MPI_SWEEP_CASES_DATABASE);
    // The two experiments of passage 1.5: count sweeps there (nothing pooled), passage not.
    const Found two = sweepsOf(study, {0, 1});
    ASSERT_EQ(two.sweeps.size(), 2u);
    EXPECT_EQ(two.sweeps[0].key, "count");
    EXPECT_TRUE(two.sweeps[0].pooledOver.empty());
    EXPECT_EQ(two.sweeps[1].key, "range");
    // One experiment: only the planners' sweep.
    const Found one = sweepsOf(study, {2});
    ASSERT_EQ(one.sweeps.size(), 1u);
    EXPECT_EQ(one.sweeps[0].lines[0].points[0].runs + one.sweeps[0].lines[0].points[1].runs +
                  one.sweeps[0].lines[0].points[2].runs,
              [&] {
                  std::uint64_t runs = 0;
                  for (const RunGroup& group : one.groups)
                      if (group.experiment == 2 && group.planner < 3) runs += group.runs;
                  return runs;
              }());
    // Rows without runs: nothing.
    EXPECT_TRUE(sweepsOf(study, {6, 7, 8}).sweeps.empty());
}

TEST(StudySweeps, ReadsTheValuesInExperimentAndPlannerNames) {
    const Study study = Study::open(BENCH_MPI_SWEEP_CASES_DATABASE);
    const auto& experiments = study.experiments();
    ASSERT_EQ(experiments.size(), 9u);
    EXPECT_EQ(experiments[0].baseName, "narrow");          // narrow_passage=1.5_count=1
    EXPECT_EQ(experiments[6].baseName, "my_world");        // no "=": not a sweep's value
    EXPECT_EQ(experiments[7].baseName, "lone_passage=2");  // its passage is NULL
    EXPECT_EQ(experiments[8].baseName, "turn");            // goal.theta is goal_theta
    const auto& planners = study.planners();
    ASSERT_EQ(planners.size(), 7u);
    EXPECT_EQ(planners[3].sweepBase, "RRT");
    EXPECT_EQ(planners[3].sweptValues, (std::vector<std::pair<std::string, std::string>>{
                                           {"goal_bias", "0.05"}, {"range", "4"}}));
    EXPECT_EQ(planners[4].sweepBase, "RRT fast");  // "fast" is no key=value
    EXPECT_TRUE(planners[4].sweptValues.empty());
    EXPECT_EQ(planners[5].sweepBase, "KPIECE1");
    EXPECT_EQ(planners[6].sweepBase, "RRTConnect");
    EXPECT_TRUE(planners[6].sweptValues.empty());
}

}  // namespace
}  // namespace bench_mpi
