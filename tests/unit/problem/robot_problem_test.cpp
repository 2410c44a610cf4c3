// A robot problem in OMPL's terms (docs/robots.md): the joint space of the probe robot's group
// (tests/data/robots/probe: a prismatic slider and a continuous turn), its validity checker, its
// goal with and without tolerances, and the projection that projection planners need.

#include <gtest/gtest.h>

#include <cmath>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "bench_mpi/problem.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

namespace ob = ompl::base;

ExperimentSpec probeExperiment(int number) {
    const std::filesystem::path probe = test::sourceDir() / "tests/data/robots/probe";
    char digits[16];
    std::snprintf(digits, sizeof digits, "%04d", number);
    RobotSceneSpec robot;
    robot.urdf = {probe / "probe.urdf", "probe.urdf", {"probe.cfg", 2}};
    robot.srdf = {probe / "probe.srdf", "probe.srdf", {"probe.cfg", 3}};
    robot.scene = {probe / "cases" / ("scene" + std::string(digits) + ".yaml"), "scene", {}};
    robot.request = {probe / "cases" / ("request" + std::string(digits) + ".yaml"), "request", {}};
    ExperimentSpec experiment;
    experiment.problem.name = "probe";
    experiment.problem.robotScene = robot;
    return experiment;
}

TEST(RobotProblem, TheGroupsJointSpaceIsARealDimensionAndAnSo2) {
    Problem problem(probeExperiment(2));
    ASSERT_TRUE(problem.isRobot());
    const ob::StateSpacePtr& space = problem.spaceInformation()->getStateSpace();
    EXPECT_EQ(space->getDimension(), 2u);
    ASSERT_TRUE(space->isCompound());
    const auto* compound = space->as<ob::CompoundStateSpace>();
    ASSERT_EQ(compound->getSubspaceCount(), 2u);
    EXPECT_NE(dynamic_cast<const ob::SO2StateSpace*>(compound->getSubspace(1).get()), nullptr);
    // The continuous joint wraps: pi - 0.1 and -pi + 0.1 are 0.2 apart.
    ob::ScopedState<> a(space), b(space);
    a[0] = b[0] = 0.1;
    a[1] = M_PI - 0.1;
    b[1] = -M_PI + 0.1;
    EXPECT_NEAR(space->distance(a.get(), b.get()), 0.2, 1e-12);
    // The start is valid (case 2), the same state with the box 1 mm into the bar not (case 1).
    EXPECT_TRUE(problem.spaceInformation()->isValid(problem.startState().get()));
    Problem touching(probeExperiment(1));
    EXPECT_FALSE(touching.spaceInformation()->isValid(touching.startState().get()));
    // The slider beyond its limit is invalid.
    a[0] = 0.6;
    EXPECT_FALSE(problem.spaceInformation()->isValid(a.get()));
}

TEST(RobotProblem, AGoalWithTolerancesIsASampleableRegionWithoutThemGoalStates) {
    Problem region(probeExperiment(2));
    const ob::ProblemDefinitionPtr pdef = region.prepare({});
    const auto goal = std::dynamic_pointer_cast<ob::GoalSampleableRegion>(pdef->getGoal());
    ASSERT_TRUE(goal);
    EXPECT_EQ(std::dynamic_pointer_cast<ob::GoalStates>(pdef->getGoal()), nullptr);
    // Samples lie in the box: slider 0 +- 0.001 (0 to 0.001 within its limits), turn pi +- 0.001.
    ob::ScopedState<> sample(region.spaceInformation());
    for (int i = 0; i < 100; ++i) {
        goal->sampleGoal(sample.get());
        EXPECT_GE(sample[0], 0.0);
        EXPECT_LE(sample[0], 0.001);
        EXPECT_LE(std::fabs(std::remainder(sample[1] - M_PI, 2 * M_PI)), 0.001 + 1e-12);
        EXPECT_TRUE(goal->isSatisfied(sample.get()));
    }
    ob::ScopedState<> outside(region.spaceInformation());
    outside[0] = 0.2;
    outside[1] = M_PI;
    EXPECT_FALSE(goal->isSatisfied(outside.get()));
    EXPECT_NEAR(goal->distanceGoal(outside.get()), 0.199, 1e-9);
    // The goal that check tests and a path's distance is measured to: the constraints'
    // positions, not the middle of the box the slider's limit cut to [0, 0.001].
    const ob::ScopedState<> target = region.goalState();
    EXPECT_EQ(target[0], 0.0);
    EXPECT_NEAR(std::fabs(std::remainder(target[1] - M_PI, 2 * M_PI)), 0.0, 1e-12);

    Problem exact(probeExperiment(18));
    EXPECT_NE(std::dynamic_pointer_cast<ob::GoalStates>(exact.prepare({})->getGoal()), nullptr);
}

TEST(RobotProblem, ProjectionPlannersHaveTheGroupsFirstTwoVariables) {
    Problem problem(probeExperiment(2));
    problem.prepare({});
    const ob::StateSpacePtr& space = problem.spaceInformation()->getStateSpace();
    ASSERT_TRUE(space->hasDefaultProjection());
    const ob::ProjectionEvaluatorPtr projection = space->getDefaultProjection();
    EXPECT_EQ(projection->getDimension(), 2u);
    // 20 cells over the slider's 0.5 m and over the turn's full circle.
    EXPECT_NEAR(projection->getCellSizes()[0], 0.5 / 20, 1e-12);
    EXPECT_NEAR(projection->getCellSizes()[1], 2 * M_PI / 20, 1e-12);
    // prepare() registers the projections again: still this one.
    problem.prepare({{"longest_valid_segment_fraction", "0.02", {"probe.cfg", 9}}});
    EXPECT_EQ(space->getDefaultProjection()->getDimension(), 2u);
    EXPECT_NEAR(space->getDefaultProjection()->getCellSizes()[0], 0.5 / 20, 1e-12);
}

TEST(RobotProblem, TheRobotsNameGroupAndCheckerAreExperimentParameters) {
    Problem problem(probeExperiment(2));
    const std::vector<ExperimentParameter> parameters = problem.loadedParameters();
    ASSERT_EQ(parameters.size(), 3u);
    EXPECT_EQ(parameters[0].name, "collision_checker");
    EXPECT_EQ(parameters[0].value, "fcl");
    EXPECT_EQ(parameters[1].name, "planning_group");
    EXPECT_EQ(parameters[1].value, "probe");
    EXPECT_EQ(parameters[2].name, "robot");
    EXPECT_EQ(parameters[2].value, "probe");
}

}  // namespace
}  // namespace bench_mpi
