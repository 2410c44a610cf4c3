#pragma once
// What a RobotModel holds: the links and joints, each joint's KDL segment (its origin and motion),
// the links' collision shapes as FCL geometry, and the SRDF's groups, states and disabled pairs.
// Internal to the robot module.

#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fcl/geometry/collision_geometry.h>
#include <kdl/segment.hpp>

#include "bench_mpi/robot.hpp"

namespace bench_mpi {
namespace robot {

// One <collision> of a link: its geometry and where it sits in the link's frame.
struct LinkShape {
    std::size_t link = 0;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

// What the SRDF says (docs/robots.md): groups, group states, the virtual joint, the pairs of
// links never checked.
struct Semantics {
    std::vector<PlanningGroup> groups;
    // group -> state name -> joint values
    std::map<std::string, std::map<std::string, std::vector<std::pair<std::size_t, double>>>>
        groupStates;
    std::string virtualJoint;
    std::set<std::pair<std::size_t, std::size_t>> disabledPairs;  // (lower, higher) link index
};

}  // namespace robot

struct RobotModel::Data {
    std::string name;
    JobFile urdf, srdf;
    std::vector<RobotLink> links;
    std::vector<RobotJoint> joints;      // tree order
    std::vector<KDL::Segment> segments;  // by joint: its origin and motion
    std::size_t rootLink = 0;
    std::vector<std::size_t> rigidBody;  // by link: the smallest link index of its rigid body
    std::vector<robot::LinkShape> shapes;
    robot::Semantics semantics;
};

}  // namespace bench_mpi
