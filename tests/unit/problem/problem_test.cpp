// Problems built as OMPL.app builds them: the validity and clearance OMPL.app's
// own classes give for states of Easy and Maze_planar, the bounds rules (docs/geometry.md), the
// state spaces and their motion validators, and mesh errors.

#include <cmath>

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/config.h>

#include "bench_mpi/problem.hpp"
#include "omplapp_experiment.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

namespace ob = ompl::base;
using test::omplappExperiment;

struct Se3Row {
    double x, y, z, axisX, axisY, axisZ, angle;
    bool valid;
    double clearance;
};

struct Se2Row {
    double x, y, yaw;
    bool valid;
    double clearance;
};

void expectClearance(double actual, double expected) {
    if (expected == 0)
        EXPECT_EQ(actual, 0.0);
    else
        EXPECT_NEAR(actual, expected, 1e-3 * expected);
}

TEST(ProblemTest, EasyMatchesOmplAppValidityAndClearance) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "3D/Easy.cfg"));
    const ob::SpaceInformationPtr& si = problem.spaceInformation();
    const Se3Row rows[] = {
        {270, 160, -200, 1, 0, 0, 0, true, 71.6391681},
        {270, 160, -400, 1, 0, 0, 0, true, 72.228241},
        {270, 160, -300, 1, 0, 0, 0, true, 5.22433472},
        {270, 160, -300, 0, 0, 1, M_PI / 2, true, 6.37265015},
        {270, 160, -300, 1, 0, 0, M_PI / 2, true, 2.49903895},
        {270, 160, -300, 0, 1, 0, M_PI / 2, true, 0.838684082},
        {200, 100, -250, 0, 1, 0, 0.7, true, 2.41830696},
        {100, 50, -150, 1, 1, 1, 2, true, 12.6498933},
        {200, 160, -300, 1, 0, 0, 0, false, 0},
        {300, 100, -300, 0, 0, 1, 0.5, false, 0},
        {100, 100, -300, 1, 0, 0, 0, false, 0},
    };
    for (const Se3Row& row : rows) {
        SCOPED_TRACE(testing::Message()
                     << row.x << ' ' << row.y << ' ' << row.z << " axis " << row.axisX << row.axisY
                     << row.axisZ << " angle " << row.angle);
        ob::ScopedState<ob::SE3StateSpace> state(si->getStateSpace());
        state->setXYZ(row.x, row.y, row.z);
        state->rotation().setAxisAngle(row.axisX, row.axisY, row.axisZ, row.angle);
        EXPECT_EQ(si->isValid(state.get()), row.valid);
        expectClearance(si->getStateValidityChecker()->clearance(state.get()), row.clearance);
    }
    EXPECT_EQ(si->getStateValidityChecker()->getSpecs().clearanceComputationType,
              ob::StateValidityCheckerSpecs::EXACT);
    // Spec 8.3's derived settings.
    EXPECT_NEAR(si->getMaximumExtent(), 710.5746843, 1e-6);
    EXPECT_NEAR(si->distance(problem.startState().get(), problem.goalState().get()), 200, 1e-9);
}

