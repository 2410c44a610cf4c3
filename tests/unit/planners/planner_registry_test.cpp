#include <gtest/gtest.h>

#include <algorithm>

#include <ompl/config.h>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/problem.hpp"
#include "bench_mpi/run.hpp"
#include "bench_mpi/version.hpp"
#include "easy_problems.hpp"

namespace bench_mpi {
namespace {

// Planning under AddressSanitizer is about ten times slower; the Syclop planners' setup alone
// (100,000 free-volume samples) then takes most of a second.
#ifdef BENCH_MPI_SANITIZED_BUILD
constexpr double kPlanningSlowdown = 10;
#else
constexpr double kPlanningSlowdown = 1;
#endif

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
        EXPECT_NE(registry.find(name, PlannerKind::Geometric), nullptr) << name;
    // ...and those OMPL.app cannot reach.
    for (const char* name : {"abitstar", "aitstar", "aps", "informedrrtstar", "sorrtstar",
                             "rrtsharp", "bitrrt", "prrt", "psbl", "rlrt", "birlrt", "qrrt"})
        EXPECT_NE(registry.find(name, PlannerKind::Geometric), nullptr) << name;
    EXPECT_EQ(registry.find("nosuchplanner", PlannerKind::Geometric), nullptr);
    EXPECT_EQ(registry.find("sycloprrt", PlannerKind::Geometric), nullptr);
}

TEST(PlannerRegistry, HoldsOmplAppsControlPlanners) {
    const PlannerRegistry registry = PlannerRegistry::builtin();
    // CFGBenchmark::allocPlanner's control planners: every one of OMPL 1.5.2's but LTLPlanner.
    EXPECT_EQ(registry.names(PlannerKind::Control),
              (std::vector<std::string>{"est", "kpiece", "pdst", "rrt", "sst", "syclopest",
                                        "sycloprrt"}));
    EXPECT_EQ(registry.find("kpiece", PlannerKind::Control)->className, "ompl::control::KPIECE1");
    EXPECT_EQ(registry.find("kpiece", PlannerKind::Geometric)->className,
              "ompl::geometric::KPIECE1");
    EXPECT_EQ(registry.find("rrtconnect", PlannerKind::Control), nullptr);
}

TEST(PlannerRegistry, ListsEveryEntryByNameThenKind) {
    const PlannerRegistry registry = PlannerRegistry::builtin();
    const std::vector<const PlannerEntry*> entries = registry.entries();
    EXPECT_EQ(entries.size(), registry.names(PlannerKind::Geometric).size() +
                                  registry.names(PlannerKind::Control).size());
    const auto rrt = std::find_if(entries.begin(), entries.end(),
                                  [](const PlannerEntry* e) { return e->shortName == "rrt"; });
    ASSERT_NE(rrt, entries.end());
    ASSERT_NE(rrt + 1, entries.end());
    EXPECT_EQ((*rrt)->kind, PlannerKind::Geometric);
    EXPECT_EQ(rrt[1]->shortName, "rrt");
    EXPECT_EQ(rrt[1]->kind, PlannerKind::Control);
    EXPECT_STREQ(kindName(rrt[1]->kind), "control");
}

TEST(PlannerRegistry, RefusesADuplicateNameOfTheSameKind) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    EXPECT_THROW(registry.add(PlannerEntry{"rrt", "x", nullptr}), std::invalid_argument);
    EXPECT_THROW(registry.add(PlannerEntry{"sst", "x", nullptr, PlannerKind::Control}),
                 std::invalid_argument);
    registry.add(PlannerEntry{"rrtconnect", "x", nullptr, PlannerKind::Control});
    EXPECT_EQ(registry.find("rrtconnect", PlannerKind::Control)->className, "x");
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
    request.limits = test::easyRunLimits(3);  // LBTRRT and LazyLBTRRT always run to the limit
    request.seed = 5;
    const RunRecord run = runPlanner(problem, registry, withParams, request);
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "1") << GetParam();
    // OMPL 1.5.2's APS now and then returns a path that fails check() (seen 1 time in 30 in the
    // sanitizer build): its solve() hybridizes through a reference to pdef_->getSolutions()
    // while its planner threads add solutions to the same vector. bench_mpi records what it
    // returned; the test cannot ask more of it.
    if (GetParam() != "aps") {
        EXPECT_EQ(run.properties.at("correct solution BOOLEAN"), "1") << GetParam();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Registry, EachPlanner,
    ::testing::ValuesIn(PlannerRegistry::builtin().names(PlannerKind::Geometric)),
    [](const auto& info) { return info.param; });

