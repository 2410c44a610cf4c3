// `bench_mpi check`: what the problem is made of, and whether its start, goal and a path file's
// states and motions are valid under the problem's own checker and motion validator.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "bench_mpi/problem.hpp"
#include "kinodynamic_systems.hpp"
#include "problem_geometry.hpp"

namespace bench_mpi {

using namespace problem;  // the module's internals

namespace ob = ompl::base;
namespace oc = ompl::control;

std::size_t PathCheck::invalidStates() const {
    return std::count_if(states.begin(), states.end(), [](const auto& s) { return !s.valid(); });
}

std::size_t PathCheck::invalidMotions() const {
    return std::count_if(motions.begin(), motions.end(), [](const auto& m) { return !m.valid; });
}

namespace {

std::string point(const Eigen::Vector3f& p) {
    std::ostringstream text;
    text << '(' << p.x() << ", " << p.y() << ", " << p.z() << ')';
    return text.str();
}

std::string meshName(const MeshFile& file) {
    return "'" + file.asWritten + "' (" + file.path.string() + ")";
}

std::string boundsFact(const ProblemSpec& problem, const PositionBounds& bounds) {
    std::ostringstream text;
    text << "position bounds:";
    const char* const axisNames[] = {"x", "y", "z"};
    for (std::size_t axis = 0; axis < bounds.box.low.size(); ++axis)
        text << ' ' << axisNames[axis] << " [" << bounds.box.low[axis] << ", "
             << bounds.box.high[axis] << ']';
    switch (bounds.source) {
        case BoundsSource::Volume:
            text << ", given by volume.* (" << problem.volume->where.str() << ')';
            break;
        case BoundsSource::World:
            text << (problem.volume
                         ? ", inferred from the world's vertices (volume.* spans no volume)"
                         : ", inferred from the world's vertices (no volume.*)");
            break;
        case BoundsSource::StartAndGoal:
            // OMPL.app grows a zero box, so the origin is inside too.
            text << ", spanned by the origin, start and goal (no world, no usable volume.*)";
            break;
    }
    if (bounds.enlarged) text << ", enlarged to contain start and goal";
    return text.str();
}

std::string axesText(const std::vector<BoundedAxis>& axes) {
    std::ostringstream text;
    for (const BoundedAxis& axis : axes)
        text << (&axis == &axes.front() ? "" : ", ") << axis.name << " [" << axis.low << ", "
             << axis.high << ']';
    return text.str();
}

// What a control problem adds: the system, its velocity and control bounds, its propagation.
void addSystemFacts(const Problem& problem, std::vector<std::string>& facts) {
    const KinodynamicSystem& system = kinodynamicSystem(problem.spec().problem.control);
    std::ostringstream space;
    space << "kinodynamic system " << system.name << ": state space "
          << (system.kind == ProblemKind::SE2 ? "SE(2)" : "SE(3)") << " (weight 1)";
    for (const VelocityPart& part : system.velocityParts) {
        space << " x R^" << part.axes.size() << " (weight " << part.weight << ')';
    }
    facts.push_back(space.str());
    for (const VelocityPart& part : system.velocityParts)
        facts.push_back(std::string("velocity bounds") +
                        (system.clampsVelocities ? " (clamped after each step): "
                                                 : " (not clamped: leaving them is invalid): ") +
                        axesText(part.axes));
    facts.push_back("control bounds: " + axesText(system.controls));
    const auto& si = static_cast<const oc::SpaceInformation&>(*problem.spaceInformation());
    std::ostringstream propagation;
    propagation << "propagation step " << si.getPropagationStepSize()
                << " (RK4 steps of 0.01; odeint drops the remainder of each step), controls "
                   "held for "
                << si.getMinControlDuration() << " to " << si.getMaxControlDuration() << " steps";
    facts.push_back(propagation.str());
}

std::string spaceFact(const ProblemSpec& problem) {
    if (problem.kind == ProblemKind::SE3) return "state space SE(3)";
    std::ostringstream radiusText;
    radiusText << " (turning radius " << problem.turningRadius << ')';
    const std::string radius = radiusText.str();
    switch (problem.stateSpace) {
        case StateSpaceKind::Dubins:
            return "state space Dubins" + radius;
        case StateSpaceKind::DubinsSymmetric:
            return "state space symmetric Dubins" + radius;
        case StateSpaceKind::ReedsShepp:
            return "state space Reeds-Shepp" + radius;
        case StateSpaceKind::SE2:
            break;
    }
    return "state space SE(2)";
}

StateCheck checkState(const Problem& problem, std::string what, const ob::State* state) {
    StateCheck check;
    check.what = std::move(what);
    const Eigen::Isometry3d pose = problem.robotPose(state);
    check.inBounds = problem.spaceInformation()->satisfiesBounds(state);
    check.collisionFree = !problem.scene().inCollision(pose);
    check.clearance = problem.scene().clearance(pose);
    return check;
}

}  // namespace

ProblemCheck checkProblem(Problem& problem) {
    const ProblemSpec& spec = problem.spec().problem;
    ProblemCheck check;
    // `check` is a one-off command: loading the meshes again keeps Problem free of what only
    // this report needs.
    const Mesh robot = loadMesh(spec.robot);
    check.facts.push_back("robot " + meshName(spec.robot) + ": " +
                          std::to_string(robot.vertices().size()) + " vertices, " +
                          std::to_string(robot.triangleCount()) + " triangles, reference point " +
                          point(robotShift(robot, spec.kind)));
    std::optional<Mesh> world;
    if (spec.world) {
        world = loadMesh(*spec.world);
        check.facts.push_back("world " + meshName(*spec.world) + ": " +
                              std::to_string(world->triangleCount()) + " triangles");
    } else {
        check.facts.push_back("no world: every state within the bounds is valid");
    }
    if (problem.isControl())
        addSystemFacts(problem, check.facts);
    else
        check.facts.push_back(spaceFact(spec));
    check.facts.push_back(boundsFact(spec, positionBounds(spec, world ? &*world : nullptr)));
    check.start = checkState(problem, "start", problem.startState().get());
    check.goal = checkState(problem, "goal", problem.goalState().get());
    return check;
}

namespace {

struct PathLine {
    int line = 0;
    std::vector<double> values;
};

std::vector<PathLine> readPathFile(const std::filesystem::path& pathFile) {
    std::ifstream in(pathFile);
    if (!in) throw JobError({pathFile.string(), 0}, "cannot read the path file");
    std::vector<PathLine> lines;
    std::string text;
    for (int number = 1; std::getline(in, text); ++number) {
        PathLine line{number, {}};
        std::istringstream words(text);
        for (std::string word; words >> word;) {
            double value = 0;
            const auto [end, error] =
                std::from_chars(word.data(), word.data() + word.size(), value);
            if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(value))
                throw JobError({pathFile.string(), number},
                               "'" + word + "' is not a finite number");
            line.values.push_back(value);
        }
        if (!line.values.empty()) lines.push_back(std::move(line));
    }
    if (lines.empty()) throw JobError({pathFile.string(), 0}, "the path file holds no states");
    return lines;
}

// SO2's own rule (SO2StateSpace::enforceBounds): into [-pi, pi).
double wrappedYaw(double yaw) {
    double wrapped = std::fmod(yaw, 2.0 * M_PI);
    if (wrapped < -M_PI)
        wrapped += 2.0 * M_PI;
    else if (wrapped >= M_PI)
        wrapped -= 2.0 * M_PI;
    return wrapped;
}

// What readers of rounded files must do to a pose: wrap the yaw (GUI files may end at +pi, as
// Barriers.path does) and renormalise the quaternion (Twistycooler.path is off by 7e-7).
void tidyPose(ProblemKind kind, ob::State* pose, const SourceLocation& where) {
    if (kind == ProblemKind::SE2) {
        auto& se2 = *pose->as<ob::SE2StateSpace::StateType>();
        se2.setYaw(wrappedYaw(se2.getYaw()));
        return;
    }
    auto& q = pose->as<ob::SE3StateSpace::StateType>()->rotation();
    const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (norm == 0) throw JobError(where, "the quaternion is zero");
    q.x /= norm;
    q.y /= norm;
    q.z /= norm;
    q.w /= norm;
}

// The state a line's first numbers give.
ob::ScopedState<> lineState(const Problem& problem, const PathLine& line,
                            const SourceLocation& where) {
    const ob::StateSpacePtr& space = problem.spaceInformation()->getStateSpace();
    ob::ScopedState<> state(space);
    const std::size_t reals = space->getValueLocations().size();
    space->copyFromReals(state.get(),
                         std::vector<double>(line.values.begin(), line.values.begin() + reals));
    ob::State* pose = state.get();
    if (problem.isControl()) pose = poseOf(kinodynamicSystem(problem.spec().problem.control), pose);
    tidyPose(problem.spec().problem.kind, pose, where);
    return state;
}

void checkGeometricColumns(ProblemKind kind, const PathLine& line, const SourceLocation& where) {
    const std::size_t expected = kind == ProblemKind::SE2 ? 3 : 7;
    const std::size_t other = kind == ProblemKind::SE2 ? 7 : 3;
    if (line.values.size() == other)
        throw JobError(
            where, std::string("a ") + (kind == ProblemKind::SE2 ? "SE3" : "SE2") +
                       " state, but the problem is " +
                       (kind == ProblemKind::SE2 ? "SE2 (x y yaw)" : "SE3 (x y z qx qy qz qw)"));
    if (line.values.size() != expected)
        throw JobError(where,
                       std::to_string(line.values.size()) + " numbers, expected " +
                           (kind == ProblemKind::SE2 ? "3 (x y yaw)" : "7 (x y z qx qy qz qw)"));
}

// One line of a control path (spec 10.1): the state, then what led to it from the line before.
struct ControlLine {
    int line = 0;
    ob::ScopedState<> state;
    std::vector<double> control;
    double duration = 0;
};

std::vector<ControlLine> readControlPath(const Problem& problem, const std::vector<PathLine>& lines,
                                         const std::filesystem::path& pathFile) {
    const auto& si = static_cast<const oc::SpaceInformation&>(*problem.spaceInformation());
    const std::size_t stateColumns = si.getStateSpace()->getValueLocations().size();
    const std::size_t controlColumns = si.getControlSpace()->getDimension();
    const std::size_t columns = stateColumns + controlColumns + 1;
    std::vector<ControlLine> path;
    for (const PathLine& line : lines) {
        const SourceLocation where{pathFile.string(), line.line};
        // printAsMatrix writes a path without controls as its one state alone.
        const bool lone = lines.size() == 1 && line.values.size() == stateColumns;
        if (line.values.size() != columns && !lone)
            throw JobError(where, std::to_string(line.values.size()) + " numbers, expected " +
                                      std::to_string(columns) +
                                      " for this control problem: " + std::to_string(stateColumns) +
                                      " of the state, " + std::to_string(controlColumns) +
                                      " of the control, then its duration");
        ControlLine entry{line.line, lineState(problem, line, where), {}, 0};
        if (!lone) {
            entry.control.assign(line.values.begin() + stateColumns, line.values.end() - 1);
            entry.duration = line.values.back();
        }
        const bool zeroControl = std::all_of(entry.control.begin(), entry.control.end(),
                                             [](double u) { return u == 0; });
        if (path.empty() && !(zeroControl && entry.duration == 0))
            throw JobError(where,
                           "the first line is the start state, followed by zeros for the "
                           "control and its duration");
        if (entry.duration < 0) throw JobError(where, "the control's duration is negative");
        path.push_back(std::move(entry));
    }
    return path;
}

// Printed with 6 significant digits, a value may exceed its bound by half a unit of the last
// digit.
bool withinPrintedBounds(double value, double low, double high) {
    constexpr double halfLastDigit = 5e-6;
    return value >= low - halfLastDigit * std::abs(low) &&
           value <= high + halfLastDigit * std::abs(high);
}

// Propagates the control of `to` from `from`'s state as planners do (propagateWhileValid) and
// says what is wrong, or nothing.
std::string controlMotionProblem(const Problem& problem, const ControlLine& from,
                                 const ControlLine& to) {
    const auto& si = static_cast<const oc::SpaceInformation&>(*problem.spaceInformation());
    const auto& bounds = si.getControlSpace()->as<oc::RealVectorControlSpace>()->getBounds();
    const std::vector<BoundedAxis>& axes =
        kinodynamicSystem(problem.spec().problem.control).controls;
    oc::Control* control = si.allocControl();
    std::string why;
    auto* values = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    for (std::size_t i = 0; i < to.control.size(); ++i) {
        values[i] = to.control[i];
        if (why.empty() && !withinPrintedBounds(to.control[i], bounds.low[i], bounds.high[i])) {
            std::ostringstream text;
            text << "control " << axes[i].name << " = " << to.control[i] << " is outside ["
                 << bounds.low[i] << ", " << bounds.high[i] << ']';
            why = text.str();
        }
    }
    // PathControl's own rounding of a duration to whole propagation steps.
    const int steps = static_cast<int>(std::floor(0.5 + to.duration / si.getPropagationStepSize()));
    ob::ScopedState<> end(si.getStateSpace());
    const unsigned valid = si.propagateWhileValid(from.state.get(), control, steps, end.get());
    si.freeControl(control);
    if (!why.empty()) return why;
    if (valid < static_cast<unsigned>(steps))
        return "propagation step " + std::to_string(valid + 1) + " of " + std::to_string(steps) +
               " is invalid";
    const double miss = si.distance(end.get(), to.state.get());
    if (miss > kControlPathTolerance * si.getMaximumExtent()) {
        std::ostringstream text;
        text << "propagating the control for " << steps << " steps ends " << miss
             << " from this line's state";
        return text.str();
    }
    return "";
}

}  // namespace

