// checkPath on control paths (docs/path-files.md): the file format OMPL's
// PathControl::printAsMatrix writes, re-propagated control by control.

#include <algorithm>
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "bench_mpi/problem.hpp"
#include "free_space_experiment.hpp"

namespace bench_mpi {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;
using test::freeSpaceExperiment;

// A path of up to `controls` random controls, each held for 1 to 3 steps, from the start, every
// step valid, as save_paths writes it: interpolated, then printAsMatrix. (Short holds: the
// quadrotor falls until it has turned over, and must not reach the floor too soon.)
std::string randomPathText(Problem& problem, int controls) {
    const auto si = std::static_pointer_cast<oc::SpaceInformation>(problem.spaceInformation());
    oc::PathControl path(si);
    const oc::ControlSamplerPtr sampler = si->allocControlSampler();
    ompl::RNG rng(7);
    oc::Control* control = si->allocControl();
    ob::ScopedState<> from = problem.startState(), to(si->getStateSpace());
    path.append(from.get());
    for (int attempt = 0; attempt < 1000 && static_cast<int>(path.getControlCount()) < controls;
         ++attempt) {
        sampler->sample(control);
        const int steps = rng.uniformInt(1, 3);
        if (si->propagateWhileValid(from.get(), control, steps, to.get()) !=
            static_cast<unsigned>(steps))
            continue;
        path.append(to.get(), control, steps * si->getPropagationStepSize());
        from = to;
    }
    si->freeControl(control);
    EXPECT_GE(path.getControlCount(), 3u);
    path.interpolate();
    std::ostringstream text;
    path.printAsMatrix(text);
    return text.str();
}

std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string joinedLines(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

// Replaces the `column`-th number (0-based) of `line`.
std::string withNumber(const std::string& line, std::size_t column, const std::string& number) {
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string word; in >> word;) words.push_back(word);
    words.at(column) = number;
    std::string text;
    for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
    return text;
}

const ControlSystem kSystems[] = {ControlSystem::KinematicCar, ControlSystem::DynamicCar,
                                  ControlSystem::Blimp, ControlSystem::Quadrotor};

TEST(ControlPathCheck, PathsAsSavePathsWritesThemAreValidForEverySystem) {
    const test::ScratchDir dir;
    for (ControlSystem system : kSystems) {
        SCOPED_TRACE(static_cast<int>(system));
        Problem problem(freeSpaceExperiment(dir, system));
        const std::string text = randomPathText(problem, 6);
        const PathCheck check = checkPath(problem, dir.write("path.path", text));
        const std::size_t lines = linesOf(text).size();
        EXPECT_EQ(check.states.size(), lines);
        EXPECT_EQ(check.motions.size(), lines - 1);
        EXPECT_EQ(check.invalidStates(), 0u);
        EXPECT_EQ(check.invalidMotions(), 0u);
        for (const MotionCheck& motion : check.motions) EXPECT_EQ(motion.why, "") << motion.toLine;
    }
}

TEST(ControlPathCheck, AChangedControlDoesNotReproduceTheNextState) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::KinematicCar));
    std::vector<std::string> lines = linesOf(randomPathText(problem, 4));
    // Line 3: x y yaw speed steering duration. The controls are random (OMPL's sampler), so
    // the new one is the opposite full speed: a motion it cannot reproduce, whatever it was.
    std::istringstream words(lines[2]);
    double x, y, yaw, speed;
    words >> x >> y >> yaw >> speed;
    lines[2] = withNumber(lines[2], 3, speed < 0 ? "4.5" : "-4.5");
    const PathCheck check = checkPath(problem, dir.write("path.path", joinedLines(lines)));
    EXPECT_EQ(check.invalidMotions(), 1u);
    EXPECT_FALSE(check.motions[1].valid);
    EXPECT_EQ(check.motions[1].fromLine, 2);
    EXPECT_EQ(check.motions[1].toLine, 3);
    EXPECT_NE(check.motions[1].why.find("propagating the control for 1 steps ends "),
              std::string::npos)
        << check.motions[1].why;
}

TEST(ControlPathCheck, AControlOutsideItsBoundsIsInvalid) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::KinematicCar));
    std::vector<std::string> lines = linesOf(randomPathText(problem, 3));
    lines[1] = withNumber(lines[1], 3, "6");
    const PathCheck check = checkPath(problem, dir.write("path.path", joinedLines(lines)));
    EXPECT_EQ(check.motions[0].why, "control speed = 6 is outside [-5, 5]");
}

TEST(ControlPathCheck, AMotionThroughAnObstacleIsInvalid) {
    const test::ScratchDir dir;
    Problem open(freeSpaceExperiment(dir, ControlSystem::KinematicCar));
    // Straight ahead at speed 5 for 10 steps of 0.2986 (0.29 integrated): from x = -5 to 9.5.
    const std::string text = "-5 0 0 0 0 0\n9.5 0 0 5 0 2.98551\n";
    EXPECT_EQ(checkPath(open, dir.write("straight.path", text)).invalidMotions(), 0u);

    ExperimentSpec walled = freeSpaceExperiment(dir, ControlSystem::KinematicCar);
    // A wall from x = -1 to 1: after step 3 (x = -0.65) the cube is in it.
    walled.problem.world = MeshFile{
        dir.write("wall.obj", test::boxObj(-1, -10, -1, 1, 10, 2)), "wall.obj", {"free.cfg", 3}};
    Problem blocked(walled);
    const PathCheck check = checkPath(blocked, dir.write("straight.path", text));
    EXPECT_EQ(check.invalidStates(), 0u);  // both ends are clear of the wall
    EXPECT_EQ(check.motions.at(0).why, "propagation step 3 of 10 is invalid");
}

