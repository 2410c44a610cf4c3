#include <gtest/gtest.h>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/problem.hpp"
#include "bench_mpi/run.hpp"
#include "easy_problems.hpp"

namespace bench_mpi {
namespace {

TEST(PlannerRegistry, HoldsEveryOmplAppShortName) {
    const PlannerRegistry registry = PlannerRegistry::builtin();
    // OMPL.app 1.5.2's KNOWN_PLANNERS, minus the control-only syclop planners.
    for (const char* name : {"rrtconnect", "lazyrrt",    "lazyprm",     "kpiece",
                             "bkpiece",    "lbkpiece",   "est",         "biest",
                             "projest",    "sbl",        "prm",         "rrt",
                             "bitstar",    "rrtxstatic", "stride",      "pdst",
                             "rrtstar",    "prmstar",    "lazyprmstar", "spars",
                             "spars2",     "sst",        "lbtrrt",      "lazylbtrrt",
                             "trrt",       "fmt",        "bfmt",        "anytimepathshortening",
                             "cforest"})
        EXPECT_NE(registry.find(name), nullptr) << name;
    // ...and those OMPL.app cannot reach.
    for (const char* name : {"abitstar", "aitstar", "aps", "informedrrtstar", "sorrtstar",
                             "rrtsharp", "bitrrt", "prrt", "psbl", "rlrt", "birlrt", "qrrt"})
        EXPECT_NE(registry.find(name), nullptr) << name;
    EXPECT_EQ(registry.find("nosuchplanner"), nullptr);
}

TEST(PlannerRegistry, RefusesADuplicateName) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    EXPECT_THROW(registry.add(PlannerEntry{"rrt", "x", nullptr}), std::invalid_argument);
}

class EachPlanner : public ::testing::TestWithParam<std::string> {};

// Every registered name builds, takes back every parameter it declares at its current value,
// and solves an easy problem.
TEST_P(EachPlanner, BuildsAcceptsItsParametersAndSolvesAnEasyProblem) {
    const test::ScratchDir dir;
    const ExperimentSpec experiment = test::easySE2Experiment(dir, GetParam());
    Problem problem(experiment);
    const PlannerRegistry registry = PlannerRegistry::builtin();

    // The values a set-up planner reports (before setup, PRM reports 0 neighbours, say).
    const auto planner = makePlanner(registry, experiment.planners[0], problem.spaceInformation());
    planner->setProblemDefinition(problem.prepare({}));
    planner->setup();
    std::map<std::string, std::string> params;
    planner->params().getParams(params);
    PlannerSpec withParams = experiment.planners[0];
    for (const auto& [name, value] : params) {
        // CForest and APS list sub-planners as text they cannot parse back, and OMPL's own
        // number parser refuses the "inf" it prints for TRRT's cost_threshold.
        if (name == "planners" || value == "inf") continue;
        withParams.params.push_back(Setting{name, value, {"easy.cfg", 2}});
    }
    EXPECT_NO_THROW(makePlanner(registry, withParams, problem.spaceInformation()));

    RunRequest request;
    request.timeLimit = 3;  // LBTRRT and LazyLBTRRT always run to the limit
    request.seed = 5;
    const RunRecord run = runPlanner(problem, registry, withParams, request);
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "1") << GetParam();
    EXPECT_EQ(run.properties.at("correct solution BOOLEAN"), "1") << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Registry, EachPlanner,
                         ::testing::ValuesIn(PlannerRegistry::builtin().names()),
                         [](const auto& info) { return info.param; });

TEST(MakePlanner, UnknownPlannerNamesTheLineAndListsKnownOnes) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, "rrtconect");
    experiment.planners[0].where = {"job.cfg", 7};
    Problem problem(experiment);
    try {
        makePlanner(PlannerRegistry::builtin(), experiment.planners[0], problem.spaceInformation());
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("job.cfg:7: unknown planner 'rrtconect'", 0), 0u)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("rrtconnect"), std::string::npos);
    }
}

TEST(MakePlanner, UndeclaredParameterListsTheDeclaredOnes) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, "rrtconnect");
    experiment.planners[0].params.push_back({"goal_bias", "0.1", {"job.cfg", 9}});
    Problem problem(experiment);
    try {
        makePlanner(PlannerRegistry::builtin(), experiment.planners[0], problem.spaceInformation());
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "job.cfg:9: planner 'rrtconnect' has no parameter 'goal_bias'; it declares: "
                  "intermediate_states, range");
    }
}

TEST(MakePlanner, RejectedValueIsAnError) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, "rrt");
    experiment.planners[0].params.push_back({"goal_bias", "lots", {"job.cfg", 4}});
    Problem problem(experiment);
    EXPECT_THROW(
        makePlanner(PlannerRegistry::builtin(), experiment.planners[0], problem.spaceInformation()),
        JobError);
}

TEST(MakePlanner, NameAndParametersAreApplied) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, "rrt");
    experiment.planners[0].name = Setting{"name", "RRT fast", {"job.cfg", 3}};
    experiment.planners[0].params.push_back({"range", "2.5", {"job.cfg", 4}});
    Problem problem(experiment);
    const auto planner =
        makePlanner(PlannerRegistry::builtin(), experiment.planners[0], problem.spaceInformation());
    EXPECT_EQ(planner->getName(), "RRT fast");
    EXPECT_EQ(planner->params()["range"].getValue(), "2.5");
}

}  // namespace
}  // namespace bench_mpi