PathCheck checkPath(Problem& problem, const std::filesystem::path& pathFile) {
    const std::vector<PathLine> lines = readPathFile(pathFile);
    // The global context decides the motion resolution (longest_valid_segment_fraction, ...)
    // and, for control problems, the propagation step.
    problem.prepare(problem.spec().problem.context);
    const ob::SpaceInformationPtr& si = problem.spaceInformation();
    const ProblemKind kind = problem.spec().problem.kind;

    PathCheck check;
    check.minClearance = std::numeric_limits<double>::infinity();
    const auto checkLineState = [&](int line, const ob::State* state) {
        check.states.push_back(checkState(problem, "path line " + std::to_string(line), state));
        check.minClearance = std::min(check.minClearance, check.states.back().clearance);
    };
    if (problem.isControl()) {
        const std::vector<ControlLine> path = readControlPath(problem, lines, pathFile);
        for (const ControlLine& line : path) checkLineState(line.line, line.state.get());
        for (std::size_t i = 1; i < path.size(); ++i) {
            std::string why = controlMotionProblem(problem, path[i - 1], path[i]);
            const bool valid = why.empty();
            check.motions.push_back({path[i - 1].line, path[i].line, valid, std::move(why)});
        }
        check.goalDistance = si->distance(path.back().state.get(), problem.goalState().get());
        return check;
    }
    std::vector<ob::ScopedState<>> states;
    for (const PathLine& line : lines) {
        const SourceLocation where{pathFile.string(), line.line};
        checkGeometricColumns(kind, line, where);
        states.push_back(lineState(problem, line, where));
        checkLineState(line.line, states.back().get());
    }
    for (std::size_t i = 1; i < states.size(); ++i)
        check.motions.push_back({lines[i - 1].line, lines[i].line,
                                 si->checkMotion(states[i - 1].get(), states[i].get()), ""});
    check.goalDistance = si->distance(states.back().get(), problem.goalState().get());
    return check;
}

}  // namespace bench_mpi
