// Kinodynamic problems (control =) built as OMPL.app 1.5.2 builds them (docs/kinodynamic.md):
// state and control spaces, propagation numbers and quirks, and the settings OMPL.app derives.

#include <cmath>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "bench_mpi/problem.hpp"
#include "free_space_experiment.hpp"
#include "omplapp_experiment.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;
using test::freeSpaceExperiment;
using test::omplappExperiment;

const oc::SpaceInformation& controlSi(const Problem& problem) {
    return dynamic_cast<const oc::SpaceInformation&>(*problem.spaceInformation());
}

std::vector<double> realsOf(const Problem& problem, const ob::State* state) {
    std::vector<double> reals;
    problem.spaceInformation()->getStateSpace()->copyToReals(reals, state);
    return reals;
}

// The state after `steps` propagation steps of `control` from `from`.
ob::ScopedState<> propagated(const Problem& problem, const ob::State* from,
                             const std::vector<double>& control, int steps) {
    const oc::SpaceInformation& si = controlSi(problem);
    oc::Control* u = si.allocControl();
    for (std::size_t i = 0; i < control.size(); ++i)
        u->as<oc::RealVectorControlSpace::ControlType>()->values[i] = control[i];
    ob::ScopedState<> result(si.getStateSpace());
    si.propagate(from, u, steps, result.get());
    si.freeControl(u);
    return result;
}

Setting contextKey(const std::string& key, const std::string& value, int line = 7) {
    return {key, value, {"free.cfg", line}};
}

TEST(KinodynamicProblem, EachSystemHasOmplAppsSpacesAndBounds) {
    const test::ScratchDir dir;
    struct Expected {
        ControlSystem system;
        std::size_t reals, controls;
        std::vector<double> controlLow, controlHigh;
    };
    const double thirty = M_PI * 30 / 180, two = M_PI * 2 / 180;
    for (const Expected& expected :
         {Expected{ControlSystem::KinematicCar, 3, 2, {-5, -thirty}, {5, thirty}},
          Expected{ControlSystem::DynamicCar, 5, 2, {-.5, -two}, {.5, two}},
          Expected{ControlSystem::Blimp, 11, 3, {-1, -1, -.3}, {1, 1, .3}},
          Expected{ControlSystem::Quadrotor, 13, 4, {5, -1, -1, -1}, {15, 1, 1, 1}}}) {
        SCOPED_TRACE(static_cast<int>(expected.system));
        Problem problem(freeSpaceExperiment(dir, expected.system));
        ASSERT_TRUE(problem.isControl());
        const oc::SpaceInformation& si = controlSi(problem);
        EXPECT_EQ(si.getStateSpace()->getValueLocations().size(), expected.reals);
        const auto& bounds = si.getControlSpace()->as<oc::RealVectorControlSpace>()->getBounds();
        EXPECT_EQ(bounds.low, expected.controlLow);
        EXPECT_EQ(bounds.high, expected.controlHigh);
        EXPECT_EQ(si.getControlSpace()->getDimension(), expected.controls);
        EXPECT_EQ(si.getMinControlDuration(), 1u);
        EXPECT_EQ(si.getMaxControlDuration(), 10u);
        // control::SpaceInformation::setup's choice: 0.01 x the maximum extent.
        EXPECT_DOUBLE_EQ(si.getPropagationStepSize(), 0.01 * si.getMaximumExtent());
        EXPECT_TRUE(si.getStateSpace()->hasDefaultProjection());
        EXPECT_TRUE(si.isValid(problem.startState().get()));
        EXPECT_TRUE(si.isValid(problem.goalState().get()));
    }
}

