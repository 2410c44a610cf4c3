#include "fcl_shapes.hpp"

#include <sstream>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

namespace bench_mpi::robot {

std::shared_ptr<fcl::CollisionGeometryd> triangleModel(
    const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles) {
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Triangle> faces;
    faces.reserve(triangles.size());
    for (const auto& [a, b, c] : triangles) faces.emplace_back(a, b, c);
    model->beginModel(static_cast<int>(faces.size()), static_cast<int>(points.size()));
    model->addSubModel(points, faces);
    model->endModel();
    model->computeLocalAABB();
    return model;
}

std::string pointText(const Eigen::Vector3d& point) {
    std::ostringstream text;
    text.precision(4);
    text << '(' << point.x() << ", " << point.y() << ", " << point.z() << ')';
    return text.str();
}

}  // namespace bench_mpi::robot