TEST(ControlPathCheck, AStartWithoutControlsIsOneState) {
    const test::ScratchDir dir;
    Problem problem(freeSpaceExperiment(dir, ControlSystem::KinematicCar));
    // printAsMatrix of a path without controls: the state alone, without a newline.
    const PathCheck check = checkPath(problem, dir.write("start.path", "-5 0 0 "));
    EXPECT_EQ(check.states.size(), 1u);
    EXPECT_TRUE(check.motions.empty());
    EXPECT_NEAR(check.goalDistance, 10, 1e-12);
}

TEST(ControlPathCheck, MalformedFilesAreJobErrorsAtTheLine) {
    const test::ScratchDir dir;
    Problem car(freeSpaceExperiment(dir, ControlSystem::DynamicCar));
    const auto expectError = [&](const std::string& text, int line, const std::string& message) {
        SCOPED_TRACE(text);
        const auto file = dir.write("bad.path", text);
        try {
            checkPath(car, file);
            ADD_FAILURE() << "no error";
        } catch (const JobError& e) {
            EXPECT_EQ(e.where().line, line);
            EXPECT_EQ(e.message(), message);
        }
    };
    expectError("-5 0 0\n", 1,
                "3 numbers, expected 8 for this control problem: 5 of the state, 2 of the "
                "control, then its duration");
    expectError("-5 0 0 0 0 0 0 0\n-4 0 0 0.1 0 0.5 0\n", 2,
                "7 numbers, expected 8 for this control problem: 5 of the state, 2 of the "
                "control, then its duration");
    expectError("-5 0 0 0 0 0.5 0 0.3\n", 1,
                "the first line is the start state, followed by zeros for the control and its "
                "duration");
    expectError("-5 0 0 0 0 0 0 0\n-4 0 0 0.1 0 0.5 0 -0.3\n", 2,
                "the control's duration is negative");
}

// How far re-propagating each line's control, for its duration, from the previous line's
// printed state ends from the line's printed state, relative to the space's maximum extent:
// the worst over the path.
double worstRelativeMiss(Problem& problem, const std::string& text) {
    const auto si = std::static_pointer_cast<oc::SpaceInformation>(problem.spaceInformation());
    const ob::StateSpacePtr& space = si->getStateSpace();
    const std::size_t stateValues = space->getValueLocations().size();
    std::vector<ob::ScopedState<>> states;
    std::vector<std::vector<double>> controls;
    std::vector<double> durations;
    for (const std::string& line : linesOf(text)) {
        std::istringstream words(line);
        std::vector<double> values;
        for (double value; words >> value;) values.push_back(value);
        ob::ScopedState<> state(space);
        space->copyFromReals(state.get(), {values.begin(), values.begin() + stateValues});
        // The file's quaternions are rounded too; readers renormalise them, as checkPath does.
        if (problem.spec().problem.kind == ProblemKind::SE3) {
            auto& q =
                state->as<ob::CompoundState>()->as<ob::SE3StateSpace::StateType>(0)->rotation();
            const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
            q.x /= norm;
            q.y /= norm;
            q.z /= norm;
            q.w /= norm;
        }
        states.push_back(state);
        controls.emplace_back(values.begin() + stateValues, values.end() - 1);
        durations.push_back(values.back());
    }
    oc::Control* control = si->allocControl();
    ob::ScopedState<> end(space);
    double worst = 0;
    for (std::size_t i = 1; i < states.size(); ++i) {
        for (std::size_t j = 0; j < controls[i].size(); ++j)
            control->as<oc::RealVectorControlSpace::ControlType>()->values[j] = controls[i][j];
        const auto steps =
            static_cast<unsigned>(std::lround(durations[i] / si->getPropagationStepSize()));
        si->propagate(states[i - 1].get(), control, steps, end.get());
        worst = std::max(worst, si->distance(end.get(), states[i].get()) / si->getMaximumExtent());
    }
    si->freeControl(control);
    return worst;
}

// save_paths writes 6 significant digits, so re-propagating a saved path cannot land exactly
// on its states; checkPath's tolerance must absorb that with a wide margin (problem.hpp).
TEST(ControlPathCheck, PrintedPathsMissTheirStatesByFarLessThanTheTolerance) {
    const test::ScratchDir dir;
    for (ControlSystem system : kSystems) {
        SCOPED_TRACE(static_cast<int>(system));
        Problem problem(freeSpaceExperiment(dir, system));
        double worst = 0;
        for (int path = 0; path < 30; ++path)
            worst = std::max(worst, worstRelativeMiss(problem, randomPathText(problem, 10)));
        EXPECT_GT(worst, 0);  // the rounding is real: a tolerance of 0 would reject good paths
        EXPECT_LT(worst, kControlPathTolerance / 10) << "worst miss " << worst << " x the extent";
    }
}

}  // namespace
}  // namespace bench_mpi