TEST(KinodynamicProblem, VelocityPartsHaveTheirWeightsAndBounds) {
    const test::ScratchDir dir;
    Problem dynamicCar(freeSpaceExperiment(dir, ControlSystem::DynamicCar));
    const auto& car = *dynamicCar.spaceInformation()->getStateSpace()->as<ob::CompoundStateSpace>();
    ASSERT_EQ(car.getSubspaceCount(), 2u);
    EXPECT_EQ(car.getSubspaceWeight(1), 0.3);
    const ob::RealVectorBounds& carBounds = car.as<ob::RealVectorStateSpace>(1)->getBounds();
    EXPECT_EQ(carBounds.low, (std::vector<double>{-1, -M_PI * 30 / 180}));
    EXPECT_EQ(carBounds.high, (std::vector<double>{1, M_PI * 30 / 180}));
    // Spec 9.3: SE2 extent + 0.3 sqrt(2^2 + (pi/3)^2).
    EXPECT_NEAR(car.getMaximumExtent(),
                std::sqrt(800.0) + 0.5 * M_PI + 0.3 * std::sqrt(4 + M_PI * M_PI / 9), 1e-12);

    Problem blimp(freeSpaceExperiment(dir, ControlSystem::Blimp));
    const auto& b = *blimp.spaceInformation()->getStateSpace()->as<ob::CompoundStateSpace>();
    ASSERT_EQ(b.getSubspaceCount(), 3u);
    EXPECT_EQ(b.as<ob::RealVectorStateSpace>(1)->getBounds().high, (std::vector<double>(3, 1)));
    EXPECT_EQ(b.as<ob::RealVectorStateSpace>(2)->getBounds().high, (std::vector<double>{.2}));
    EXPECT_NEAR(b.getMaximumExtent(),
                b.getSubspace(0)->getMaximumExtent() + 0.3 * std::sqrt(12.0) + 0.3 * 0.4, 1e-12);

    Problem quadrotor(freeSpaceExperiment(dir, ControlSystem::Quadrotor));
    const auto& q = *quadrotor.spaceInformation()->getStateSpace()->as<ob::CompoundStateSpace>();
    ASSERT_EQ(q.getSubspaceCount(), 2u);
    EXPECT_EQ(q.as<ob::RealVectorStateSpace>(1)->getBounds().low, (std::vector<double>(6, -1)));
    EXPECT_NEAR(q.getMaximumExtent(), q.getSubspace(0)->getMaximumExtent() + 0.3 * std::sqrt(24.0),
                1e-12);
}

TEST(KinodynamicProblem, StartAndGoalAreFullStatesAtRest) {
    const test::ScratchDir dir;
    ExperimentSpec dynamicCar = freeSpaceExperiment(dir, ControlSystem::DynamicCar);
    dynamicCar.problem.goal.theta = 0.5;
    {
        Problem problem(dynamicCar);
        EXPECT_EQ(realsOf(problem, problem.goalState().get()),
                  (std::vector<double>{5, 0, 0.5, 0, 0}));
    }

    // The blimp keeps only the turn about z: a goal of axis z, angle 1, then a tilted
    // axis whose x part is dropped.
    ExperimentSpec blimp = freeSpaceExperiment(dir, ControlSystem::Blimp);
    blimp.problem.goal.theta = 1;
    blimp.problem.start.axisX = 1;
    blimp.problem.start.theta = 1;
    {
        Problem problem(blimp);
        const std::vector<double> goal = realsOf(problem, problem.goalState().get());
        ASSERT_EQ(goal.size(), 11u);
        EXPECT_NEAR(goal[5], 0.4794255, 1e-7);
        EXPECT_NEAR(goal[6], 0.8775826, 1e-7);
        const std::vector<double> start = realsOf(problem, problem.startState().get());
        const double qz = std::sin(0.5) / std::sqrt(2.0), qw = std::cos(0.5);
        EXPECT_EQ(start[3], 0);
        EXPECT_EQ(start[4], 0);
        EXPECT_NEAR(start[5], qz / std::hypot(qz, qw), 1e-15);
        EXPECT_NEAR(start[6], qw / std::hypot(qz, qw), 1e-15);
        for (std::size_t i = 7; i < 11; ++i) EXPECT_EQ(start[i], 0) << i;
    }

    // The quadrotor keeps the whole rotation.
    ExperimentSpec quadrotor = freeSpaceExperiment(dir, ControlSystem::Quadrotor);
    quadrotor.problem.start.axisX = 1;
    quadrotor.problem.start.theta = 1;
    Problem problem(quadrotor);
    const std::vector<double> start = realsOf(problem, problem.startState().get());
    ASSERT_EQ(start.size(), 13u);
    EXPECT_NEAR(start[3], std::sin(0.5) / std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(start[5], std::sin(0.5) / std::sqrt(2.0), 1e-15);
    for (std::size_t i = 7; i < 13; ++i) EXPECT_EQ(start[i], 0) << i;
}

// Classic RK4 with steps of 0.01, the remainder of `duration` dropped (docs/kinodynamic.md), for
// the kinematic car's ODE: an independent check of what propagation integrates.
std::vector<double> kinematicCarRk4(std::vector<double> q, double speed, double steering,
                                    double duration) {
    const auto f = [&](const std::vector<double>& s) {
        return std::vector<double>{speed * std::cos(s[2]), speed * std::sin(s[2]),
                                   speed * std::tan(steering)};
    };
    const auto plus = [](std::vector<double> a, const std::vector<double>& b, double k) {
        for (std::size_t i = 0; i < a.size(); ++i) a[i] += k * b[i];
        return a;
    };
    const double h = 0.01;
    for (int k = 0; (k + 1) * h - duration <= 2.220446049250313e-16; ++k) {
        const auto k1 = f(q), k2 = f(plus(q, k1, h / 2)), k3 = f(plus(q, k2, h / 2)),
                   k4 = f(plus(q, k3, h));
        for (std::size_t i = 0; i < 3; ++i) q[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    return q;
}

TEST(KinodynamicProblem, KinematicCarIntegratesWholeStepsOfRk4) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::KinematicCar));
    const double step = controlSi(problem).getPropagationStepSize();
    ASSERT_NEAR(step, 0.01 * (std::sqrt(800.0) + 0.5 * M_PI), 1e-12);  // 0.298551...

    // Straight ahead at full speed: 5 x 0.29, not 5 x 0.2985 (the remainder is dropped).
    const auto straight = propagated(problem, problem.startState().get(), {5, 0}, 1);
    EXPECT_NEAR(realsOf(problem, straight.get())[0], -5 + 5 * 0.29, 1e-12);

    // Turning: the same numbers as an independent RK4.
    const std::vector<double> expected = kinematicCarRk4({-5, 0, 0}, 4, 0.4, step);
    const std::vector<double> actual =
        realsOf(problem, propagated(problem, problem.startState().get(), {4, 0.4}, 1).get());
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-12) << i;
}

