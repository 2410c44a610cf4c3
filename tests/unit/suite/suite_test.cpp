// The suite views against numpy and scipy: suite_cases.py, run by Debian's /usr/bin/python3,
// writes a database of several problem sets and computes every view from its own reading of
// the runs (CTest runs it first: the fixture suite_cases); these tests read the database with
// readSuite and compare, value by value.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "bench_mpi/suite.hpp"

namespace bench_mpi {
namespace {

// The expected values of one suite: each line's fields after the suite's name.
using Lines = std::vector<std::vector<std::string>>;

const std::map<std::string, Lines>& expectedSuites() {
    static const std::map<std::string, Lines> suites = [] {
        std::map<std::string, Lines> read;
        std::ifstream file(BENCH_MPI_SUITE_CASES_EXPECTED);
        if (!file)
            ADD_FAILURE() << BENCH_MPI_SUITE_CASES_EXPECTED
                          << " is missing: the test suite.suite_cases writes it with "
                             "/usr/bin/python3 and python3-scipy (cluster/install-debian-deps.sh)";
        for (std::string line; std::getline(file, line);) {
            std::vector<std::string> fields;
            std::istringstream split(line);
            for (std::string field; std::getline(split, field, '\t');) fields.push_back(field);
            read[fields.at(0)].emplace_back(fields.begin() + 1, fields.end());
        }
        return read;
    }();
    return suites;
}

Lines linesOf(const std::string& suite, const std::string& what) {
    Lines found;
    for (const auto& line : expectedSuites().at(suite))
        if (line.at(0) == what) found.push_back(line);
    return found;
}

std::vector<std::string> listOf(const std::string& text) {
    std::vector<std::string> items;
    std::istringstream split(text);
    for (std::string item; std::getline(split, item, ',');) items.push_back(item);
    return items;
}

double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

void expectSame(double expected, double actual, const std::string& what) {
    if (std::isnan(expected) || std::isinf(expected)) {
        EXPECT_EQ(std::isnan(actual), std::isnan(expected)) << what << ": " << actual;
        if (std::isinf(expected)) {
            EXPECT_EQ(actual, expected) << what;
        }
        return;
    }
    EXPECT_NEAR(actual, expected, 1e-9 * std::max(1.0, std::abs(expected))) << what;
}

std::size_t plannerIndex(const Suite& suite, const std::string& label) {
    for (std::size_t s = 0; s < suite.planners.size(); ++s)
        if (suite.planners[s].label == label) return s;
    throw std::runtime_error("no planner " + label);
}

std::size_t problemIndex(const Suite& suite, const std::string& name) {
    for (std::size_t p = 0; p < suite.problems.size(); ++p)
        if (suite.problems[p] == name) return p;
    throw std::runtime_error("no problem " + name);
}

// Every value of the suite's lines against the suite read from the database.
void expectSuite(const Suite& suite) {
    const std::string& name = suite.name;
    ASSERT_TRUE(expectedSuites().count(name)) << name;
    std::vector<std::string> labels;
    for (const SuitePlanner& planner : suite.planners) labels.push_back(planner.label);
    EXPECT_EQ(labels, listOf(linesOf(name, "planners").at(0).at(1))) << name;
    EXPECT_EQ(suite.problems, listOf(linesOf(name, "problems").at(0).at(1))) << name;
    EXPECT_EQ(suite.rankedProblems.size(), std::stoull(linesOf(name, "ranked").at(0).at(1)));
    EXPECT_EQ(suite.unsolvedByAll, std::stoull(linesOf(name, "unsolved_by_all").at(0).at(1)));

    for (const auto& f : linesOf(name, "cell")) {
        const std::string what = name + " cell " + f[1] + " " + f[2];
        const SuiteCell& cell =
            suite.cells.at(problemIndex(suite, f[1])).at(plannerIndex(suite, f[2]));
        EXPECT_EQ(cell.runs, std::stoull(f[3])) << what;
        EXPECT_EQ(cell.solved, std::stoull(f[4])) << what;
        expectSame(number(f[5]), cell.cost, what + " cost");
        expectSame(number(f[6]), cell.medianSolvedTime, what + " median solved time");
    }
    for (const auto& f : linesOf(name, "planner")) {
        const std::string what = name + " planner " + f[1];
        const SuitePlanner& planner = suite.planners.at(plannerIndex(suite, f[1]));
        EXPECT_EQ(planner.runs, std::stoull(f[2])) << what;
        EXPECT_EQ(planner.solved, std::stoull(f[3])) << what;
        ASSERT_TRUE(planner.success) << what;
        expectSame(number(f[4]), planner.success->low, what + " Wilson low");
        expectSame(number(f[5]), planner.success->high, what + " Wilson high");
        expectSame(number(f[6]), planner.par10, what + " PAR10");
        expectSame(number(f[7]), planner.averageRank, what + " average rank");
    }
    const auto friedman = linesOf(name, "friedman").at(0);
    ASSERT_EQ(suite.friedman.has_value(), friedman[1] != "none") << name;
    if (suite.friedman) {
        expectSame(number(friedman[1]), suite.friedman->statistic, name + " Friedman chi2");
        EXPECT_NEAR(suite.friedman->pValue, number(friedman[2]), 1e-12) << name;
    }
    const auto cd = linesOf(name, "critical_difference").at(0);
    ASSERT_EQ(suite.criticalDifference.has_value(), cd[1] != "none") << name;
    if (suite.criticalDifference)
        expectSame(number(cd[1]), *suite.criticalDifference, name + " CD");

    for (const auto& f : linesOf(name, "best_cost"))
        expectSame(number(f[2]), suite.bestCosts.at(problemIndex(suite, f[1])),
                   name + " best cost");
    for (const auto& f : linesOf(name, "profile"))
        expectSame(number(f[3]), suite.profile.fraction(plannerIndex(suite, f[1]), number(f[2])),
                   name + " profile " + f[1] + " at " + f[2]);
    for (const auto& f : linesOf(name, "solved_by"))
        expectSame(number(f[3]),
                   suite.planners.at(plannerIndex(suite, f[1])).solvedBy.fractionBy(number(f[2])),
                   name + " solved by " + f[2] + ", " + f[1]);
    for (const auto& f : linesOf(name, "optimizing")) {
        const SuitePlanner& planner = suite.planners.at(plannerIndex(suite, f[1]));
        EXPECT_EQ(planner.targetsReachedBy.has_value(), f[2] == "yes") << name << " " << f[1];
        EXPECT_EQ(planner.anytimeCost.empty(), f[2] == "no") << name << " " << f[1];
    }
    for (const auto& f : linesOf(name, "targets_by")) {
        const SuitePlanner& planner = suite.planners.at(plannerIndex(suite, f[1]));
        ASSERT_TRUE(planner.targetsReachedBy) << name << " " << f[1];
        expectSame(number(f[3]), planner.targetsReachedBy->fractionBy(number(f[2])),
                   name + " targets by " + f[2] + ", " + f[1]);
    }
    for (const auto& f : linesOf(name, "anytime")) {
        const SuitePlanner& planner = suite.planners.at(plannerIndex(suite, f[1]));
        const std::size_t i = std::stoull(f[2]);
        ASSERT_LT(i, suite.anytimeTimes.size()) << name;
        expectSame(number(f[3]), suite.anytimeTimes[i], name + " anytime time");
        expectSame(number(f[4]), planner.anytimeCost.at(i),
                   name + " anytime " + f[1] + " at " + f[3]);
    }
    std::vector<std::string> hardest;
    for (const std::size_t p : suite.hardestFirst) hardest.push_back(suite.problems[p]);
    EXPECT_EQ(hardest, listOf(linesOf(name, "hardest_first").at(0).at(1))) << name;

    const auto pairs = linesOf(name, "pair");
    ASSERT_EQ(suite.pairs.size(), pairs.size()) << name;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const auto& f = pairs[i];
        const SuitePair& pair = suite.pairs[i];
        const std::string what = name + " pair " + f[1] + " " + f[2];
        EXPECT_EQ(suite.planners[pair.base].label, f[1]) << what;
        EXPECT_EQ(suite.planners[pair.candidate].label, f[2]) << what;
        EXPECT_EQ(pair.change.better, std::stoull(f[3])) << what;
        EXPECT_EQ(pair.change.worse, std::stoull(f[4])) << what;
        EXPECT_EQ(pair.change.tied, std::stoull(f[5])) << what;
        ASSERT_EQ(pair.change.test.has_value(), f[6] != "none") << what;
        if (pair.change.test) {
            EXPECT_NEAR(pair.change.test->pValue, number(f[6]), 1e-12) << what;
        }
        EXPECT_NEAR(pair.change.adjustedPValue, number(f[7]), 1e-12) << what;
    }
}

const Study& casesStudy() {
    static const Study study = Study::open(BENCH_MPI_SUITE_CASES_DATABASE);
    return study;
}

TEST(Suite, SuitesOfAStudyAreItsProblemSetsAndAllOfIt) {
    const auto suites = suitesOf(casesStudy());
    ASSERT_EQ(suites.size(), 4u);
    EXPECT_EQ(suites[0].name, "maze");
    EXPECT_EQ(suites[0].experiments, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(suites[1].name, "tie");
    EXPECT_EQ(suites[2].name, "solo");
    EXPECT_EQ(suites[3].name, kAllExperiments);
    EXPECT_EQ(suites[3].experiments.size(), casesStudy().experiments().size());
}

TEST(Suite, EverySuiteViewIsScipys) {
    for (const SuiteMembers& members : suitesOf(casesStudy())) {
        SCOPED_TRACE(members.name);
        expectSuite(readSuite(members.name, {{&casesStudy(), members.experiments}}));
    }
}

TEST(Suite, SeveralSuitesInOnePassAreTheSame) {
    for (const Suite& suite : readSuites(casesStudy(), suitesOf(casesStudy()))) {
        SCOPED_TRACE(suite.name);
        expectSuite(suite);
    }
}

TEST(Suite, OneProblemIsASuiteOfOne) {
    const Suite one = readSuite("one", {{&casesStudy(), {0}}});
    expectSuite(one);
    EXPECT_EQ(one.rankedProblems.size(), 1u);
}

TEST(Suite, AnotherAttributeAsTheCost) {
    SuiteOptions options;
    options.costColumn = "best_cost";
    const Suite byCost =
        readSuite("maze by best cost", {{&casesStudy(), {0, 1, 2, 3, 4, 5}}}, options);
    EXPECT_EQ(byCost.costLabel, "best cost");
    expectSuite(byCost);
}

TEST(Suite, TwoSourcesOfTheSameProblemsPoolTheirRuns) {
    // The maze rows given twice, as two databases of the same runs would be: every count
    // doubles, the medians stay.
    const Study& study = casesStudy();
    const std::vector<std::size_t> rows{0, 1, 2, 3, 4, 5};
    const Suite once = readSuite("maze", {{&study, rows}});
    const Suite twice = readSuite("maze", {{&study, rows}, {&study, rows}});
    ASSERT_EQ(twice.problems, once.problems);
    ASSERT_EQ(twice.planners.size(), once.planners.size());
    for (std::size_t s = 0; s < once.planners.size(); ++s) {
        EXPECT_EQ(twice.planners[s].runs, 2 * once.planners[s].runs);
        EXPECT_DOUBLE_EQ(twice.planners[s].par10, once.planners[s].par10);
        EXPECT_EQ(twice.cells[0][s].cost, once.cells[0][s].cost);
    }
}

TEST(Suite, ACostColumnTheRunsLackIsAStudyError) {
    SuiteOptions options;
    options.costColumn = "no_such_column";
    EXPECT_THROW(readSuite("maze", {{&casesStudy(), {0, 1}}}, options), StudyError);
    options.costColumn = "goal_x";  // an experiment parameter, not a run attribute
    EXPECT_THROW(readSuite("maze", {{&casesStudy(), {0, 1}}}, options), StudyError);
}

}  // namespace
}  // namespace bench_mpi
