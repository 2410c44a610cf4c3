#pragma once
// Meshes and collision queries, with OMPL.app 1.5.2's conventions (docs/geometry.md): assimp
// reads the file with OMPL.app's post-processing flags and applies node transforms and the
// COLLADA up-axis and unit conversion; FCL checks the robot's triangles against the world's.
// No OMPL here: poses are plain rigid transforms.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace bench_mpi {

// A mesh file that is missing, unreadable, or holds no triangles.
class MeshError : public std::runtime_error {
  public:
    MeshError(const std::filesystem::path& file, const std::string& problem);
    const std::filesystem::path& file() const { return file_; }
    // What is wrong, without the file name ("file not found", assimp's error text, ...).
    const std::string& problem() const { return problem_; }

  private:
    std::filesystem::path file_;
    std::string problem_;
};

class Mesh {
  public:
    // Reads every mesh of the file's scene, merged into one. Throws MeshError.
    static Mesh load(const std::filesystem::path& file);

    // Every vertex of every mesh (line and point meshes too), in OMPL.app's order: the node
    // tree depth first, then each node's meshes, then each mesh's vertices.
    const std::vector<Eigen::Vector3f>& vertices() const { return vertices_; }
    // Triangle soup: corners 3k, 3k+1 and 3k+2 are triangle k.
    const std::vector<Eigen::Vector3f>& triangleCorners() const { return corners_; }
    std::size_t triangleCount() const { return corners_.size() / 3; }

    // Mean of vertices(), summed in float in list order: OMPL.app's robot reference point.
    Eigen::Vector3f vertexMean() const;
    // Axis-aligned box of vertices(): OMPL.app's inferred bounds.
    Eigen::AlignedBox3f bounds() const;

    const std::filesystem::path& file() const { return file_; }

  private:
    std::filesystem::path file_;
    std::vector<Eigen::Vector3f> vertices_;
    std::vector<Eigen::Vector3f> corners_;
};

// One rigid robot against a static world (the world sits at the identity). Queries are
// const and safe to call from several threads at once (CForest and APS do).
class CollisionScene {
  public:
    // The robot's points are (vertex - robotShift); world may be null (no obstacles).
    CollisionScene(const Mesh& robot, const Eigen::Vector3f& robotShift, const Mesh* world);
    ~CollisionScene();
    CollisionScene(CollisionScene&&) noexcept;
    CollisionScene& operator=(CollisionScene&&) noexcept;

    // True if any robot triangle intersects a world triangle (a robot buried inside a closed
    // obstacle without touching it is not in collision, as with OMPL.app).
    bool inCollision(const Eigen::Isometry3d& robotPose) const;
    // Exact distance between robot and world; 0 when they intersect, +inf without a world.
    double clearance(const Eigen::Isometry3d& robotPose) const;
    bool hasWorld() const;

  private:
    struct Models;
    std::unique_ptr<Models> models_;
};

}  // namespace bench_mpi
