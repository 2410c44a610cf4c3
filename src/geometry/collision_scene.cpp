#include <limits>
#include <optional>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "bench_mpi/geometry.hpp"

namespace bench_mpi {

namespace {

using Model = fcl::BVHModel<fcl::OBBRSS<double>>;

// A triangle soup as OMPL.app builds it: three fresh points per triangle, each point
// (corner - shift) in float and only then widened to double.
void buildModel(Model& model, const Mesh& mesh, const Eigen::Vector3f& shift) {
    std::vector<fcl::Vector3d> points;
    std::vector<fcl::Triangle> triangles;
    points.reserve(mesh.triangleCorners().size());
    triangles.reserve(mesh.triangleCount());
    for (const auto& corner : mesh.triangleCorners())
        points.push_back((corner - shift).cast<double>());
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
        triangles.emplace_back(3 * t, 3 * t + 1, 3 * t + 2);
    model.beginModel();
    model.addSubModel(points, triangles);
    model.endModel();
    model.computeLocalAABB();
}

}  // namespace

struct CollisionScene::Models {
    Model robot;
    std::optional<Model> world;
};

CollisionScene::CollisionScene(const Mesh& robot, const Eigen::Vector3f& robotShift,
                               const Mesh* world)
    : models_(std::make_unique<Models>()) {
    buildModel(models_->robot, robot, robotShift);
    if (world) buildModel(models_->world.emplace(), *world, Eigen::Vector3f::Zero());
}

CollisionScene::~CollisionScene() = default;
CollisionScene::CollisionScene(CollisionScene&&) noexcept = default;
CollisionScene& CollisionScene::operator=(CollisionScene&&) noexcept = default;

bool CollisionScene::hasWorld() const { return models_->world.has_value(); }

// The geometry-and-transform overloads keep all query state on the stack, so concurrent
// queries share nothing mutable.
bool CollisionScene::inCollision(const Eigen::Isometry3d& robotPose) const {
    if (!hasWorld()) return false;
    const fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    return fcl::collide(&models_->robot, robotPose, &*models_->world, fcl::Transform3d::Identity(),
                        request, result) > 0;
}

double CollisionScene::clearance(const Eigen::Isometry3d& robotPose) const {
    if (!hasWorld()) return std::numeric_limits<double>::infinity();
    // Nearest points on, no error tolerance: the exact distance, as OMPL.app asks for.
    const fcl::DistanceRequestd request(true);
    fcl::DistanceResultd result;
    fcl::distance(&models_->robot, robotPose, &*models_->world, fcl::Transform3d::Identity(),
                  request, result);
    return result.min_distance;
}

}  // namespace bench_mpi
