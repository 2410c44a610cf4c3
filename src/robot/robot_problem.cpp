// RobotProblem: a robot problem's job keys and files resolved into a group, a start and a goal.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bench_mpi/robot.hpp"

namespace bench_mpi {
namespace robot {
namespace {

std::string valueText(double value) {
    std::ostringstream text;
    text.precision(10);
    text << value;
    return text.str();
}

// Into [-pi, pi), SO(2)'s range.
double wrapped(double angle) {
    double value = std::fmod(angle, 2 * M_PI);
    if (value < -M_PI) value += 2 * M_PI;
    if (value >= M_PI) value -= 2 * M_PI;
    return value;
}

// A value as a state holds it: a continuous joint's wrapped, a bounded joint's put at a limit it
// passes by at most kJointLimitTolerance.
double tidied(const RobotJoint& joint, double value) {
    if (joint.type == JointType::Continuous) return wrapped(value);
    if (!joint.isBounded()) return value;
    if (value < joint.lower && value >= joint.lower - kJointLimitTolerance) return joint.lower;
    if (value > joint.upper && value <= joint.upper + kJointLimitTolerance) return joint.upper;
    return value;
}

bool withinLimits(const RobotJoint& joint, double value) {
    return !joint.isBounded() || (value >= joint.lower && value <= joint.upper);
}

std::string names(const std::vector<std::string>& list) {
    std::string text;
    for (const std::string& name : list) text += (text.empty() ? "" : ", ") + name;
    return text.empty() ? "none" : text;
}

// The problem's robot, before its scene and request are read: ignored_joints may name only
// joints it lacks.
std::shared_ptr<const RobotModel> modelFor(const RobotSceneSpec& spec, RobotModels& models) {
    std::shared_ptr<const RobotModel> robot = models.load(spec.urdf, spec.srdf);
    for (const std::string& joint : spec.ignoredJoints)
        if (robot->jointNamed(joint))
            throw JobError(spec.ignoredJointsAt, "ignored_joints names " + joint +
                                                     ", a joint of the robot " + robot->name() +
                                                     " (only joints it lacks can be ignored)");
    return robot;
}

}  // namespace
}  // namespace robot

void RobotStateMessage::applyTo(const RobotModel& robot, RobotConfiguration& configuration) const {
    for (const Value& value : values) {
        const RobotJoint& joint = robot.joints()[value.joint];
        // Fixed joints have no value to take (Panda's fingers), mimic ones follow their leader.
        if (joint.hasValue() && !joint.mimic)
            configuration.values[value.joint] = robot::tidied(joint, value.value);
    }
    for (const Transform& transform : transforms) {
        if (transform.joint)
            configuration.jointTransforms[*transform.joint] = transform.transform;
        else
            configuration.root = transform.transform;
    }
}

RobotProblem::RobotProblem(const RobotSceneSpec& spec, RobotModels& models)
    : robot_(robot::modelFor(spec, models)),
      scene_(
          std::make_unique<RobotScene>(RobotScene::load(spec.scene, *robot_, spec.ignoredJoints))),
      request_(MotionRequest::load(spec.request, *robot_, spec.ignoredJoints)) {
    const RobotModel& robot = *robot_;
    const SourceLocation requestFile{spec.request.asWritten, 0};
    std::string groupName = request_.group;
    SourceLocation groupAt{spec.request.asWritten, request_.groupLine};
    if (spec.group) {
        groupName = spec.group->value;
        groupAt = spec.group->where;
    } else if (groupName.empty()) {
        throw JobError(requestFile,
                       "the request has no group_name; name the planning group with group = in "
                       "the job (the SRDF defines " +
                           robot::names(robot.groupNames()) + ")");
    }
    group_ = robot.group(groupName);
    if (!group_)
        throw JobError(groupAt, "the SRDF " + spec.srdf.asWritten + " defines no group " +
                                    groupName + "; it defines " + robot::names(robot.groupNames()));
    if (group_->variables.empty())
        throw JobError(groupAt, "group " + groupName +
                                    " has no joint to plan for (its joints are fixed or mimic)");
    checker_ = std::make_unique<RobotCollisionChecker>(robot_, *scene_);

    start_ = robot.zeroConfiguration();
    scene_->robotState().applyTo(robot, start_);
    request_.start.applyTo(robot, start_);
    if (spec.start) start_ = withTarget(*spec.start, start_);

    if (spec.goal) {
        const RobotConfiguration goal = withTarget(*spec.goal, start_);
        GoalBox box;
        for (const std::size_t joint : group_->variables) {
            const double value = goal.values[joint];
            if (!robot::withinLimits(robot.joints()[joint], value))
                throw JobError(spec.goal->where, "the goal's " + robot.joints()[joint].name +
                                                     " = " + robot::valueText(value) +
                                                     " is outside its limits " +
                                                     robot.joints()[joint].limitsText());
            box.low.push_back(value);
            box.high.push_back(value);
            box.target.push_back(value);
        }
        goals_.push_back(std::move(box));
        goalSource_ = "the job's goal (" + spec.goal->where.str() + ")";
    } else {
        if (request_.goals.empty())
            throw JobError(requestFile,
                           "the request has no goal_constraints; give the job a goal =");
        for (const std::vector<JointConstraint>& constraints : request_.goals)
            goals_.push_back(goalBox(constraints));
        goalSource_ = "the request's joint constraints";
    }
    // Last: VAMP's checker chooses its cover of the scene's cylinders by the start and goals.
    if (spec.collisionBackend == RobotCollisionBackend::Vamp)
        vampChecker_ = std::make_unique<VampCollisionChecker>(*this, spec.collisionBackendAt);
}

RobotProblem::~RobotProblem() = default;

RobotConfiguration RobotProblem::withTarget(const JointTarget& target,
                                            const RobotConfiguration& base) const {
    const RobotModel& robot = *robot_;
    RobotConfiguration configuration = base;
    const auto set = [&](std::size_t joint, double value) {
        configuration.values[joint] = robot::tidied(robot.joints()[joint], value);
    };
    if (!target.groupState.empty()) {
        const auto* state = robot.groupState(group_->name, target.groupState);
        if (!state)
            throw JobError(target.where, "group " + group_->name + " has no group state " +
                                             target.groupState + " in the SRDF; it has " +
                                             robot::names(robot.groupStateNames(group_->name)));
        for (const auto& [joint, value] : *state) set(joint, value);
    }
    for (const auto& [name, value] : target.jointValues) {
        const std::optional<std::size_t> joint = robot.jointNamed(name);
        if (!joint)
            throw JobError(target.where, "the robot " + robot.name() + " has no joint " + name);
        const RobotJoint& named = robot.joints()[*joint];
        if (!named.hasValue())
            throw JobError(target.where, "joint " + name + " is " + jointTypeName(named.type) +
                                             " and has no value to give");
        if (named.mimic)
            throw JobError(target.where, "joint " + name + " mimics " +
                                             robot.joints()[named.mimic->leader].name +
                                             "; give that joint's value");
        set(*joint, value);
    }
    if (!target.groupValues.empty()) {
        if (target.groupValues.size() != group_->variables.size()) {
            std::vector<std::string> variables;
            for (const std::size_t joint : group_->variables)
                variables.push_back(robot.joints()[joint].name);
            throw JobError(target.where, std::to_string(target.groupValues.size()) +
                                             " values, but group " + group_->name + " has " +
                                             std::to_string(variables.size()) + " variables (" +
                                             robot::names(variables) + ")");
        }
        for (std::size_t i = 0; i < group_->variables.size(); ++i)
            set(group_->variables[i], target.groupValues[i]);
    }
    return configuration;
}

RobotProblem::GoalBox RobotProblem::goalBox(const std::vector<JointConstraint>& constraints) const {
    const RobotModel& robot = *robot_;
    const JobFile& file = request_.file;
    GoalBox box;
    for (const std::size_t variable : group_->variables) {
        const RobotJoint& joint = robot.joints()[variable];
        box.low.push_back(joint.type == JointType::Continuous ? -M_PI : joint.lower);
        box.high.push_back(joint.type == JointType::Continuous ? M_PI : joint.upper);
        box.target.push_back(start_.values[variable]);
    }
    for (const JointConstraint& constraint : constraints) {
        const RobotJoint& joint = robot.joints()[constraint.joint];
        const SourceLocation at{file.asWritten, constraint.line};
        const double position = robot::tidied(joint, constraint.position);
        if (!robot::withinLimits(joint, position))
            throw JobError(at, "the goal's " + joint.name + " = " +
                                   robot::valueText(constraint.position) +
                                   " is outside its limits " + joint.limitsText());
        const auto variable =
            std::find(group_->variables.begin(), group_->variables.end(), constraint.joint);
        if (variable == group_->variables.end()) {
            // A joint outside the group keeps its start value: the goal must hold it already.
            const double held = start_.values[constraint.joint];
            if (joint.mimic || held < position - constraint.below - 1e-12 ||
                held > position + constraint.above + 1e-12)
                throw JobError(at, "the goal constrains joint " + joint.name +
                                       ", which is not a variable of group " + group_->name +
                                       ", to " + robot::valueText(constraint.position) +
                                       "; the start holds it at " + robot::valueText(held));
            continue;
        }
        const std::size_t i = static_cast<std::size_t>(variable - group_->variables.begin());
        box.target[i] = position;
        box.low[i] = position - constraint.below;
        box.high[i] = position + constraint.above;
        if (joint.isBounded()) {
            box.low[i] = std::max(box.low[i], joint.lower);
            box.high[i] = std::min(box.high[i], joint.upper);
        }
    }
    return box;
}

std::vector<double> RobotProblem::startValues() const {
    std::vector<double> values;
    for (const std::size_t joint : group_->variables) values.push_back(start_.values[joint]);
    return values;
}

std::string RobotProblem::goalSource() const { return goalSource_; }

void RobotProblem::setGroupValues(const double* values, RobotConfiguration& configuration) const {
    for (std::size_t i = 0; i < group_->variables.size(); ++i)
        configuration.values[group_->variables[i]] = values[i];
}

std::optional<std::string> RobotProblem::outsideLimits(
    const RobotConfiguration& configuration) const {
    for (const std::size_t variable : group_->variables) {
        const RobotJoint& joint = robot_->joints()[variable];
        const double value = configuration.values[variable];
        if (!robot::withinLimits(joint, robot::tidied(joint, value)))
            return joint.name + " = " + robot::valueText(value) + " is outside its limits " +
                   joint.limitsText();
    }
    return std::nullopt;
}

std::optional<std::string> RobotProblem::whyInvalid(const RobotConfiguration& configuration) const {
    if (std::optional<std::string> limits = outsideLimits(configuration)) return limits;
    return checker_->contact(configuration);
}

}  // namespace bench_mpi