TEST(ProblemTest, MazeMatchesOmplAppValidityAndClearance) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "2D/Maze_planar.cfg"));
    const ob::SpaceInformationPtr& si = problem.spaceInformation();
    const Se2Row rows[] = {
        {0.01, -0.15, 0, true, 1.78320552},
        {41.01, -0.15, 0.802851455917, true, 4.5605411},
        {0, 0, 0, true, 1.92050616},
        {0.01, -0.15, M_PI / 2, true, 1.59144322},
        {-45, 45, 0, true, 2.84670284},
        {-45, -45, 0.3, true, 2.45395832},
        {45, 45, -1.2, true, 2.35286916},
        {45, -45, 2.5, true, 2.08059672},
        {-30, 0, 0, true, 2.73110092},
        {0, 30, 1, true, 1.15666979},
        {5, 5, 0, false, 0},
        {10, -0.15, 0, false, 0},
        {-20, 20, 0.5, false, 0},
        {30, -30, -2, false, 0},
        {20, 20, 0, false, 0},
        {-10, -40, -0.7, false, 0},
        {50, 50, 0, false, 0},
        {54, 0, 0, false, 0},
        {56, 0, 0, false, 0},
    };
    for (const Se2Row& row : rows) {
        SCOPED_TRACE(testing::Message() << row.x << ' ' << row.y << ' ' << row.yaw);
        ob::ScopedState<ob::SE2StateSpace> state(si->getStateSpace());
        state->setXY(row.x, row.y);
        state->setYaw(row.yaw);
        EXPECT_EQ(si->isValid(state.get()), row.valid);
        expectClearance(si->getStateValidityChecker()->clearance(state.get()), row.clearance);
    }
    // Out of bounds but clear of the maze: invalid for the bounds alone.
    ob::ScopedState<ob::SE2StateSpace> outside(si->getStateSpace());
    outside->setXY(60, 0);
    outside->setYaw(0);
    EXPECT_FALSE(si->isValid(outside.get()));
    EXPECT_FALSE(problem.scene().inCollision(problem.robotPose(outside.get())));
    EXPECT_NEAR(si->getMaximumExtent(), 157.1342882, 1e-6);
}

// The 2D reference point has z = 0: the car stays on the floor (docs/geometry.md).
TEST(ProblemTest, PlanarRobotPoseKeepsTheModelledHeight) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "2D/Maze_planar.cfg"));
    const Eigen::Isometry3d pose = problem.robotPose(problem.startState().get());
    EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(0.01, -0.15, 0)));
    const ProblemCheck check = checkProblem(problem);
    EXPECT_NE(check.facts[0].find("reference point (0.0100002, -0.15, 0)"), std::string::npos)
        << check.facts[0];
}

ob::RealVectorBounds positionBounds(const Problem& problem) {
    const auto& space = problem.spaceInformation()->getStateSpace();
    return problem.spec().problem.kind == ProblemKind::SE2
               ? space->as<ob::SE2StateSpace>()->getBounds()
               : space->as<ob::SE3StateSpace>()->getBounds();
}

TEST(ProblemTest, BoundsAreInferredFromTheWorldWithoutVolume) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.volume.reset();
    const ob::RealVectorBounds bounds = positionBounds(Problem(maze));
    ASSERT_EQ(bounds.low.size(), 2u);
    EXPECT_DOUBLE_EQ(bounds.low[0], -55);
    EXPECT_DOUBLE_EQ(bounds.low[1], -55);
    EXPECT_DOUBLE_EQ(bounds.high[0], 55);
    EXPECT_DOUBLE_EQ(bounds.high[1], 55);
}

TEST(ProblemTest, InferredBoundsAreEnlargedToHoldStartAndGoal) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.volume.reset();
    maze.problem.start.x = 60.5;
    Problem problem(maze);
    const ob::RealVectorBounds bounds = positionBounds(problem);
    EXPECT_DOUBLE_EQ(bounds.low[0], -55);
    EXPECT_DOUBLE_EQ(bounds.high[0], 60.5);
    EXPECT_DOUBLE_EQ(bounds.high[1], 55);
    EXPECT_NE(checkProblem(problem).facts.back().find("enlarged"), std::string::npos);
}

TEST(ProblemTest, GivenBoundsAreEnlargedToo) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.goal.y = -70;
    const ob::RealVectorBounds bounds = positionBounds(Problem(maze));
    EXPECT_DOUBLE_EQ(bounds.low[1], -70);
    EXPECT_DOUBLE_EQ(bounds.high[1], 55);
}

