#pragma once
// What a RobotScene holds: its world objects' shapes as FCL geometry at their poses, the allowed
// collision matrix, the robot state. Internal to the robot module.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fcl/geometry/collision_geometry.h>

#include "bench_mpi/robot.hpp"

namespace bench_mpi {
namespace robot {

struct SceneShape {
    std::size_t object = 0;  // into RobotScene::objects()
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the world
};

}  // namespace robot

struct RobotScene::Data {
    JobFile file;
    std::vector<SceneObject> objects;
    std::vector<robot::SceneShape> shapes;
    RobotStateMessage robotState;
    // The allowed collision matrix: entry names, whether each pair may touch, and the default
    // entries (a name against any name the matrix does not pair it with).
    std::map<std::string, std::size_t> entries;
    std::vector<std::vector<bool>> allowed;
    std::map<std::string, bool> defaults;
};

}  // namespace bench_mpi