TEST(KinodynamicProblem, CarYawIsWrappedAfterEachStep) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::KinematicCar));
    // Full lock at full speed turns 5 tan(30°) = 2.89 rad a second: past pi within 10 steps.
    for (int steps = 1; steps <= 10; ++steps) {
        const auto state =
            propagated(problem, problem.startState().get(), {5, M_PI * 30 / 180}, steps);
        const double yaw = realsOf(problem, state.get())[2];
        EXPECT_GE(yaw, -M_PI) << steps;
        EXPECT_LT(yaw, M_PI) << steps;
    }
}

TEST(KinodynamicProblem, DynamicCarSpeedIsNotClampedAndLeavingItsBoundsIsInvalid) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::DynamicCar));
    const oc::SpaceInformation& si = controlSi(problem);
    // 0.01 x (sqrt(800) + pi/2 + 0.3 sqrt(4 + pi^2/9)) = 0.3053: 0.30 integrated per step.
    ASSERT_NEAR(si.getPropagationStepSize(), 0.3053234, 1e-7);
    const auto after10 = propagated(problem, problem.startState().get(), {0.5, 0.03}, 10);
    EXPECT_NEAR(realsOf(problem, after10.get())[3], 0.5 * 3.0, 1e-12);  // not clamped to 1
    EXPECT_FALSE(si.isValid(after10.get()));

    oc::Control* u = si.allocControl();
    u->as<oc::RealVectorControlSpace::ControlType>()->values[0] = 0.5;
    u->as<oc::RealVectorControlSpace::ControlType>()->values[1] = 0.03;
    ob::ScopedState<> end(si.getStateSpace());
    // v = 0.15 k: step 7 (v = 1.05) is the first invalid one.
    EXPECT_EQ(si.propagateWhileValid(problem.startState().get(), u, 10, end.get()), 6u);
    si.freeControl(u);
}

TEST(KinodynamicProblem, BlimpHeadingRestartsFromZeroEveryStep) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::Blimp));
    problem.prepare({contextKey("propagation_step_size", "0.5")});
    // Spec 9.4's example: from rest, u = (1, 0.2, 0.3), steps of 0.5.
    const auto one =
        realsOf(problem, propagated(problem, problem.startState().get(), {1, 0.2, 0.3}, 1).get());
    EXPECT_EQ(one[3], 0);  // qx
    EXPECT_NEAR(one[5], 0.0187489, 1e-7);
    EXPECT_NEAR(2 * std::atan2(one[5], one[6]), 0.0375, 1e-12);
    const auto six =
        realsOf(problem, propagated(problem, problem.startState().get(), {1, 0.2, 0.3}, 6).get());
    EXPECT_EQ(six[3], 0);
    EXPECT_NEAR(six[5], 0.0686959, 1e-7);  // heading 0.1375, not a running sum
    EXPECT_NEAR(2 * std::atan2(six[5], six[6]), 0.1375, 1e-12);
    EXPECT_EQ(six[10], 0.2);  // yaw rate clamped
    for (std::size_t i = 7; i < 10; ++i) EXPECT_LE(std::abs(six[i]), 1.0) << i;
}

