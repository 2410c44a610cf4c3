#include "problem_section.hpp"

#include <algorithm>
#include <cstdio>

#include "cfg_text.hpp"
#include "experiment_parameters.hpp"
#include "setting_list.hpp"
#include "setting_values.hpp"

namespace bench_mpi::config {
namespace {

const KeyList kProblemKeys = {"name",
                              "robot",
                              "world",
                              "start.x",
                              "start.y",
                              "start.z",
                              "start.theta",
                              "start.axis.x",
                              "start.axis.y",
                              "start.axis.z",
                              "goal.x",
                              "goal.y",
                              "goal.z",
                              "goal.theta",
                              "goal.axis.x",
                              "goal.axis.y",
                              "goal.axis.z",
                              "threshold",
                              "volume.min.x",
                              "volume.min.y",
                              "volume.min.z",
                              "volume.max.x",
                              "volume.max.y",
                              "volume.max.z",
                              "control",
                              "statespace",
                              "turningradius",
                              "objective",
                              "objective.threshold",
                              "solution_length"};

// A pose's keys after "start." / "goal.": SE2 uses the first three, SE3 all of them.
const KeyList kPoseKeys = {"x", "y", "theta", "z", "axis.x", "axis.y", "axis.z"};
constexpr std::size_t kPlanarPoseKeyCount = 3;
const KeyList kPoseNames = {"start", "goal"};

constexpr std::string_view kObjectiveNames = "length, max_min_clearance or mechanical_work";

std::size_t poseKeyCount(ProblemKind kind) {
    return kind == ProblemKind::SE2 ? kPlanarPoseKeyCount : kPoseKeys.size();
}

std::string poseKey(std::string_view pose, std::string_view key) {
    return std::string(pose) + "." + std::string(key);
}

// What a name's offending byte is called in a message.
std::string described(char c) {
    if (c == ' ') return "a space";
    const auto byte = static_cast<unsigned char>(c);
    if (byte > 0x20 && byte < 0x7f) return "'" + std::string(1, c) + "'";
    char text[] = "byte 0x00";
    std::snprintf(text, sizeof text, "byte 0x%02x", byte);
    return text;
}

}  // namespace

bool isExperimentNameCharacter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == '+' || c == '=';
}

