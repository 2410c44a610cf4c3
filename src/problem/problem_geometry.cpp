#include "problem_geometry.hpp"

#include <algorithm>
#include <limits>

namespace bench_mpi::problem {

Mesh loadMesh(const MeshFile& file) {
    try {
        return Mesh::load(file.path);
    } catch (const MeshError& error) {
        throw JobError(file.where, "cannot load mesh '" + file.asWritten + "' (resolved to " +
                                       file.path.string() + "): " + error.problem());
    }
}

Eigen::Vector3f robotShift(const Mesh& robot, ProblemKind kind) {
    Eigen::Vector3f shift = robot.vertexMean();
    // A planar robot keeps its modelled height: only x and y are moved by a pose.
    if (kind == ProblemKind::SE2) shift.z() = 0;
    return shift;
}

PositionBounds positionBounds(const ProblemSpec& problem, const Mesh* world) {
    const std::size_t axes = problem.kind == ProblemKind::SE2 ? 2 : 3;
    PositionBounds bounds;
    bounds.box = ompl::base::RealVectorBounds(axes);
    if (problem.volume) {
        if (problem.volume->low.size() != axes || problem.volume->high.size() != axes)
            throw JobError(problem.volume->where,
                           "volume.* needs " + std::to_string(axes) + " axes for this problem");
        bounds.box.low = problem.volume->low;
        bounds.box.high = problem.volume->high;
    }
    // AppBase::setup infers from the world whenever the box spans no volume, written or not.
    if (bounds.box.getVolume() < std::numeric_limits<double>::epsilon()) {
        bounds.box = ompl::base::RealVectorBounds(axes);
        bounds.source = world ? BoundsSource::World : BoundsSource::StartAndGoal;
        if (world) {
            const Eigen::AlignedBox3f box = world->bounds();
            for (std::size_t axis = 0; axis < axes; ++axis) {
                bounds.box.low[axis] = box.min()[axis];
                bounds.box.high[axis] = box.max()[axis];
            }
        }
    }
    // Then always grown to hold start and goal, with no margin. Without a world the zero box
    // grows from the origin, as in OMPL.app.
    for (const Pose* pose : {&problem.start, &problem.goal}) {
        const double position[] = {pose->x, pose->y, pose->z};
        for (std::size_t axis = 0; axis < axes; ++axis) {
            if (position[axis] < bounds.box.low[axis] || position[axis] > bounds.box.high[axis])
                bounds.enlarged = true;
            bounds.box.low[axis] = std::min(bounds.box.low[axis], position[axis]);
            bounds.box.high[axis] = std::max(bounds.box.high[axis], position[axis]);
        }
    }
    return bounds;
}

}  // namespace bench_mpi::problem
