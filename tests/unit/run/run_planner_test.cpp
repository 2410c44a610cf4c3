#include <gtest/gtest.h>

#include <set>

#include <ompl/base/Planner.h>

#include "bench_mpi/run.hpp"
#include "easy_problems.hpp"

namespace bench_mpi {
namespace {

RunRecord runOnce(const ExperimentSpec& experiment, RunRequest request,
                  const PlannerRegistry& registry = PlannerRegistry::builtin()) {
    Problem problem(experiment);
    return runPlanner(problem, registry, experiment.planners[0], request);
}

TEST(RunPlanner, SolvedRunHasOmplsPropertiesWithTheirTypes) {
    const test::ScratchDir dir;
    RunRequest request;
    request.limits = test::easyRunLimits(5);
    request.taskId = 17;
    request.seed = 99;
    const RunRecord run = runOnce(test::easySE2Experiment(dir, "rrtconnect"), request);
    // OMPL 1.5.2 Benchmark's geometric properties with simplification (spec 3.3), RRTConnect's
    // PlannerData property, and bench_mpi's task id and seed.
    const std::set<std::string> expected = {"approx goal distance REAL",
                                            "approximate solution BOOLEAN",
                                            "correct solution BOOLEAN",
                                            "correct solution strict BOOLEAN",
                                            "graph motions INTEGER",
                                            "graph states INTEGER",
                                            "memory REAL",
                                            "run seed INTEGER",
                                            "simplification time REAL",
                                            "simplified correct solution BOOLEAN",
                                            "simplified correct solution strict BOOLEAN",
                                            "simplified solution clearance REAL",
                                            "simplified solution length REAL",
                                            "simplified solution segments INTEGER",
                                            "simplified solution smoothness REAL",
                                            "solution clearance REAL",
                                            "solution difference REAL",
                                            "solution length REAL",
                                            "solution segments INTEGER",
                                            "solution smoothness REAL",
                                            "solved BOOLEAN",
                                            "status ENUM",
                                            "task id INTEGER",
                                            "termination ENUM",
                                            "time REAL",
                                            "valid segment fraction REAL"};
    EXPECT_EQ(test::keysOf(run.properties), expected);
    EXPECT_EQ(run.taskId, 17u);
    EXPECT_EQ(run.properties.at("task id INTEGER"), "17");
    EXPECT_EQ(run.properties.at("run seed INTEGER"), "99");
    EXPECT_EQ(run.properties.at("status ENUM"), "6");  // exact solution
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "1");
    EXPECT_EQ(run.properties.at("approximate solution BOOLEAN"), "0");
    // Simplification never lengthens the path; the straight line is 10 long.
    const double length = std::stod(run.properties.at("solution length REAL"));
    const double simplified = std::stod(run.properties.at("simplified solution length REAL"));
    EXPECT_GE(length, 10.0 - 1e-9);
    EXPECT_LE(simplified, length + 1e-9);
    EXPECT_TRUE(run.progressNames.empty());  // RRTConnect reports no progress
}

TEST(RunPlanner, WithoutSimplifyThereAreNoSimplifiedProperties) {
    const test::ScratchDir dir;
    RunRequest request;
    request.limits = test::easyRunLimits(5);
    request.simplify = false;
    const RunRecord run = runOnce(test::easySE2Experiment(dir), request);
    EXPECT_EQ(run.properties.count("simplification time REAL"), 0u);
    EXPECT_EQ(run.properties.count("simplified solution length REAL"), 0u);
    EXPECT_EQ(run.properties.count("solution length REAL"), 1u);
}

TEST(RunPlanner, UnsolvableRunTimesOutNoSoonerThanItsLimitWithoutSolutionProperties) {
    const test::ScratchDir dir;
    RunRequest request;
    request.limits = test::easyRunLimits(0.3);
    // SBL keeps no approximate solution (RRTConnect, RRT and PRM would report one).
    const RunRecord run = runOnce(test::unsolvableSE2Experiment(dir, "sbl"), request);
    EXPECT_EQ(run.properties.at("status ENUM"), "4");  // timeout
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "0");
    EXPECT_EQ(run.properties.count("solution length REAL"), 0u);
    // Never before the limit. How soon after it (the limit is checked on every termination-
    // condition call, not every 0.1 s as in OMPL) depends on the machine's load:
    // perf_time_limit_overshoot prints it.
    EXPECT_GE(std::stod(run.properties.at("time REAL")), 0.3);
}