namespace {

// The name becomes part of file names (<job>.<name>.log, <name>_<planner>_<run>.path) and
// OMPL's log reader keeps only its last word; every name OMPL.app ships fits this set.
std::string readName(const std::vector<Setting>& settings) {
    const Setting* name = findSetting(settings, "name");
    if (!name) return "NO_NAME";
    const std::string& value = name->value;
    if (value.empty()) {
        throw JobError(name->where,
                       "name is empty; give the experiment a name, or leave the key out to get "
                       "OMPL's NO_NAME");
    }
    constexpr std::string_view kRule =
        ": experiment names become file names, so they may hold only letters, digits, '_', "
        "'-', '.', '+' and '=', and start with a letter, digit or '_' (not a hidden file or an "
        "option)";
    const auto bad = std::find_if_not(value.begin(), value.end(), isExperimentNameCharacter);
    if (bad != value.end())
        throw JobError(name->where,
                       quotedSetting(*name) + " contains " + described(*bad) + std::string(kRule));
    if (std::string_view("-.+").find(value.front()) != std::string_view::npos)
        throw JobError(name->where, quotedSetting(*name) + " starts with " +
                                        described(value.front()) + std::string(kRule));
    if (value.size() > kMaxExperimentNameLength) {
        throw JobError(name->where, "name is " + std::to_string(value.size()) +
                                        " characters long; experiment names become file names, "
                                        "so they may have at most " +
                                        std::to_string(kMaxExperimentNameLength));
    }
    return value;
}

MeshFile readMesh(const Setting& setting, const std::filesystem::path& jobFolder) {
    return MeshFile{pathValue(setting, jobFolder), setting.value, setting.where};
}

// SE3 when any z or axis key is given (the user wants SE3), else SE2; either way every key of
// that kind must be there.
ProblemKind readKind(const std::vector<Setting>& settings, const SourceLocation& missingAt) {
    const Setting* spatialHint = nullptr;  // the first z or axis key in the file
    for (const auto pose : kPoseNames) {
        for (std::size_t k = kPlanarPoseKeyCount; k < kPoseKeys.size(); ++k) {
            const Setting* s = findSetting(settings, poseKey(pose, kPoseKeys[k]));
            if (s && (!spatialHint || s->where.line < spatialHint->where.line)) spatialHint = s;
        }
    }
    const ProblemKind kind = spatialHint ? ProblemKind::SE3 : ProblemKind::SE2;
    std::vector<std::string> missing;
    for (const auto pose : kPoseNames) {
        for (std::size_t k = 0; k < poseKeyCount(kind); ++k) {
            if (!findSetting(settings, poseKey(pose, kPoseKeys[k])))
                missing.push_back(poseKey(pose, kPoseKeys[k]));
        }
    }
    if (missing.empty()) return kind;
    if (spatialHint) {
        throw JobError(missingAt, "missing " + joinedList(missing) + ": " + spatialHint->key +
                                      " (line " + std::to_string(spatialHint->where.line) +
                                      ") makes this an SE3 problem, which needs x, y, z, axis.x, "
                                      "axis.y, axis.z and theta for both start and goal");
    }
    throw JobError(missingAt, "missing " + joinedList(missing) +
                                  ": an SE2 problem needs x, y and theta for both start and goal "
                                  "(an SE3 one also z, axis.x, axis.y and axis.z)");
}

Pose readPose(const std::vector<Setting>& settings, std::string_view pose, ProblemKind kind) {
    std::vector<double> values;
    for (std::size_t k = 0; k < poseKeyCount(kind); ++k)
        values.push_back(numberValue(*findSetting(settings, poseKey(pose, kPoseKeys[k]))));
    Pose result;
    result.where = findSetting(settings, poseKey(pose, "x"))->where;
    result.x = values[0];
    result.y = values[1];
    result.theta = values[2];
    if (kind == ProblemKind::SE2) return result;
    result.z = values[3];
    result.axisX = values[4];
    result.axisY = values[5];
    result.axisZ = values[6];
    if (result.axisX == 0 && result.axisY == 0 && result.axisZ == 0) {
        throw JobError(findSetting(settings, poseKey(pose, "axis.x"))->where,
                       std::string(pose) +
                           ".axis is (0, 0, 0); the rotation axis must not be the zero vector");
    }
    return result;
}

std::optional<Box> readVolume(const std::vector<Setting>& settings, ProblemKind kind) {
    const KeyList axes = kind == ProblemKind::SE2 ? KeyList{"x", "y"} : KeyList{"x", "y", "z"};
    if (kind == ProblemKind::SE2) {
        for (const char* key : {"volume.min.z", "volume.max.z"}) {
            if (const Setting* s = findSetting(settings, key)) {
                throw JobError(s->where, s->key +
                                             ": the volume of an SE2 problem has x and y "
                                             "bounds only");
            }
        }
    }
    const Setting* first = nullptr;
    std::vector<std::string> missing;
    for (const char* bound : {"volume.min.", "volume.max."}) {
        for (const auto axis : axes) {
            const std::string key = bound + std::string(axis);
            const Setting* s = findSetting(settings, key);
            if (!s)
                missing.push_back(key);
            else if (!first || s->where.line < first->where.line)
                first = s;
        }
    }
    if (!first) return std::nullopt;
    if (!missing.empty()) {
        throw JobError(first->where, "the volume is incomplete: missing " + joinedList(missing) +
                                         " (give volume.min and volume.max for each of " +
                                         joinedList(axes) + ")");
    }
    Box box;
    box.where = first->where;
    for (const auto axis : axes) {
        const Setting& min = *findSetting(settings, "volume.min." + std::string(axis));
        const Setting& max = *findSetting(settings, "volume.max." + std::string(axis));
        box.low.push_back(numberValue(min));
        box.high.push_back(numberValue(max));
        if (!(box.low.back() < box.high.back())) {
            throw JobError(min.where, quotedSetting(min) + " must be less than " +
                                          quotedSetting(max) + " (line " +
                                          std::to_string(max.where.line) + ")");
        }
    }
    return box;
}

StateSpaceKind stateSpaceKind(const Setting& setting, ProblemKind kind) {
    if (kind != ProblemKind::SE2) {
        throw JobError(setting.where,
                       quotedSetting(setting) + ": statespace applies to SE2 problems only");
    }
    if (setting.value == "dubins") return StateSpaceKind::Dubins;
    if (setting.value == "dubinssymmetric") return StateSpaceKind::DubinsSymmetric;
    if (setting.value == "reedsshepp") return StateSpaceKind::ReedsShepp;
    throw JobError(setting.where, quotedSetting(setting) +
                                      " is not a state space; use dubins, dubinssymmetric or "
                                      "reedsshepp (or leave it out for plain SE2)");
}

struct ControlSystemName {
    std::string_view name;  // the value of `control`
    ControlSystem system;
    ProblemKind kind;  // the problems it moves in
};

constexpr ControlSystemName kControlSystems[] = {
    {"kinematic_car", ControlSystem::KinematicCar, ProblemKind::SE2},
    {"dynamic_car", ControlSystem::DynamicCar, ProblemKind::SE2},
    {"blimp", ControlSystem::Blimp, ProblemKind::SE3},
    {"quadrotor", ControlSystem::Quadrotor, ProblemKind::SE3},
};

// OMPL.app plans geometrically when the value is unknown or does not fit the problem's kind;
// here both are errors.
ControlSystem controlSystem(const Setting& setting, ProblemKind kind) {
    std::vector<std::string_view> fitting;
    for (const ControlSystemName& entry : kControlSystems)
        if (entry.kind == kind) fitting.push_back(entry.name);
    const std::string kindName = kind == ProblemKind::SE2 ? "SE2" : "SE3";
    for (const ControlSystemName& entry : kControlSystems) {
        if (setting.value != entry.name) continue;
        if (entry.kind == kind) return entry.system;
        throw JobError(setting.where, quotedSetting(setting) + " moves in " +
                                          (entry.kind == ProblemKind::SE2 ? "SE2" : "SE3") +
                                          " problems, but this is an " + kindName +
                                          " problem; use " + joinedList(fitting));
    }
    throw JobError(setting.where, quotedSetting(setting) + " is not a system for an " + kindName +
                                      " problem; use " + joinedList(fitting) +
                                      " (or leave it out for geometric planning)");
}

}  // namespace