// Easy's volume.* is its world's vertex box, so leaving it out changes nothing.
TEST(ProblemTest, EasyInfersItsCfgVolume) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec easy = omplappExperiment(problems / "3D/Easy.cfg");
    const ob::RealVectorBounds given = positionBounds(Problem(easy));
    easy.problem.volume.reset();
    const ob::RealVectorBounds inferred = positionBounds(Problem(easy));
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(inferred.low[axis], given.low[axis], 1e-9);
        EXPECT_NEAR(inferred.high[axis], given.high[axis], 1e-9);
    }
}

TEST(ProblemTest, WithoutWorldAndVolumeStartAndGoalSpanTheBoundsWithTheOrigin) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.volume.reset();
    maze.problem.world.reset();
    Problem problem(maze);
    const ob::RealVectorBounds bounds = positionBounds(problem);
    // OMPL.app grows its all-zero bounds, so the origin stays inside.
    EXPECT_DOUBLE_EQ(bounds.low[0], 0);
    EXPECT_DOUBLE_EQ(bounds.high[0], 41.01);
    EXPECT_DOUBLE_EQ(bounds.low[1], -0.15);
    EXPECT_DOUBLE_EQ(bounds.high[1], 0);
    EXPECT_FALSE(problem.scene().hasWorld());
    EXPECT_TRUE(problem.spaceInformation()->isValid(problem.startState().get()));
    EXPECT_TRUE(std::isinf(problem.spaceInformation()->getStateValidityChecker()->clearance(
        problem.startState().get())));
}

TEST(ProblemTest, PlainSpacesGetTheDiscreteMotionValidator) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    for (const char* cfg : {"2D/Maze_planar.cfg", "3D/Easy.cfg"}) {
        Problem problem(omplappExperiment(problems / cfg));
        EXPECT_NE(dynamic_cast<ob::DiscreteMotionValidator*>(
                      problem.spaceInformation()->getMotionValidator().get()),
                  nullptr)
            << cfg;
    }
}

TEST(ProblemTest, CarSpacesAreTheirOmplSpaces) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.turningRadius = 2.5;

    maze.problem.stateSpace = StateSpaceKind::Dubins;
    const Problem dubins(maze);
    const auto* dubinsSpace =
        dynamic_cast<ob::DubinsStateSpace*>(dubins.spaceInformation()->getStateSpace().get());
    ASSERT_NE(dubinsSpace, nullptr);
    EXPECT_FALSE(dubinsSpace->hasSymmetricDistance());

    maze.problem.stateSpace = StateSpaceKind::DubinsSymmetric;
    const Problem symmetric(maze);
    EXPECT_TRUE(symmetric.spaceInformation()->getStateSpace()->hasSymmetricDistance());

    maze.problem.stateSpace = StateSpaceKind::ReedsShepp;
    const Problem reedsShepp(maze);
    EXPECT_NE(dynamic_cast<ob::ReedsSheppStateSpace*>(
                  reedsShepp.spaceInformation()->getStateSpace().get()),
              nullptr);
    // The turning radius reaches the space: a sideways step of 1 is a long Dubins curve.
    ob::ScopedState<ob::SE2StateSpace> from(dubins.spaceInformation()->getStateSpace());
    ob::ScopedState<ob::SE2StateSpace> to(dubins.spaceInformation()->getStateSpace());
    from->setXY(0, 0);
    from->setYaw(0);
    to->setXY(0, 1);
    to->setYaw(0);
    EXPECT_GT(dubins.spaceInformation()->distance(from.get(), to.get()), 2.5);
}

TEST(ProblemTest, CarSpacesGetTheirMotionValidators) {
#if OMPL_VERSION_VALUE >= 2000000
    GTEST_SKIP() << "OMPL 2.0 made DubinsMotionValidator a template (its own header) and has no "
                    "ReedsSheppMotionValidator: the classes this test names are OMPL 1.x's";
#else
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.turningRadius = 2.5;
    for (const StateSpaceKind kind : {StateSpaceKind::Dubins, StateSpaceKind::DubinsSymmetric}) {
        maze.problem.stateSpace = kind;
        const Problem dubins(maze);
        EXPECT_NE(dynamic_cast<ob::DubinsMotionValidator*>(
                      dubins.spaceInformation()->getMotionValidator().get()),
                  nullptr);
    }
    maze.problem.stateSpace = StateSpaceKind::ReedsShepp;
    const Problem reedsShepp(maze);
    EXPECT_NE(dynamic_cast<ob::ReedsSheppMotionValidator*>(
                  reedsShepp.spaceInformation()->getMotionValidator().get()),
              nullptr);
#endif
}