class EachControlPlanner : public ::testing::TestWithParam<std::string> {};

// Every control planner builds, takes back every parameter it declares, and finds at least an
// approximate solution for the kinematic car in a second.
TEST_P(EachControlPlanner, BuildsAcceptsItsParametersAndFindsASolution) {
    const test::ScratchDir dir;
    const ExperimentSpec experiment = test::easyControlExperiment(dir, GetParam());
    Problem problem(experiment);
    const PlannerRegistry registry = PlannerRegistry::builtin();
    const auto planner = makePlanner(registry, experiment.planners[0], problem.spaceInformation());
    EXPECT_EQ(planner->getName(),
              registry.find(GetParam(), PlannerKind::Control)->className.substr(15));
    planner->setProblemDefinition(problem.prepare({}));
    planner->setup();
    std::map<std::string, std::string> params;
    planner->params().getParams(params);
    PlannerSpec withParams = experiment.planners[0];
    for (const auto& [name, value] : params)
        withParams.params.push_back(Setting{name, value, {"easy.cfg", 2}});
    EXPECT_NO_THROW(makePlanner(registry, withParams, problem.spaceInformation()));

    RunRequest request;
    request.limits = test::easyRunLimits(1 * kPlanningSlowdown);
    request.seed = 5;
    const RunRecord run = runPlanner(problem, registry, withParams, request);
    const int status = std::stoi(run.properties.at("status ENUM"));
    EXPECT_TRUE(status == 5 || status == 6) << status;  // approximate or exact
    EXPECT_EQ(run.properties.count("solution difference REAL"), 1u);
    EXPECT_EQ(run.properties.at("correct solution BOOLEAN"), "1");
}

INSTANTIATE_TEST_SUITE_P(
    Registry, EachControlPlanner,
    ::testing::ValuesIn(PlannerRegistry::builtin().names(PlannerKind::Control)),
    [](const auto& info) { return info.param; });

// The syclop planners' grid over the position, 16 x 16 x 16 in 3D: they plan for the blimp and
// the quadrotor too.
TEST(ControlPlanners, SyclopPlansInThreeDimensions) {
    const test::ScratchDir dir;
    const PlannerRegistry registry = PlannerRegistry::builtin();
    for (const auto& [planner, system] :
         {std::pair{"sycloprrt", ControlSystem::Blimp}, {"syclopest", ControlSystem::Quadrotor}}) {
        SCOPED_TRACE(planner);
        const ExperimentSpec experiment = test::easyControlExperiment(dir, planner, system);
        Problem problem(experiment);
        RunRequest request;
        // Room for a loaded machine: under the sanitizers and a load of 6, 5 s once left
        // SyclopEST a single state.
        request.limits = test::easyRunLimits(2 * kPlanningSlowdown);
        const RunRecord run = runPlanner(problem, registry, experiment.planners[0], request);
        EXPECT_EQ(run.properties.count("solution difference REAL"), 1u);
        EXPECT_GT(std::stoi(run.properties.at("graph states INTEGER")), 1);
    }
}

TEST(MakePlanner, AGeometricPlannerOnAControlProblemIsAnError) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easyControlExperiment(dir, "rrtconnect");
    experiment.planners[0].where = {"job.cfg", 12};
    Problem problem(experiment);
    try {
        makePlanner(PlannerRegistry::builtin(), experiment.planners[0], problem.spaceInformation());
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "job.cfg:12: planner 'rrtconnect' is a geometric planner, but this is a "
                  "kinodynamic (control =) problem; known control planners: est, kpiece, pdst, "
                  "rrt, sst, syclopest, sycloprrt");
    }
}

TEST(MakePlanner, AControlPlannerOnAGeometricProblemIsAnError) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, "syclopest");
    experiment.planners[0].where = {"job.cfg", 4};
    Problem problem(experiment);
    try {
        makePlanner(PlannerRegistry::builtin(), experiment.planners[0], problem.spaceInformation());
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("job.cfg:4: planner 'syclopest' is a control "
                                              "planner, but this is a geometric (no control =) "
                                              "problem; known geometric planners: abitstar, ",
                                              0),
                  0u)
            << e.what();
    }
}

TEST(MakePlanner, SharedNamesPickThePlannerOfTheProblemsKind) {
    const test::ScratchDir dir;
    const PlannerRegistry registry = PlannerRegistry::builtin();
    Problem geometric(test::easySE2Experiment(dir, "kpiece"));
    Problem control(test::easyControlExperiment(dir, "kpiece"));
    PlannerSpec kpiece;
    kpiece.shortName = "kpiece";
    // Geometric KPIECE1 declares range; the control one does not.
    EXPECT_TRUE(
        makePlanner(registry, kpiece, geometric.spaceInformation())->params().hasParam("range"));
    EXPECT_FALSE(
        makePlanner(registry, kpiece, control.spaceInformation())->params().hasParam("range"));
}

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