TEST(RunPlanner, ApproximateSolutionIsRecordedButNotSolved) {
    const test::ScratchDir dir;
    RunRequest request;
    request.limits = test::easyRunLimits(0.2);
    // RRT keeps the state nearest the unreachable goal as an approximate solution.
    const RunRecord run = runOnce(test::unsolvableSE2Experiment(dir, "rrt"), request);
    EXPECT_EQ(run.properties.at("status ENUM"), "5");
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "0");
    EXPECT_EQ(run.properties.at("approximate solution BOOLEAN"), "1");
    EXPECT_GT(std::stod(run.properties.at("solution difference REAL")), 0.4);
    EXPECT_EQ(run.properties.count("solution length REAL"), 1u);
}

TEST(RunPlanner, TheSeedReproducesARunAndOtherSeedsDiffer) {
    const test::ScratchDir dir;
    const ExperimentSpec experiment = test::easySE2Experiment(dir, "rrtconnect");
    Problem problem(experiment);
    const PlannerRegistry registry = PlannerRegistry::builtin();
    auto run = [&](std::uint32_t seed) {
        RunRequest request;
        request.limits = test::easyRunLimits(5);
        request.seed = seed;
        const RunRecord record = runPlanner(problem, registry, experiment.planners[0], request);
        return record.properties.at("graph states INTEGER") + " " +
               record.properties.at("solution length REAL") + " " +
               record.properties.at("simplified solution length REAL");
    };
    const std::string first = run(1234);
    run(777);  // something in between must not matter
    EXPECT_EQ(run(1234), first);
    std::set<std::string> distinct;
    for (std::uint32_t seed = 1; seed <= 5; ++seed) distinct.insert(run(seed));
    EXPECT_GT(distinct.size(), 1u);
}

TEST(RunPlanner, OptimizingPlannerRecordsProgressSamples) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, "rrtstar");
    experiment.problem.objectiveThreshold = 0;  // never satisfied: runs to the limit
    RunRequest request;
    request.limits = test::easyRunLimits(0.5);
    request.progressInterval = 0.1;
    const RunRecord run = runOnce(experiment, request);
    EXPECT_EQ(run.progressNames,
              (std::vector<std::string>{"best cost REAL", "iterations INTEGER", "time REAL"}));
    // Samples at 0.1, 0.2, 0.3, 0.4 (and perhaps 0.5) s.
    ASSERT_GE(run.progress.size(), 4u);
    ASSERT_LE(run.progress.size(), 5u);
    for (const auto& sample : run.progress) ASSERT_EQ(sample.size(), 3u);
    EXPECT_NEAR(std::stod(run.progress[0][2]), 0.1, 0.02);
    // The final progress values are also run properties (PlannerData), as in OMPL.
    EXPECT_EQ(run.properties.count("best cost REAL"), 1u);
    EXPECT_EQ(run.properties.count("iterations INTEGER"), 1u);
    EXPECT_EQ(run.properties.at("status ENUM"), "6");
}

// A planner whose solve() throws, registered like a user's planner.
class ThrowingPlanner : public ompl::base::Planner {
  public:
    explicit ThrowingPlanner(const ompl::base::SpaceInformationPtr& si) : Planner(si, "Throwing") {}
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition&) override {
        throw std::runtime_error("planner bug");
    }
};

TEST(RunPlanner, APlannerThatThrowsEndsAsCrash) {
    const test::ScratchDir dir;
    PlannerRegistry registry = PlannerRegistry::builtin();
    registry.add(
        {"throwing", "test::ThrowingPlanner", [](const ompl::base::SpaceInformationPtr& si) {
             return std::make_shared<ThrowingPlanner>(si);
         }});
    const RunRecord run = runOnce(test::easySE2Experiment(dir, "throwing"), RunRequest{}, registry);
    EXPECT_EQ(run.properties.at("status ENUM"), "7");
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "0");
}