TEST(KinodynamicProblem, QuadrotorThrustAndGravityPullDown) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = freeSpaceExperiment(dir, ControlSystem::Quadrotor);
    experiment.problem.start.z = 70.57;
    experiment.problem.volume->high[2] = 80;
    Problem problem(experiment);
    problem.prepare({contextKey("propagation_step_size", "0.25")});
    // Spec 9.5: thrust 5 for 0.25 from rest.
    const auto end =
        realsOf(problem, propagated(problem, problem.startState().get(), {5, 0, 0, 0}, 1).get());
    EXPECT_NEAR(end[2], 70.14346, 1e-5);
    EXPECT_EQ(end[9], -1);  // vz clamped
    EXPECT_NEAR(std::hypot(std::hypot(end[3], end[4]), std::hypot(end[5], end[6])), 1, 1e-12);
}

// Random controls from random states: the blimp and the quadrotor clamp their velocities, so
// every propagated state has them within bounds; every system keeps its rotation normalised.
TEST(KinodynamicProblem, PropagationKeepsVelocitiesAndRotationsInBounds) {
    const test::ScratchDir dir;
    for (ControlSystem system : {ControlSystem::KinematicCar, ControlSystem::DynamicCar,
                                 ControlSystem::Blimp, ControlSystem::Quadrotor}) {
        SCOPED_TRACE(static_cast<int>(system));
        Problem problem(freeSpaceExperiment(dir, system));
        const oc::SpaceInformation& si = controlSi(problem);
        const ob::StateSpacePtr& space = si.getStateSpace();
        const bool clamps = system == ControlSystem::Blimp || system == ControlSystem::Quadrotor;
        const ob::StateSamplerPtr states = si.allocStateSampler();
        const oc::ControlSamplerPtr controls = si.allocControlSampler();
        oc::Control* u = si.allocControl();
        ob::ScopedState<> from(space), to(space);
        for (int i = 0; i < 100; ++i) {
            states->sampleUniform(from.get());
            controls->sample(u);
            si.propagate(from.get(), u, 10, to.get());
            const auto& parts = *to->as<ob::CompoundState>();
            const auto& compound = *space->as<ob::CompoundStateSpace>();
            // The pose: the SE2 yaw in [-pi, pi), the SE3 quaternion of norm 1.
            const ob::State* pose = system == ControlSystem::KinematicCar ? to.get() : parts[0];
            const auto& poseSpace =
                system == ControlSystem::KinematicCar ? *space : *compound.getSubspace(0);
            ASSERT_TRUE(poseSpace.as<ob::CompoundStateSpace>()->getSubspace(1)->satisfiesBounds(
                pose->as<ob::CompoundState>()->components[1]))
                << i;
            if (!clamps) continue;
            for (unsigned part = 1; part < compound.getSubspaceCount(); ++part)
                ASSERT_TRUE(compound.getSubspace(part)->satisfiesBounds(parts[part])) << i;
        }
        si.freeControl(u);
    }
}

TEST(KinodynamicProblem, ValidityChecksTheMeshOnThePoseAndBoundsOnTheFullState) {
    const test::ScratchDir dir;
    ExperimentSpec experiment = freeSpaceExperiment(dir, ControlSystem::DynamicCar);
    experiment.problem.world =
        MeshFile{dir.write("wall.obj", test::boxObj(-0.1, -10, -1, 0.1, 10, 2)),
                 "wall.obj",
                 {"free.cfg", 3}};
    Problem problem(experiment);
    const ob::SpaceInformationPtr& si = problem.spaceInformation();
    ob::ScopedState<> state = problem.startState();
    EXPECT_TRUE(si->isValid(state.get()));
    state[3] = 1.5;  // speed out of bounds
    EXPECT_FALSE(si->isValid(state.get()));
    state[3] = 0.5;
    state[0] = 0;  // on the wall
    EXPECT_FALSE(si->isValid(state.get()));
    EXPECT_EQ(si->getStateValidityChecker()->clearance(state.get()), 0);
}

