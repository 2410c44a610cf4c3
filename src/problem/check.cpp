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

#include "bench_mpi/problem.hpp"
#include "problem_geometry.hpp"

namespace bench_mpi {

namespace ob = ompl::base;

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

ob::ScopedState<> pathState(const ob::StateSpacePtr& space, ProblemKind kind, const PathLine& line,
                            const std::filesystem::path& pathFile) {
    const std::size_t expected = kind == ProblemKind::SE2 ? 3 : 7;
    const std::size_t other = kind == ProblemKind::SE2 ? 7 : 3;
    const SourceLocation where{pathFile.string(), line.line};
    if (line.values.size() == other)
        throw JobError(
            where, std::string("a ") + (kind == ProblemKind::SE2 ? "SE3" : "SE2") +
                       " state, but the problem is " +
                       (kind == ProblemKind::SE2 ? "SE2 (x y yaw)" : "SE3 (x y z qx qy qz qw)"));
    if (line.values.size() != expected)
        throw JobError(where,
                       std::to_string(line.values.size()) + " numbers, expected " +
                           (kind == ProblemKind::SE2 ? "3 (x y yaw)" : "7 (x y z qx qy qz qw)"));
    const std::vector<double>& v = line.values;
    ob::ScopedState<> state(space);
    if (kind == ProblemKind::SE2) {
        auto& se2 = *state->as<ob::SE2StateSpace::StateType>();
        se2.setXY(v[0], v[1]);
        se2.setYaw(wrappedYaw(v[2]));  // GUI files may end at +pi (Barriers.path)
        return state;
    }
    // Shipped files round quaternions (Twistycooler.path is off by 7e-7), so renormalise.
    const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
    if (norm == 0) throw JobError(where, "the quaternion is zero");
    auto& se3 = *state->as<ob::SE3StateSpace::StateType>();
    se3.setXYZ(v[0], v[1], v[2]);
    se3.rotation().x = v[3] / norm;
    se3.rotation().y = v[4] / norm;
    se3.rotation().z = v[5] / norm;
    se3.rotation().w = v[6] / norm;
    return state;
}

}  // namespace

PathCheck checkPath(Problem& problem, const std::filesystem::path& pathFile) {
    const std::vector<PathLine> lines = readPathFile(pathFile);
    // The global context decides the motion resolution (longest_valid_segment_fraction, ...).
    problem.prepare(problem.spec().problem.context);
    const ob::SpaceInformationPtr& si = problem.spaceInformation();

    std::vector<ob::ScopedState<>> states;
    PathCheck check;
    check.minClearance = std::numeric_limits<double>::infinity();
    for (const PathLine& line : lines) {
        states.push_back(
            pathState(si->getStateSpace(), problem.spec().problem.kind, line, pathFile));
        check.states.push_back(
            checkState(problem, "path line " + std::to_string(line.line), states.back().get()));
        check.minClearance = std::min(check.minClearance, check.states.back().clearance);
    }
    for (std::size_t i = 1; i < states.size(); ++i)
        check.motions.push_back({lines[i - 1].line, lines[i].line,
                                 si->checkMotion(states[i - 1].get(), states[i].get())});
    check.goalDistance = si->distance(states.back().get(), problem.goalState().get());
    return check;
}

}  // namespace bench_mpi