TEST(RunPlanner, SavesTheSolutionPathWhenAsked) {
    const test::ScratchDir dir;
    RunRequest request;
    request.limits = test::easyRunLimits(5);
    request.savePaths = SavePaths::All;
    const RunRecord run = runOnce(test::easySE2Experiment(dir), request);
    ASSERT_FALSE(run.pathText.empty());
    // printAsMatrix: "x y yaw " lines; the first is the start, the last the goal.
    EXPECT_EQ(run.pathText.substr(0, run.pathText.find('\n')), "-5 0 0 ");
    EXPECT_NEAR(run.pathCost, std::stod(run.properties.at("simplified solution length REAL")),
                1e-3);
}

TEST(DescribeExperiment, NamesPlannersAsOmplLogsThem) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, "bitstar");
    PlannerSpec rrt;
    rrt.shortName = "rrt";
    rrt.name = Setting{"name", "MyRRT", {}};
    experiment.planners.push_back(rrt);
    Problem problem(experiment);
    const ExperimentSetupRecord setup = describeExperiment(problem, PlannerRegistry::builtin(), 3);
    EXPECT_EQ(setup.experiment, 3u);
    ASSERT_EQ(setup.planners.size(), 2u);
    EXPECT_EQ(setup.planners[0].name, "geometric_kBITstar");  // renamed by its setup()
    EXPECT_EQ(setup.planners[1].name, "geometric_MyRRT");
    // Common properties: the planner's parameters and the SpaceInformation's.
    EXPECT_EQ(setup.planners[1].commonProperties.count("goal_bias"), 1u);
    EXPECT_EQ(setup.planners[1].commonProperties.at("longest_valid_segment_fraction"), "0.01");
    EXPECT_NE(setup.setupText.find("Properties of benchmarked planners:"), std::string::npos);
    EXPECT_EQ(setup.setupText.back(), '\n');
}

// What addPlannerProperties makes of a planner's properties beside the measured ones.
struct Added {
    Added(const PropertyMap& planners, PropertyMap measured = {})
        : properties(std::move(measured)) {
        addPlannerProperties(planners, properties, notes);
    }
    PropertyMap properties;
    std::string notes;
};

TEST(PlannerProperties, AClashWithAMeasuredColumnIsStoredUnderThePlannersName) {
    const auto [properties, notes] = Added({{"Time INTEGER", "3"},  // `time`, as SQLite compares
                                            {"solved  BOOLEAN", "0"},
                                            {"memory REAL", "2"},  // measured by the sandbox
                                            {"planner time REAL", "4"},
                                            {"iterations INTEGER", "12"}},
                                           {{"time REAL", "1.5"}, {"solved BOOLEAN", "1"}});
    EXPECT_EQ(properties.at("time REAL"), "1.5");
    EXPECT_EQ(properties.at("solved BOOLEAN"), "1");
    EXPECT_EQ(properties.at("planner Time INTEGER"), "3");
    EXPECT_EQ(properties.at("planner solved  BOOLEAN"), "0");
    EXPECT_EQ(properties.at("planner memory REAL"), "2");
    // The planner's own "planner time" was free until "Time INTEGER" took it: the map's order.
    EXPECT_EQ(properties.count("planner time REAL") + properties.count("planner planner time REAL"),
              1u);
    EXPECT_EQ(properties.at("iterations INTEGER"), "12");
    EXPECT_EQ(properties.count("memory REAL"), 0u);
    EXPECT_NE(notes.find("'Time INTEGER' is stored as 'planner Time INTEGER'"), std::string::npos);
}

TEST(PlannerProperties, AValueThatIsNotOfItsTypeIsStoredAsNull) {
    const auto [properties, notes] = Added({{"best cost REAL", "cheap"},
                                            {"cost DOUBLE", "-inf"},
                                            {"iterations INTEGER", "1e3"},
                                            {"approximate BOOLEAN", "yes"},
                                            {"label STRING", "anything"},
                                            {"distance REAL", "8.7646e-05"}});
    EXPECT_EQ(properties.at("best cost REAL"), "");
    EXPECT_EQ(properties.at("cost DOUBLE"), "-inf");
    EXPECT_EQ(properties.at("iterations INTEGER"), "");
    EXPECT_EQ(properties.at("approximate BOOLEAN"), "");
    EXPECT_EQ(properties.at("label STRING"), "anything");
    EXPECT_EQ(properties.at("distance REAL"), "8.7646e-05");
    EXPECT_NE(notes.find("'iterations INTEGER' = '1e3' is not of type INTEGER; stored as NULL"),
              std::string::npos)
        << notes;
}

}  // namespace
}  // namespace bench_mpi
