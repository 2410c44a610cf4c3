#pragma once
// Steps of building a Problem that `check` reports on too: loading a spec's meshes, and
// OMPL.app's rules for the robot's reference point and the position bounds (spec 8.2, 8.4).
// Internal to the problem module.

#include <ompl/base/spaces/RealVectorBounds.h>

#include "bench_mpi/config.hpp"
#include "bench_mpi/geometry.hpp"

namespace bench_mpi::problem {

// Mesh::load, with a MeshError turned into a JobError at the mesh's cfg line.
Mesh loadMesh(const MeshFile& file);

// OMPL.app's robot reference point: the vertex mean, with z = 0 for SE2 problems.
Eigen::Vector3f robotShift(const Mesh& robot, ProblemKind kind);

enum class BoundsSource {
    Volume,       // volume.* as written
    World,        // the world's vertex box (no volume.*, or one without volume)
    StartAndGoal  // neither: only start and goal span them
};

struct PositionBounds {
    ompl::base::RealVectorBounds box{0};  // 2 axes for SE2, 3 for SE3
    BoundsSource source = BoundsSource::Volume;
    bool enlarged = false;  // grown to hold start or goal
};

// Bounds of the position part of the state space; `world` may be null.
PositionBounds positionBounds(const ProblemSpec& problem, const Mesh* world);

}  // namespace bench_mpi::problem
