#include "yaml_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "robot_files.hpp"

namespace bench_mpi::robot {

YamlFile::YamlFile(const JobFile& file, const std::string& what) : file_(file) {
    const std::string text = readFileText(file, what);
    try {
        root_ = YAML::Load(text);
    } catch (const YAML::Exception& error) {
        throw JobError(lineOf(file, error.mark.line + 1), "malformed YAML: " + error.msg);
    }
    if (!root_.IsMap()) fail(root_, "a " + what + " is a YAML map (of its message's fields)");
}

SourceLocation YamlFile::at(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    return lineOf(file_, mark.is_null() ? 0 : mark.line + 1);
}

void YamlFile::fail(const YAML::Node& node, const std::string& message) const {
    throw JobError(at(node), message);
}

YAML::Node YamlFile::field(const YAML::Node& map, const char* key) const {
    if (!map.IsDefined() || map.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    if (!map.IsMap()) fail(map, std::string("expected a map with ") + key);
    const YAML::Node& constMap = map;
    return constMap[key];
}

YAML::Node YamlFile::required(const YAML::Node& map, const char* key) const {
    YAML::Node node = field(map, key);
    if (!node.IsDefined()) fail(map, std::string("missing ") + key);
    return node;
}

std::vector<YAML::Node> YamlFile::items(const YAML::Node& sequence, const std::string& what) const {
    std::vector<YAML::Node> result;
    if (!sequence.IsDefined() || sequence.IsNull()) return result;
    if (!sequence.IsSequence()) fail(sequence, what + " must be a list");
    for (const YAML::Node& item : sequence) result.push_back(item);
    return result;
}

double YamlFile::number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a number");
    std::string text = node.Scalar();
    if (text.size() > 1 && text.front() == '+') text.erase(0, 1);
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
        !std::isfinite(value))
        fail(node, what + " is '" + node.Scalar() + "', not a finite number");
    return value;
}

std::string YamlFile::text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a text");
    return node.Scalar();
}

bool YamlFile::boolean(const YAML::Node& node, const std::string& what) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
        fail(node, what + " must be true or false");
    return value;
}

std::vector<double> YamlFile::numbers(const YAML::Node& node, std::size_t count,
                                      const std::string& what) const {
    const std::vector<YAML::Node> list = items(node, what);
    if (list.size() != count)
        fail(node, what + " has " + std::to_string(list.size()) + " numbers, not " +
                       std::to_string(count));
    std::vector<double> values;
    for (const YAML::Node& item : list) values.push_back(number(item, what));
    return values;
}

std::vector<std::string> YamlFile::texts(const YAML::Node& node, const std::string& what) const {
    std::vector<std::string> values;
    for (const YAML::Node& item : items(node, what)) values.push_back(text(item, what));
    return values;
}

Eigen::Vector3d YamlFile::point(const YAML::Node& node, const std::string& what) const {
    if (node.IsMap()) {
        Eigen::Vector3d v;
        const char* const names[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) v[i] = number(required(node, names[i]), what + "." + names[i]);
        return v;
    }
    const std::vector<double> v = numbers(node, 3, what);
    return {v[0], v[1], v[2]};
}

Eigen::Quaterniond YamlFile::quaternion(const YAML::Node& node, const std::string& what) const {
    std::vector<double> q(4);
    if (node.IsMap()) {
        const char* const names[] = {"x", "y", "z", "w"};
        for (int i = 0; i < 4; ++i) q[i] = number(required(node, names[i]), what + "." + names[i]);
    } else {
        q = numbers(node, 4, what + " (x, y, z, w)");
    }
    const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
    if (!(rotation.norm() > 1e-9)) fail(node, what + " is a zero quaternion");
    return rotation.normalized();
}

Eigen::Isometry3d YamlFile::pose(const YAML::Node& node) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = point(required(node, "position"), "position");
    pose.linear() = quaternion(required(node, "orientation"), "orientation").toRotationMatrix();
    return pose;
}

Eigen::Isometry3d YamlFile::transform(const YAML::Node& node) const {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.translation() = point(required(node, "translation"), "translation");
    transform.linear() = quaternion(required(node, "rotation"), "rotation").toRotationMatrix();
    return transform;
}

RobotStateMessage YamlFile::robotState(const YAML::Node& node, const RobotModel& robot,
                                       const std::vector<std::string>& ignoredJoints) const {
    RobotStateMessage state;
    const auto jointNamed = [&](const YAML::Node& name, const std::string& what) {
        const std::string joint = text(name, what);
        const std::optional<std::size_t> index = robot.jointNamed(joint);
        if (index) return index;
        if (std::find(ignoredJoints.begin(), ignoredJoints.end(), joint) == ignoredJoints.end())
            fail(name, "the robot " + robot.name() + " has no joint " + joint +
                           " (if the data names joints its URDF dropped, give the job "
                           "ignored_joints = " +
                           joint + ")");
        if (std::find(state.ignoredJoints.begin(), state.ignoredJoints.end(), joint) ==
            state.ignoredJoints.end())
            state.ignoredJoints.push_back(joint);
        return index;
    };
    const YAML::Node joints = field(node, "joint_state");
    const std::vector<YAML::Node> names = items(field(joints, "name"), "joint_state.name");
    const std::vector<YAML::Node> positions =
        items(field(joints, "position"), "joint_state.position");
    if (names.size() != positions.size() && !positions.empty())
        fail(field(joints, "position"), "joint_state has " + std::to_string(names.size()) +
                                            " names and " + std::to_string(positions.size()) +
                                            " positions");
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const double value = number(positions[i], "joint_state.position");
        if (const auto joint = jointNamed(names[i], "joint_state.name"))
            state.values.push_back({*joint, value, at(positions[i]).line});
    }

    const YAML::Node multi = field(node, "multi_dof_joint_state");
    const std::vector<YAML::Node> multiNames =
        items(field(multi, "joint_names"), "multi_dof_joint_state.joint_names");
    const std::vector<YAML::Node> transforms =
        items(field(multi, "transforms"), "multi_dof_joint_state.transforms");
    if (multiNames.size() != transforms.size())
        fail(multi, "multi_dof_joint_state has " + std::to_string(multiNames.size()) +
                        " joint names and " + std::to_string(transforms.size()) + " transforms");
    for (std::size_t i = 0; i < transforms.size(); ++i) {
        const std::string name = text(multiNames[i], "multi_dof_joint_state.joint_names");
        RobotStateMessage::Transform entry{std::nullopt, transform(transforms[i]),
                                           at(transforms[i]).line};
        if (name != robot.virtualJointName()) {
            entry.joint = jointNamed(multiNames[i], "multi_dof_joint_state.joint_names");
            if (!entry.joint) continue;
            const JointType type = robot.joints()[*entry.joint].type;
            if (type != JointType::Floating && type != JointType::Planar)
                fail(multiNames[i], "joint " + name + " is " + jointTypeName(type) +
                                        ", not floating or planar: its value belongs in "
                                        "joint_state");
        }
        state.transforms.push_back(entry);
    }
    return state;
}

}  // namespace bench_mpi::robot
