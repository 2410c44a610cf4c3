#pragma once
// OMPL.app 1.5.2's four kinodynamic systems (`control =`, spec section 9), as its
// KinematicCarPlanning, DynamicCarPlanning, BlimpPlanning and QuadrotorPlanning build them.
// Internal to the problem module.
//
// Quirks of OMPL.app's code, all kept so that a cfg means the same problem:
// - Integration drops the remainder of every propagation step: Boost.odeint's integrate_const,
//   called by OMPL's ODEBasicSolver with RK4 steps of 0.01, stops at the last whole step
//   (a step of 1.571342882 integrates 1.57).
// - Dynamic car: speed and steering angle are not clamped after a step; a step that leaves
//   their bounds makes an invalid state, where propagation stops.
// - Blimp: the ODE uses the quaternion's x slot as the heading, and each step then sets the
//   rotation to the turn about z by that slot's value. Every state the system produces has
//   qx = 0, so each step starts from heading 0 and ends at the heading turned within that step
//   alone.
// - Quadrotor: the quaternion derivative is OMPL.app's "corrected" product, not ½ ω⊗q, and
//   thrust pushes along -n (the body's z axis), the same way as gravity.
// - Start and goal are at rest (every velocity 0), and the goal's velocities count in the goal
//   distance like its pose. The blimp keeps only the turn about z of the cfg's rotation.
// (The NaN that OMPL.app's blimp code would make of a rotation with qz = qw = 0 cannot arise:
// an axis-angle pose never has qw = cos(theta / 2) exactly 0.)

#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/control/SpaceInformation.h>

#include "bench_mpi/config.hpp"

namespace bench_mpi::problem {

// One bounded coordinate of a velocity part or of the control vector.
struct BoundedAxis {
    const char* name;  // for `check`: "speed", "thrust"
    double low, high;
};

// A real-vector part of the state after the pose, with its weight in the state distance.
struct VelocityPart {
    double weight;
    std::vector<BoundedAxis> axes;
};

// qdot = f(q, u), q and qdot the state's reals in copyToReals order; qdot comes zeroed.
using SystemDynamics = void (*)(const std::vector<double>& q, const double* u,
                                std::vector<double>& qdot);

// What the system does to the pose after each propagation step.
enum class PoseAfterStep {
    WrapYaw,             // the cars: yaw back into [-pi, pi)
    HeadingFromQx,       // the blimp: rotation = turn about z by the integrated qx slot
    NormaliseQuaternion  // the quadrotor: SO3's enforceBounds
};

struct KinodynamicSystem {
    const char* name;  // OMPL.app's name of the app: "Kinematic car"
    ProblemKind kind;
    std::vector<VelocityPart> velocityParts;  // empty: the state is the pose alone
    std::vector<BoundedAxis> controls;
    SystemDynamics dynamics;
    PoseAfterStep poseAfterStep;
    bool clampsVelocities;      // velocity parts pushed back into their bounds after a step
    bool keepsOnlyTwistAboutZ;  // start and goal keep only the cfg rotation's turn about z
};

// Throws std::invalid_argument for ControlSystem::None.
const KinodynamicSystem& kinodynamicSystem(ControlSystem system);

// The system's SpaceInformation: its state space with `position` bounds, its control space,
// a propagator integrating the dynamics (OMPL's ODEBasicSolver, RK4 steps of 0.01) followed by
// the post-step rules, a propagation step of 0.01 × the space's maximum extent and durations
// of 1 to 10 steps (what control::SpaceInformation::setup would choose). The caller sets the
// validity checker and calls setup().
ompl::control::SpaceInformationPtr makeKinodynamicSpaceInformation(
    const KinodynamicSystem& system, const ompl::base::RealVectorBounds& position);

// The pose part (SE2 or SE3) of a state of the system's space.
const ompl::base::State* poseOf(const KinodynamicSystem& system, const ompl::base::State* state);
ompl::base::State* poseOf(const KinodynamicSystem& system, ompl::base::State* state);

// The full state for a cfg pose: the pose (a yaw or axis-angle rotation, or for the blimp its
// turn about z only), velocities 0.
ompl::base::ScopedState<> kinodynamicState(const KinodynamicSystem& system,
                                           const ompl::base::StateSpacePtr& space,
                                           const Pose& pose);

}  // namespace bench_mpi::problem