TEST(KinodynamicProblem, ControlSettingsApplyToOneCallOnly) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::KinematicCar));
    const oc::SpaceInformation& si = controlSi(problem);
    const double defaultStep = si.getPropagationStepSize();
    problem.prepare({contextKey("min_control_duration", "2"),
                     contextKey("max_control_duration", "5"),
                     contextKey("propagation_step_size", "0.1")});
    EXPECT_EQ(si.getMinControlDuration(), 2u);
    EXPECT_EQ(si.getMaxControlDuration(), 5u);
    EXPECT_EQ(si.getPropagationStepSize(), 0.1);
    std::map<std::string, std::string> params;
    si.params().getParams(params);
    EXPECT_EQ(params.at("propagation_step_size"), "0.1");
    problem.prepare({});
    EXPECT_EQ(si.getMinControlDuration(), 1u);
    EXPECT_EQ(si.getMaxControlDuration(), 10u);
    EXPECT_EQ(si.getPropagationStepSize(), defaultStep);
}

TEST(KinodynamicProblem, CellSizesAreAThenthOfThePositionExtentAndDoNotCompound) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::DynamicCar));
    const auto cells = [&] {
        return problem.spaceInformation()->getStateSpace()->getDefaultProjection()->getCellSizes();
    };
    EXPECT_EQ(cells(), (std::vector<double>{1, 1}));  // 20 / 20
    for (int i = 0; i < 2; ++i) {
        problem.prepare({contextKey("projection.cellsize_factor", "2")});
        EXPECT_EQ(cells(), (std::vector<double>{2, 2}));
    }
    problem.prepare({});
    EXPECT_EQ(cells(), (std::vector<double>{1, 1}));
}

TEST(KinodynamicProblem, BadControlSettingsAreJobErrorsAtTheirLines) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::KinematicCar));
    const auto error = [&](const std::vector<Setting>& context) {
        try {
            problem.prepare(context);
        } catch (const JobError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error({contextKey("min_control_duration", "0")}),
              "free.cfg:7: min_control_duration must be a whole number of propagation steps, 1 "
              "or more, not '0'");
    EXPECT_EQ(error({contextKey("max_control_duration", "-1")}),
              "free.cfg:7: max_control_duration must be a whole number of propagation steps, 1 "
              "or more, not '-1'");
    EXPECT_EQ(error({contextKey("propagation_step_size", "0")}),
              "free.cfg:7: propagation_step_size must be greater than 0, not '0'");
    EXPECT_EQ(error({contextKey("propagation_step_size", "inf")}),
              "free.cfg:7: propagation_step_size must be greater than 0, not 'inf'");
    EXPECT_EQ(error({contextKey("max_control_duration", "3", 8),
                     contextKey("min_control_duration", "4", 9)}),
              "free.cfg:9: min_control_duration (4) exceeds max_control_duration (3)");
    EXPECT_EQ(error({contextKey("min_control_duration", "11")}),
              "free.cfg:7: min_control_duration (11) exceeds max_control_duration (10)");
    // Nothing of a refused context stays behind.
    EXPECT_EQ(controlSi(problem).getMaxControlDuration(), 10u);
}

TEST(KinodynamicProblem, GeometricProblemsHaveNoControlSettings) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "2D/Maze_planar.cfg"));
    EXPECT_FALSE(problem.isControl());
    EXPECT_THROW(problem.prepare({contextKey("propagation_step_size", "0.1")}), JobError);
}

// Spec 9.7's derived settings.
struct DerivedSettings {
    const char* name;
    const char* cfg;
    const char* robot;  // replaces the cfg's robot when set
    ControlSystem system;
    double maxExtent, propagationStep;
    std::vector<double> cellSizes, start;
};

class OmplAppKinodynamicCfg : public ::testing::TestWithParam<DerivedSettings> {};

