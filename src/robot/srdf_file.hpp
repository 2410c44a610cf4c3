#pragma once
// The SRDF, read with tinyxml2 against a robot's links and joints. Internal to the robot module.

#include "model_data.hpp"

namespace bench_mpi::robot {

// Groups (chains, joints, links, subgroups), group states, the virtual joint and the pairs of
// links never checked. A group or a group state naming what the robot lacks is a JobError at its
// line; disable_collisions of links the robot lacks are left out, as MoveIt leaves them (real
// SRDFs name sensor links their URDF dropped).
Semantics readSemantics(const JobFile& srdf, const RobotModel::Data& robot);

}  // namespace bench_mpi::robot
