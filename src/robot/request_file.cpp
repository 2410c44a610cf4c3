// A motion plan request file (moveit_msgs/MotionPlanRequest, docs/robots.md): group_name,
// start_state, goal_constraints of joint constraints; allowed_planning_time and planner_id kept
// for the record.

#include "yaml_file.hpp"

namespace bench_mpi {

MotionRequest MotionRequest::load(const JobFile& file, const RobotModel& robot,
                                  const std::vector<std::string>& ignoredJoints) {
    const robot::YamlFile yaml(file, "motion plan request");
    const YAML::Node& root = yaml.root();
    MotionRequest request;
    request.file = file;
    if (const YAML::Node group = yaml.field(root, "group_name"); group.IsDefined()) {
        request.group = yaml.text(group, "group_name");
        request.groupLine = yaml.at(group).line;
    }
    request.start = yaml.robotState(yaml.field(root, "start_state"), robot, ignoredJoints);
    if (const YAML::Node time = yaml.field(root, "allowed_planning_time"); time.IsDefined())
        request.allowedPlanningTime = yaml.number(time, "allowed_planning_time");
    if (const YAML::Node planner = yaml.field(root, "planner_id"); planner.IsDefined())
        request.plannerId = yaml.text(planner, "planner_id");

    for (const YAML::Node& goal :
         yaml.items(yaml.field(root, "goal_constraints"), "goal_constraints")) {
        for (const char* other :
             {"position_constraints", "orientation_constraints", "visibility_constraints"}) {
            const YAML::Node constraints = yaml.field(goal, other);
            if (!yaml.items(constraints, other).empty())
                yaml.fail(constraints, std::string(other) +
                                           ": bench_mpi plans for joint constraints only (a goal "
                                           "in the joint space)");
        }
        std::vector<JointConstraint> joints;
        for (const YAML::Node& constraint :
             yaml.items(yaml.field(goal, "joint_constraints"), "joint_constraints")) {
            const YAML::Node name = yaml.required(constraint, "joint_name");
            const std::string jointName = yaml.text(name, "joint_name");
            const std::optional<std::size_t> joint = robot.jointNamed(jointName);
            if (!joint) yaml.fail(name, "the robot " + robot.name() + " has no joint " + jointName);
            if (!robot.joints()[*joint].hasValue())
                yaml.fail(name, "joint " + jointName + " is " +
                                    jointTypeName(robot.joints()[*joint].type) +
                                    ": a joint constraint needs a joint with a value");
            for (const JointConstraint& earlier : joints)
                if (earlier.joint == *joint)
                    yaml.fail(name, "a second constraint on joint " + jointName +
                                        " in one goal (line " + std::to_string(earlier.line) + ")");
            JointConstraint added;
            added.joint = *joint;
            added.line = yaml.at(name).line;
            added.position = yaml.number(yaml.required(constraint, "position"), "position");
            for (const auto& [key, tolerance] : {std::pair{"tolerance_above", &added.above},
                                                 std::pair{"tolerance_below", &added.below}}) {
                const YAML::Node node = yaml.field(constraint, key);
                if (!node.IsDefined()) continue;
                *tolerance = yaml.number(node, key);
                if (*tolerance < 0) yaml.fail(node, std::string(key) + " must be 0 or more");
            }
            joints.push_back(added);
        }
        if (joints.empty())
            yaml.fail(goal, "a goal constraint without joint constraints (nothing to plan for)");
        request.goals.push_back(std::move(joints));
    }
    return request;
}

}  // namespace bench_mpi