TEST_P(OmplAppKinodynamicCfg, MatchesOmplAppsDerivedSettings) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const DerivedSettings& expected = GetParam();
    ExperimentSpec experiment = omplappExperiment(problems / expected.cfg);
    if (expected.robot) {
        experiment.problem.robot.path = problems / "3D" / expected.robot;
        experiment.problem.control = expected.system;
    }
    ASSERT_EQ(experiment.problem.control, expected.system);
    Problem problem(experiment);
    const oc::SpaceInformation& si = controlSi(problem);
    EXPECT_NEAR(si.getMaximumExtent(), expected.maxExtent, 1e-6);
    EXPECT_NEAR(si.getPropagationStepSize(), expected.propagationStep, 1e-8);
    EXPECT_EQ(si.getMinControlDuration(), 1u);
    EXPECT_EQ(si.getMaxControlDuration(), 10u);
    const std::vector<double> cells = si.getStateSpace()->getDefaultProjection()->getCellSizes();
    ASSERT_EQ(cells.size(), expected.cellSizes.size());
    for (std::size_t i = 0; i < cells.size(); ++i)
        EXPECT_NEAR(cells[i], expected.cellSizes[i], 1e-9);
    const std::vector<double> start = realsOf(problem, problem.startState().get());
    ASSERT_EQ(start.size(), expected.start.size());
    for (std::size_t i = 0; i < start.size(); ++i) EXPECT_NEAR(start[i], expected.start[i], 1e-12);
    EXPECT_TRUE(si.isValid(problem.startState().get()));
    EXPECT_TRUE(si.isValid(problem.goalState().get()));
    EXPECT_EQ(problem.prepare(experiment.problem.context)->getGoal()->getType(), ob::GOAL_STATE);
}

INSTANTIATE_TEST_SUITE_P(
    OmplApp, OmplAppKinodynamicCfg,
    ::testing::Values(DerivedSettings{"Maze_kcar",
                                      "2D/Maze_kcar.cfg",
                                      nullptr,
                                      ControlSystem::KinematicCar,
                                      157.1342882,
                                      1.571342882,
                                      {5.5, 5.5},
                                      {0.01, -0.15, 0}},
                      DerivedSettings{"BugTrap_dcar",
                                      "2D/BugTrap_dcar.cfg",
                                      nullptr,
                                      ControlSystem::DynamicCar,
                                      157.8115592,
                                      1.578115592,
                                      {5.5, 5.5},
                                      {6, 12, 0, 0, 0}},
                      DerivedSettings{"cubicles_blimp",
                                      "3D/cubicles.cfg",
                                      "blimp.dae",
                                      ControlSystem::Blimp,
                                      1150.58403,
                                      11.5058403,
                                      {41.425, 38.1, 11.2375},
                                      {-4.96, -40.62, 70.57, 0, 0, 0, 1, 0, 0, 0, 0}},
                      DerivedSettings{"cubicles_quad",
                                      "3D/cubicles.cfg",
                                      "quadrotor.dae",
                                      ControlSystem::Quadrotor,
                                      1150.894493,
                                      11.50894493,
                                      {41.425, 38.1, 11.2375},
                                      {-4.96, -40.62, 70.57, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(KinodynamicProblem, MazeKcarStepIntegratesOnly157RungeKuttaSteps) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "2D/Maze_kcar.cfg"));
    // Straight at full speed for one step of 1.571342882: 7.85 covered, the 0.0013 dropped.
    const auto end = propagated(problem, problem.startState().get(), {5, 0}, 1);
    EXPECT_NEAR(realsOf(problem, end.get())[0], 0.01 + 5 * 1.57, 1e-9);
}

TEST(KinodynamicProblem, CheckReportsTheSystem) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "2D/BugTrap_dcar.cfg"));
    const ProblemCheck check = checkProblem(problem);
    EXPECT_TRUE(check.ok());
    const auto has = [&](const std::string& text) {
        for (const std::string& fact : check.facts)
            if (fact.find(text) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(
        has("kinodynamic system Dynamic car: state space SE(2) (weight 1) x R^2 (weight 0.3)"));
    EXPECT_TRUE(
        has("velocity bounds (not clamped: leaving them is invalid): speed [-1, 1], "
            "steering angle [-0.523599, 0.523599]"));
    EXPECT_TRUE(
        has("control bounds: acceleration [-0.5, 0.5], steering rate [-0.0349066, "
            "0.0349066]"));
    EXPECT_TRUE(has("propagation step 1.57812"));
    EXPECT_TRUE(has("controls held for 1 to 10 steps"));
    EXPECT_TRUE(has("position bounds: x [-55, 55] y [-55, 55], given by volume.*"));
}

}  // namespace
}  // namespace bench_mpi