// The planners of OMPL releases after 1.5.2, as their tags ship them: registered where the OMPL
// in use has them, else an error at the job's line naming the release that has them.
struct LaterPlannerCase {
    std::string shortName;
    std::string className;
    int since;  // OMPL_VERSION_VALUE
};

void PrintTo(const LaterPlannerCase& later, std::ostream* out) { *out << later.shortName; }

class LaterPlanners : public ::testing::TestWithParam<LaterPlannerCase> {};

TEST_P(LaterPlanners, AreRegisteredFromTheReleaseThatBroughtThem) {
    const LaterPlannerCase& later = GetParam();
    const std::string release = "OMPL " + std::to_string(later.since / 1000000) + "." +
                                std::to_string(later.since / 1000 % 1000) + "." +
                                std::to_string(later.since % 1000);
    const PlannerRegistry registry = PlannerRegistry::builtin();
    const PlannerEntry* entry = registry.find(later.shortName, PlannerKind::Geometric);
    if (OMPL_VERSION_VALUE >= later.since) {
        ASSERT_NE(entry, nullptr);
        EXPECT_EQ(entry->className, later.className);
        EXPECT_EQ(entry->origin, release);
        return;
    }
    EXPECT_EQ(entry, nullptr);
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, later.shortName);
    experiment.planners[0].where = {"job.cfg", 6};
    Problem problem(experiment);
    try {
        makePlanner(registry, experiment.planners[0], problem.spaceInformation());
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "job.cfg:6: planner '" + later.shortName + "' (" + later.className + ", " +
                      release +
                      ") is not in OMPL " BENCH_MPI_OMPL_VERSION
                      ", which this bench_mpi is built against; build it against " +
                      release + " or later (docs/install.md)");
    }
}

INSTANTIATE_TEST_SUITE_P(
    Releases, LaterPlanners,
    ::testing::Values(LaterPlannerCase{"qrrtstar", "ompl::multilevel::QRRTStar", 1006000},
                      LaterPlannerCase{"qmp", "ompl::multilevel::QMP", 1006000},
                      LaterPlannerCase{"qmpstar", "ompl::multilevel::QMPStar", 1006000},
                      LaterPlannerCase{"eitstar", "ompl::geometric::EITstar", 1007000},
                      LaterPlannerCase{"eirmstar", "ompl::geometric::EIRMstar", 1007000},
                      LaterPlannerCase{"aorrtc", "ompl::geometric::AORRTC", 2000000},
                      LaterPlannerCase{"atrrt", "ompl::geometric::ATRRT", 2000000},
                      LaterPlannerCase{"blitstar", "ompl::geometric::BLITstar", 2000000},
                      LaterPlannerCase{"trrtstar", "ompl::geometric::TRRTstar", 2000000}),
    [](const auto& info) { return info.param.shortName; });

// Every registered planner, destroyed before setup: what a job's rejected parameter value does.
TEST(MakePlanner, ARejectedValueOfAnyPlannerIsAnError) {
    const test::ScratchDir dir;
    Problem problem(test::easySE2Experiment(dir, "rrt"));
    const PlannerRegistry registry = PlannerRegistry::builtin();
    for (const std::string& name : registry.names(PlannerKind::Geometric)) {
        PlannerSpec spec;
        spec.shortName = name;
        spec.params.push_back({"no_such_parameter", "1", {"job.cfg", 3}});
        EXPECT_THROW(makePlanner(registry, spec, problem.spaceInformation()), JobError) << name;
    }
}

TEST(PlannerRegistry, QrrtIsTheClassOfTheOmplInUse) {
    const PlannerRegistry registry = PlannerRegistry::builtin();
    const PlannerEntry* qrrt = registry.find("qrrt", PlannerKind::Geometric);
    ASSERT_NE(qrrt, nullptr);
    EXPECT_EQ(qrrt->className,
              OMPL_VERSION_VALUE >= 1006000 ? "ompl::multilevel::QRRT" : "ompl::geometric::QRRT");
    EXPECT_EQ(qrrt->origin, "OMPL 1.5.2");
}

