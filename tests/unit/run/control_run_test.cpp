// Runs of control planners on kinodynamic problems: the properties OMPL's Benchmark records for
// control setups (spec 3.4), their log names, and save_paths output that `check --path` reads.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <ompl/control/SpaceInformation.h>

#include "bench_mpi/run.hpp"
#include "easy_problems.hpp"

namespace bench_mpi {
namespace {

// A run of the problem's first planner instance.
RunRecord runFirstPlanner(Problem& problem, const RunRequest& request) {
    return runPlanner(problem, PlannerRegistry::builtin(), problem.spec().planners.at(0), request);
}

double propagationStep(const Problem& problem) {
    return static_cast<const ompl::control::SpaceInformation&>(*problem.spaceInformation())
        .getPropagationStepSize();
}

TEST(ControlRun, RecordsTheControlPropertiesOfOmplsBenchmark) {
    const test::ScratchDir dir;
    const ExperimentSpec experiment = test::easyControlExperiment(dir, "rrt");
    Problem problem(experiment);
    RunRequest request;
    request.limits = test::easyRunLimits(0.5);
    request.taskId = 4;
    request.seed = 21;
    request.simplify = true;  // control paths are never simplified
    const RunRecord run = runFirstPlanner(problem, request);
    // Spec 3.4's 13 properties, then bench_mpi's task id, seed and termination.
    const std::set<std::string> expected = {"approximate solution BOOLEAN",
                                            "correct solution BOOLEAN",
                                            "graph motions INTEGER",
                                            "graph states INTEGER",
                                            "memory REAL",
                                            "solution clearance REAL",
                                            "solution difference REAL",
                                            "solution length REAL",
                                            "solution segments INTEGER",
                                            "solved BOOLEAN",
                                            "status ENUM",
                                            "time REAL",
                                            "valid segment fraction REAL",
                                            "run seed INTEGER",
                                            "task id INTEGER",
                                            "termination ENUM"};
    EXPECT_EQ(test::keysOf(run.properties), expected);
    EXPECT_TRUE(run.progressNames.empty());  // control planners declare no progress properties
    EXPECT_EQ(run.properties.at("correct solution BOOLEAN"), "1");
    EXPECT_EQ(run.properties.at("valid segment fraction REAL"), "0");  // nothing checks motions
    // The length is a duration: whole propagation steps.
    const double steps =
        std::stod(run.properties.at("solution length REAL")) / propagationStep(problem);
    EXPECT_NEAR(steps, std::round(steps), 1e-3);
    EXPECT_GE(std::stoi(run.properties.at("solution segments INTEGER")), 1);
    EXPECT_GT(std::stod(run.properties.at("solution clearance REAL")), 0);
}

TEST(ControlRun, AnUnreachedGoalGivesAnApproximateSolution) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easyControlExperiment(dir, "kpiece");
    experiment.problem.threshold = 1e-6;  // OMPL.app's default, which control planners miss
    Problem problem(experiment);
    RunRequest request;
    request.limits = test::easyRunLimits(0.3);
    const RunRecord run = runFirstPlanner(problem, request);
    EXPECT_EQ(run.properties.at("status ENUM"), "5");
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "0");
    EXPECT_EQ(run.properties.at("approximate solution BOOLEAN"), "1");
    EXPECT_GT(std::stod(run.properties.at("solution difference REAL")), 1e-6);
}

TEST(ControlRun, DescribeNamesControlPlannersAsOmplLogsThem) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easyControlExperiment(dir, "kpiece");
    PlannerSpec sst;
    sst.shortName = "sst";
    sst.context = {{"max_control_duration", "4", {"easy.cfg", 9}}};
    experiment.planners.push_back(sst);
    Problem problem(experiment);
    const ExperimentSetupRecord setup = describeExperiment(problem, PlannerRegistry::builtin(), 0);
    ASSERT_EQ(setup.planners.size(), 2u);
    EXPECT_EQ(setup.planners[0].name, "control_KPIECE1");
    EXPECT_EQ(setup.planners[1].name, "control_SST");
    // Common properties hold the control SpaceInformation's parameters, per instance.
    EXPECT_EQ(setup.planners[0].commonProperties.at("max_control_duration"), "10");
    EXPECT_EQ(setup.planners[1].commonProperties.at("max_control_duration"), "4");
    EXPECT_EQ(setup.planners[0].commonProperties.at("min_control_duration"), "1");
    EXPECT_EQ(setup.planners[0].commonProperties.count("propagation_step_size"), 1u);
    EXPECT_NE(setup.setupText.find("  - propagation duration: [1, 10]\n"), std::string::npos);
}