bool isDeclaredProblemKey(std::string_view key) { return contains(kProblemKeys, key); }

std::string problemKey(const Setting& setting) {
    if (isDeclaredProblemKey(setting.key) || isParameterKey(setting.key)) return setting.key;
    rejectMiscasedKey(setting, kProblemKeys);
    return lowerCase(setting.key);
}

ObjectiveKind objectiveKind(const Setting& setting) {
    if (valueStartsWith(setting, "length")) return ObjectiveKind::PathLength;
    if (valueStartsWith(setting, "max_min_clearance")) return ObjectiveKind::MaxMinClearance;
    if (valueStartsWith(setting, "mechanical_work")) return ObjectiveKind::MechanicalWork;
    throw JobError(setting.where, quotedSetting(setting) + " is not an objective; use " +
                                      std::string(kObjectiveNames) +
                                      " (OMPL.app matches the start of the value)");
}

ProblemSpec readProblem(const std::vector<Setting>& settings, const SourceLocation& missingAt,
                        const std::filesystem::path& jobFolder,
                        std::vector<std::string>& warnings) {
    ProblemSpec problem;
    problem.name = readName(settings);

    const Setting* robot = findSetting(settings, "robot");
    if (!robot) throw JobError(missingAt, "missing robot: give the robot's mesh file");
    problem.robot = readMesh(*robot, jobFolder);
    if (const Setting* world = findSetting(settings, "world"))
        problem.world = readMesh(*world, jobFolder);

    problem.kind = readKind(settings, missingAt);
    problem.start = readPose(settings, "start", problem.kind);
    problem.goal = readPose(settings, "goal", problem.kind);

    if (const Setting* threshold = findSetting(settings, "threshold"))
        problem.threshold = nonNegativeNumber(*threshold);
    problem.volume = readVolume(settings, problem.kind);

    if (const Setting* objective = findSetting(settings, "objective")) {
        problem.objective = objectiveKind(*objective);
        problem.objectiveAt = objective->where;
    }
    if (const Setting* threshold = findSetting(settings, "objective.threshold"))
        problem.objectiveThreshold = numberValue(*threshold);

    const Setting* control = findSetting(settings, "control");
    if (control) problem.control = controlSystem(*control, problem.kind);
    const Setting* stateSpace = findSetting(settings, "statespace");
    if (stateSpace && control) {
        throw JobError(stateSpace->where, quotedSetting(*stateSpace) +
                                              " does not apply to a control problem (" +
                                              quotedSetting(*control) + ", line " +
                                              std::to_string(control->where.line) +
                                              "): the system defines its own state space");
    }
    if (stateSpace) problem.stateSpace = stateSpaceKind(*stateSpace, problem.kind);
    if (const Setting* radius = findSetting(settings, "turningradius")) {
        if (!stateSpace) {
            throw JobError(radius->where,
                           "turningradius has no effect without statespace "
                           "(dubins, dubinssymmetric or reedsshepp)");
        }
        problem.turningRadius = positiveNumber(*radius);
    }

    if (const Setting* length = findSetting(settings, "solution_length")) {
        const std::string warning =
            length->where.str() + ": solution_length is ignored (OMPL.app ignores it too)";
        if (std::find(warnings.begin(), warnings.end(), warning) == warnings.end())
            warnings.push_back(warning);
    }

    for (const Setting& s : settings) {
        if (!isDeclaredProblemKey(s.key) && !isParameterKey(s.key)) problem.context.push_back(s);
    }
    return problem;
}

void checkObjectiveThresholds(const ProblemSpec& problem, const std::vector<Setting>& settings,
                              const std::vector<PlannerSpec>& planners) {
    if (problem.objective != ObjectiveKind::None) return;
    const Setting* threshold = findSetting(settings, "objective.threshold");
    for (auto p = planners.begin(); !threshold && p != planners.end(); ++p)
        threshold = findSetting(p->context, "objective.threshold");
    if (threshold) {
        throw JobError(threshold->where,
                       "objective.threshold has no effect without objective; "
                       "set objective to " +
                           std::string(kObjectiveNames));
    }
}

}  // namespace bench_mpi::config
