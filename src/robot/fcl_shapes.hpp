#pragma once
// FCL geometry of the shapes robots and scenes are made of. Internal to the robot module.

#include <array>
#include <memory>
#include <vector>

#include <fcl/geometry/collision_geometry.h>
#include <Eigen/Geometry>

namespace bench_mpi::robot {

// A triangle mesh as FCL's bounding-volume hierarchy (OBBRSS, as MoveIt's FCL checker builds).
std::shared_ptr<fcl::CollisionGeometryd> triangleModel(
    const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles);

// "(0.57, 0.16, -0.49)": positions in messages, 4 significant digits.
std::string pointText(const Eigen::Vector3d& point);

}  // namespace bench_mpi::robot