// save_paths output as the recorder writes it to disk, then `check --path` on it.
PathCheck savedPathCheck(Problem& problem, const RunRecord& run, const test::ScratchDir& dir) {
    return checkPath(problem, dir.write("saved.path", run.pathText));
}

TEST(ControlRun, SavedPathsAreControlPathsThatCheckValid) {
    const test::ScratchDir dir;
    for (ControlSystem system : {ControlSystem::KinematicCar, ControlSystem::DynamicCar,
                                 ControlSystem::Blimp, ControlSystem::Quadrotor}) {
        SCOPED_TRACE(static_cast<int>(system));
        const ExperimentSpec experiment = test::easyControlExperiment(dir, "kpiece", system);
        Problem problem(experiment);
        RunRequest request;
        request.limits = test::easyRunLimits(0.3);
        request.savePaths = SavePaths::All;
        const RunRecord run = runFirstPlanner(problem, request);
        ASSERT_FALSE(run.pathText.empty());
        // The best control path is the shortest in time: its duration.
        EXPECT_NEAR(run.pathCost, std::stod(run.properties.at("solution length REAL")), 1e-4);
        const PathCheck check = savedPathCheck(problem, run, dir);
        EXPECT_EQ(check.invalidStates(), 0u);
        EXPECT_EQ(check.invalidMotions(), 0u);
        for (const MotionCheck& motion : check.motions) EXPECT_EQ(motion.why, "");
        // Interpolated: one line per propagation step, plus the start.
        const std::size_t steps = static_cast<std::size_t>(std::lround(
            std::stod(run.properties.at("solution length REAL")) / propagationStep(problem)));
        EXPECT_EQ(check.states.size(), steps + 1);
        // The last line is where the solution ends: within the threshold, or as far from the
        // goal as the solution difference says (in 6 significant digits).
        if (run.properties.at("solved BOOLEAN") == "1")
            EXPECT_LT(check.goalDistance, experiment.problem.threshold + 1e-4);
        else
            EXPECT_NEAR(check.goalDistance,
                        std::stod(run.properties.at("solution difference REAL")), 1e-4);
    }
}

TEST(ControlRun, SavedPathStartsAtTheStartWithZeroControls) {
    const test::ScratchDir dir;
    const ExperimentSpec experiment = test::easyControlExperiment(dir, "rrt");
    Problem problem(experiment);
    RunRequest request;
    request.limits = test::easyRunLimits(0.3);
    request.savePaths = SavePaths::All;
    const RunRecord run = runFirstPlanner(problem, request);
    // printAsMatrix: x y yaw, then 0 for each control and for the duration, no trailing space.
    EXPECT_EQ(run.pathText.substr(0, run.pathText.find('\n')), "-5 0 0 0 0 0");
    EXPECT_EQ(run.pathText.back(), '\n');
}

// OMPL.app's own kinodynamic cfgs: they build, check, and one planner runs briefly.
class OmplAppControlCfg : public ::testing::TestWithParam<std::string> {};

TEST_P(OmplAppControlCfg, BuildsChecksAndRunsKpiece) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const Job job = parseJobFile(problems / "2D" / GetParam());
    ExperimentSpec experiment = job.experiments.at(0);
    Problem problem(experiment);
    EXPECT_TRUE(problem.isControl());
    EXPECT_TRUE(checkProblem(problem).ok());
    const PlannerSpec& kpiece =
        *std::find_if(experiment.planners.begin(), experiment.planners.end(),
                      [](const PlannerSpec& planner) { return planner.shortName == "kpiece"; });
    RunRequest request;
    request.limits = test::easyRunLimits(1);
    request.savePaths = SavePaths::All;
    const RunRecord run = runPlanner(problem, PlannerRegistry::builtin(), kpiece, request);
    // Threshold 1e-6: approximate solutions, as OMPL.app's runs of these cfgs end.
    EXPECT_EQ(run.properties.at("status ENUM"), "5");
    EXPECT_EQ(run.properties.at("correct solution BOOLEAN"), "1");
    const PathCheck check = savedPathCheck(problem, run, test::ScratchDir());
    EXPECT_EQ(check.invalidStates(), 0u);
    EXPECT_EQ(check.invalidMotions(), 0u);
    EXPECT_EQ(describeExperiment(problem, PlannerRegistry::builtin(), 0).planners.size(), 6u);
}

INSTANTIATE_TEST_SUITE_P(OmplApp, OmplAppControlCfg,
                         ::testing::Values("Maze_kcar.cfg", "BugTrap_dcar.cfg"),
                         [](const auto& info) {
                             return info.param.substr(0, info.param.find('.'));
                         });

}  // namespace
}  // namespace bench_mpi