// Spec 8.8: the cfg's yaw is not normalised, so theta = pi makes an invalid start.
TEST(ProblemTest, StartYawOfPiIsOutOfBounds) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.start.theta = M_PI;
    Problem problem(maze);
    EXPECT_FALSE(problem.spaceInformation()->isValid(problem.startState().get()));
    const ProblemCheck check = checkProblem(problem);
    EXPECT_FALSE(check.start.inBounds);
    EXPECT_TRUE(check.start.collisionFree);
    EXPECT_TRUE(check.goal.valid());
    EXPECT_FALSE(check.ok());
}

TEST(ProblemTest, MissingRobotMeshIsAJobErrorAtItsLine) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.robot.asWritten = "nowhere.dae";
    maze.problem.robot.path = problems / "2D/nowhere.dae";
    try {
        Problem problem(maze);
        FAIL() << "no error";
    } catch (const JobError& error) {
        EXPECT_EQ(error.where().line, maze.problem.robot.where.line);
        EXPECT_EQ(error.message(), "cannot load mesh 'nowhere.dae' (resolved to " +
                                       (problems / "2D/nowhere.dae").string() +
                                       "): file not found");
    }
}

TEST(ProblemTest, UnreadableWorldMeshIsAJobErrorAtItsLine) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    test::ScratchDir dir;
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    maze.problem.world->asWritten = "broken.dae";
    maze.problem.world->path = dir.write("broken.dae", "<COLLADA> not really");
    try {
        Problem problem(maze);
        FAIL() << "no error";
    } catch (const JobError& error) {
        EXPECT_EQ(error.where().line, maze.problem.world->where.line);
        EXPECT_EQ(error.message().rfind("cannot load mesh 'broken.dae' (resolved to ", 0), 0u)
            << error.message();
    }
}

TEST(ProblemTest, CheckProblemReportsMeshesAndBounds) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "3D/Easy.cfg"));
    const ProblemCheck check = checkProblem(problem);
    ASSERT_EQ(check.facts.size(), 4u);
    EXPECT_NE(check.facts[0].find("112 vertices, 56 triangles"), std::string::npos)
        << check.facts[0];
    EXPECT_NE(check.facts[1].find("176 triangles"), std::string::npos) << check.facts[1];
    EXPECT_NE(check.facts[3].find("given by volume.*"), std::string::npos) << check.facts[3];
    EXPECT_EQ(check.facts[3].find("enlarged"), std::string::npos) << check.facts[3];
    EXPECT_TRUE(check.ok());
    EXPECT_NEAR(check.start.clearance, 71.6391681, 1e-3);
    EXPECT_NEAR(check.goal.clearance, 72.228241, 1e-3);
}

TEST(ProblemTest, DescribeIsWhatSimpleSetupPrints) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "2D/Maze_planar.cfg"));
    const std::string text = problem.describe(problem.prepare({}));
    EXPECT_EQ(text.rfind("Properties of the state space '", 0), 0u);
    EXPECT_NE(text.find("Settings for the state space '"), std::string::npos);
    EXPECT_NE(text.find("longest_valid_segment_fraction = 0.01"), std::string::npos);
    EXPECT_NE(text.find("Valid state sampler named uniform"), std::string::npos);
    EXPECT_NE(text.find("Planner LBKPIECE1 specs:"), std::string::npos);
    EXPECT_NE(text.find("Start states:"), std::string::npos);
    EXPECT_NE(text.find("OptimizationObjective = nullptr"), std::string::npos);
    EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace bench_mpi
