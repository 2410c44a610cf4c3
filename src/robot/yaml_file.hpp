#pragma once
// A YAML file read by yaml-cpp, whose marks give the lines of errors, and the message fields of
// MoveIt's files read from it strictly. Internal to the robot module.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Geometry>

#include "bench_mpi/robot.hpp"

namespace bench_mpi::robot {

class YamlFile {
  public:
    // A file that cannot be read is a JobError at the cfg line; malformed YAML at its line.
    YamlFile(const JobFile& file, const std::string& what);

    const JobFile& file() const { return file_; }
    const YAML::Node& root() const { return root_; }

    SourceLocation at(const YAML::Node& node) const;
    [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

    // A map's field, or an undefined node when absent; `map` must be a map (or absent).
    YAML::Node field(const YAML::Node& map, const char* key) const;
    // A map's field that must be there.
    YAML::Node required(const YAML::Node& map, const char* key) const;
    // A sequence's items (none when the node is absent or null).
    std::vector<YAML::Node> items(const YAML::Node& sequence, const std::string& what) const;

    double number(const YAML::Node& node, const std::string& what) const;
    std::string text(const YAML::Node& node, const std::string& what) const;
    bool boolean(const YAML::Node& node, const std::string& what) const;
    std::vector<double> numbers(const YAML::Node& node, std::size_t count,
                                const std::string& what) const;
    std::vector<std::string> texts(const YAML::Node& node, const std::string& what) const;

    // geometry_msgs/Point: [x, y, z] or {x, y, z}.
    Eigen::Vector3d point(const YAML::Node& node, const std::string& what) const;
    // geometry_msgs/Pose {position, orientation} and geometry_msgs/Transform {translation,
    // rotation}: [x, y, z] (or {x, y, z}) and a quaternion [x, y, z, w], renormalised.
    Eigen::Isometry3d pose(const YAML::Node& node) const;
    Eigen::Isometry3d transform(const YAML::Node& node) const;

    // moveit_msgs/RobotState: joint_state (name, position) and multi_dof_joint_state
    // (joint_names, transforms), each joint the robot's or one of `ignoredJoints`.
    RobotStateMessage robotState(const YAML::Node& node, const RobotModel& robot,
                                 const std::vector<std::string>& ignoredJoints) const;

  private:
    Eigen::Quaterniond quaternion(const YAML::Node& node, const std::string& what) const;

    JobFile file_;
    YAML::Node root_;
};

}  // namespace bench_mpi::robot