TEST(PlannerRegistry, ThoseOfEveryOmplComeFromTheOldest) {
    const PlannerRegistry registry = PlannerRegistry::builtin();
    EXPECT_EQ(registry.find("rrtconnect", PlannerKind::Geometric)->origin, "OMPL 1.5.2");
    EXPECT_EQ(registry.find("sycloprrt", PlannerKind::Control)->origin, "OMPL 1.5.2");
}

// Planners no job can use, whatever the OMPL: the error says why.
TEST(MakePlanner, APlannerNoProblemCanFeedIsAnErrorSayingWhy) {
    const test::ScratchDir dir;
    ExperimentSpec control = test::easyControlExperiment(dir, "hysst");
    control.planners[0].where = {"job.cfg", 8};
    Problem controlProblem(control);
    try {
        makePlanner(PlannerRegistry::builtin(), control.planners[0],
                    controlProblem.spaceInformation());
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "job.cfg:8: planner 'hysst' (ompl::control::HySST, OMPL 2.0.0) plans hybrid "
                  "systems: it needs jump and flow sets and maps, which no kinodynamic "
                  "(control =) problem of bench_mpi defines");
    }
    ExperimentSpec geometric = test::easySE2Experiment(dir, "strrtstar");
    Problem geometricProblem(geometric);
    EXPECT_THROW(makePlanner(PlannerRegistry::builtin(), geometric.planners[0],
                             geometricProblem.spaceInformation()),
                 JobError);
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

// The planner instances of a job whose [planner] section (line 13) holds `lines` (from line 14 on).
std::vector<PlannerSpec> sweptPlanners(const std::string& lines) {
    const std::string job =
        "[problem]\nrobot = robot.obj\nstart.x = -5\nstart.y = 0\nstart.theta = 0\n"
        "goal.x = 5\ngoal.y = 0\ngoal.theta = 0\n"
        "[benchmark]\ntime_limit = 1\nmem_limit = 100\nrun_count = 1\n[planner]\n" +
        lines;
    return parseJob(job, "job.cfg").experiments.at(0).planners;
}

TEST(MakePlanner, SweptInstancesAreNamedByTheirValues) {
    const test::ScratchDir dir;
    Problem problem(test::easySE2Experiment(dir, "rrt"));
    const auto planners = sweptPlanners(
        "rrt.range = sweep(2, 4)\nrrt.goal_bias = sweep(0.05 .. 0.1 step 0.05)\n"
        "rrtconnect.name = Fast\nrrtconnect.range = sweep(1, 2)\nest =\n");
    std::vector<std::string> names, ranges;
    for (const PlannerSpec& spec : planners) {
        const auto planner =
            makePlanner(PlannerRegistry::builtin(), spec, problem.spaceInformation());
        names.push_back(planner->getName());
        ranges.push_back(planner->params()["range"].getValue());
    }
    EXPECT_EQ(names, (std::vector<std::string>{
                         "EST", "RRT range=2 goal_bias=0.05", "RRT range=2 goal_bias=0.1",
                         "RRT range=4 goal_bias=0.05", "RRT range=4 goal_bias=0.1", "Fast range=1",
                         "Fast range=2"}));
    EXPECT_EQ(ranges[1], "2");
    EXPECT_EQ(ranges[4], "4");
    EXPECT_EQ(ranges[6], "2");
}

TEST(MakePlanner, EverySweptValueIsChecked) {
    const test::ScratchDir dir;
    Problem problem(test::easySE2Experiment(dir, "rrt"));
    const PlannerRegistry& registry = PlannerRegistry::builtin();
    const auto undeclared = sweptPlanners("rrtconnect.goal_bias = sweep(0.1, 0.2)\n");
    ASSERT_EQ(undeclared.size(), 2u);
    for (const PlannerSpec& spec : undeclared) {
        try {
            makePlanner(registry, spec, problem.spaceInformation());
            FAIL() << "no error";
        } catch (const JobError& e) {
            EXPECT_EQ(std::string(e.what()),
                      "job.cfg:14: planner 'rrtconnect' has no parameter 'goal_bias'; it "
                      "declares: intermediate_states, range");
        }
    }
    const auto rejected = sweptPlanners("rrt.range = sweep(1, lots)\n");
    ASSERT_EQ(rejected.size(), 2u);
    EXPECT_NO_THROW(makePlanner(registry, rejected[0], problem.spaceInformation()));
    try {
        makePlanner(registry, rejected[1], problem.spaceInformation());
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(
            std::string(e.what()).rfind("job.cfg:14: planner 'rrt' rejects range = 'lots'", 0), 0u)
            << e.what();
    }
}

}  // namespace
}  // namespace bench_mpi
