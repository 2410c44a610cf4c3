#include "kinodynamic_systems.hpp"

#include <cmath>
#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/control/ODESolver.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace bench_mpi::problem {

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

// OMPL.app writes its angle bounds as pi × degrees / 180; the same expression gives the same
// doubles.
constexpr double kPi = M_PI;
constexpr double kThirtyDegrees = kPi * 30. / 180.;
constexpr double kTwoDegrees = kPi * 2. / 180.;

// The right-hand sides exactly as OMPL.app 1.5.2 codes them (spec 9.2-9.5), its constants
// (car length 1, car mass 1, quadrotor mass 1 and damping 1) written out.

void kinematicCarDynamics(const std::vector<double>& q, const double* u,
                          std::vector<double>& qdot) {
    qdot[0] = u[0] * std::cos(q[2]);
    qdot[1] = u[0] * std::sin(q[2]);
    qdot[2] = u[0] * std::tan(u[1]);  // / length
}

void dynamicCarDynamics(const std::vector<double>& q, const double* u, std::vector<double>& qdot) {
    qdot[0] = q[3] * std::cos(q[2]);
    qdot[1] = q[3] * std::sin(q[2]);
    qdot[2] = q[3] * std::tan(q[4]);  // × mass / length
    qdot[3] = u[0];
    qdot[4] = u[1];
}

// q = (x, y, z, qx, qy, qz, qw, vx, vy, vz, yaw rate): the qx slot serves as the heading.
void blimpDynamics(const std::vector<double>& q, const double* u, std::vector<double>& qdot) {
    qdot[0] = q[7];
    qdot[1] = q[8];
    qdot[2] = q[9];
    qdot[3] = q[10];
    qdot[7] = u[0] * std::cos(q[3]);
    qdot[8] = u[0] * std::sin(q[3]);
    qdot[9] = u[1];
    qdot[10] = u[2];
}

// q = (x, y, z, qx, qy, qz, qw, v, omega).
void quadrotorDynamics(const std::vector<double>& q, const double* u, std::vector<double>& qdot) {
    constexpr double massInverse = 1, damping = 1, gravity = 9.81;
    qdot[0] = q[7];
    qdot[1] = q[8];
    qdot[2] = q[9];
    const double wx = .5 * q[10], wy = .5 * q[11], wz = .5 * q[12];
    const double delta = q[3] * wx + q[4] * wy + q[5] * wz;
    qdot[3] = wx - delta * q[3];
    qdot[4] = wy - delta * q[4];
    qdot[5] = wz - delta * q[5];
    qdot[6] = -delta * q[6];
    // The body's z axis in world coordinates: (2(wy + xz), 2(yz - wx), w² - x² - y² + z²).
    qdot[7] = massInverse * (-2 * u[0] * (q[6] * q[4] + q[3] * q[5]) - damping * q[7]);
    qdot[8] = massInverse * (-2 * u[0] * (q[4] * q[5] - q[6] * q[3]) - damping * q[8]);
    qdot[9] = massInverse * (-u[0] * (q[6] * q[6] - q[3] * q[3] - q[4] * q[4] + q[5] * q[5]) -
                             damping * q[9]) -
              gravity;
    qdot[10] = u[1];
    qdot[11] = u[2];
    qdot[12] = u[3];
}

const std::vector<BoundedAxis> kUnitVelocity = {{"vx", -1, 1}, {"vy", -1, 1}, {"vz", -1, 1}};

const KinodynamicSystem kKinematicCar{
    "Kinematic car",
    ProblemKind::SE2,
    {},
    {{"speed", -5, 5}, {"steering angle", -kThirtyDegrees, kThirtyDegrees}},
    kinematicCarDynamics,
    PoseAfterStep::WrapYaw,
    false,
    false};

const KinodynamicSystem kDynamicCar{
    "Dynamic car",
    ProblemKind::SE2,
    {{0.3, {{"speed", -1, 1}, {"steering angle", -kThirtyDegrees, kThirtyDegrees}}}},
    {{"acceleration", -.5, .5}, {"steering rate", -kTwoDegrees, kTwoDegrees}},
    dynamicCarDynamics,
    PoseAfterStep::WrapYaw,
    false,  // speed and steering angle run out of bounds instead
    false};

const KinodynamicSystem kBlimp{"Blimp",
                               ProblemKind::SE3,
                               {{0.3, kUnitVelocity}, {0.3, {{"yaw rate", -.2, .2}}}},
                               {{"forward acceleration", -1, 1},
                                {"vertical acceleration", -1, 1},
                                {"yaw acceleration", -.3, .3}},
                               blimpDynamics,
                               PoseAfterStep::HeadingFromQx,
                               true,
                               true};

const KinodynamicSystem kQuadrotor{"Quadrotor",
                                   ProblemKind::SE3,
                                   {{0.3,
                                     {{"vx", -1, 1},
                                      {"vy", -1, 1},
                                      {"vz", -1, 1},
                                      {"angular velocity x", -1, 1},
                                      {"angular velocity y", -1, 1},
                                      {"angular velocity z", -1, 1}}}},
                                   {{"thrust", 5, 15},
                                    {"angular acceleration x", -1, 1},
                                    {"angular acceleration y", -1, 1},
                                    {"angular acceleration z", -1, 1}},
                                   quadrotorDynamics,
                                   PoseAfterStep::NormaliseQuaternion,
                                   true,
                                   false};

ob::RealVectorBounds boundsOf(const std::vector<BoundedAxis>& axes) {
    ob::RealVectorBounds bounds(axes.size());
    for (std::size_t i = 0; i < axes.size(); ++i) {
        bounds.low[i] = axes[i].low;
        bounds.high[i] = axes[i].high;
    }
    return bounds;
}

// The projection OMPL.app registers for the compound spaces: the robot's position, in cells of
// 1/20 of the position bounds' extent per axis.
class PositionProjection : public ob::ProjectionEvaluator {
  public:
    explicit PositionProjection(const ob::StateSpace* space)
        : ob::ProjectionEvaluator(space),
          position_(space->as<ob::CompoundStateSpace>()
                        ->as<ob::CompoundStateSpace>(0)
                        ->as<ob::RealVectorStateSpace>(0)) {}

    unsigned int getDimension() const override { return position_->getDimension(); }

    void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
        const double* values = state->as<ob::CompoundState>()
                                   ->as<ob::CompoundState>(0)
                                   ->as<ob::RealVectorStateSpace::StateType>(0)
                                   ->values;
        for (unsigned int axis = 0; axis < getDimension(); ++axis) projection(axis) = values[axis];
    }

    void defaultCellSizes() override {
        bounds_ = position_->getBounds();
        cellSizes_ = bounds_.getDifference();
        for (double& size : cellSizes_) size /= 20.0;
    }

  private:
    const ob::RealVectorStateSpace* position_;
};

// The pose followed by velocity parts. Its default projection is the position, re-registered
// whenever the space's projections are (so that restoring defaults resets its cell sizes).
class PoseAndVelocityStateSpace : public ob::CompoundStateSpace {
  public:
    void registerProjections() override {
        registerDefaultProjection(std::make_shared<PositionProjection>(this));
    }
};

ob::StateSpacePtr makeStateSpace(const KinodynamicSystem& system,
                                 const ob::RealVectorBounds& position) {
    ob::StateSpacePtr pose;
    if (system.kind == ProblemKind::SE2) {
        auto se2 = std::make_shared<ob::SE2StateSpace>();
        se2->setBounds(position);
        pose = se2;
    } else {
        auto se3 = std::make_shared<ob::SE3StateSpace>();
        se3->setBounds(position);
        pose = se3;
    }
    if (system.velocityParts.empty()) return pose;
    auto space = std::make_shared<PoseAndVelocityStateSpace>();
    space->addSubspace(pose, 1.0);
    for (const VelocityPart& part : system.velocityParts) {
        auto velocity = std::make_shared<ob::RealVectorStateSpace>(part.axes.size());
        velocity->setBounds(boundsOf(part.axes));
        space->addSubspace(velocity, part.weight);
    }
    space->lock();
    return space;
}

// The post-propagation rules of spec 9.2-9.5.
void afterStep(const KinodynamicSystem& system, const ob::StateSpace& space, ob::State* result) {
    ob::State* pose = poseOf(system, result);
    const ob::StateSpace& poseSpace =
        system.velocityParts.empty() ? space : *space.as<ob::CompoundStateSpace>()->getSubspace(0);
    switch (system.poseAfterStep) {
        case PoseAfterStep::WrapYaw:
            poseSpace.as<ob::SE2StateSpace>()->as<ob::SO2StateSpace>(1)->enforceBounds(
                pose->as<ob::SE2StateSpace::StateType>()->as<ob::SO2StateSpace::StateType>(1));
            break;
        case PoseAfterStep::HeadingFromQx: {
            auto& rotation = pose->as<ob::SE3StateSpace::StateType>()->rotation();
            rotation.setAxisAngle(0, 0, 1, rotation.x);
            break;
        }
        case PoseAfterStep::NormaliseQuaternion:
            poseSpace.as<ob::SE3StateSpace>()->as<ob::SO3StateSpace>(1)->enforceBounds(
                &pose->as<ob::SE3StateSpace::StateType>()->rotation());
            break;
    }
    if (!system.clampsVelocities) return;
    const auto& compound = *space.as<ob::CompoundStateSpace>();
    auto& state = *result->as<ob::CompoundState>();
    for (unsigned int part = 1; part < compound.getSubspaceCount(); ++part)
        compound.getSubspace(part)->enforceBounds(state[part]);
}

}  // namespace

const KinodynamicSystem& kinodynamicSystem(ControlSystem system) {
    switch (system) {
        case ControlSystem::KinematicCar:
            return kKinematicCar;
        case ControlSystem::DynamicCar:
            return kDynamicCar;
        case ControlSystem::Blimp:
            return kBlimp;
        case ControlSystem::Quadrotor:
            return kQuadrotor;
        case ControlSystem::None:
            break;
    }
    throw std::invalid_argument("a geometric problem has no kinodynamic system");
}

oc::SpaceInformationPtr makeKinodynamicSpaceInformation(const KinodynamicSystem& system,
                                                        const ob::RealVectorBounds& position) {
    const ob::StateSpacePtr space = makeStateSpace(system, position);
    auto controls = std::make_shared<oc::RealVectorControlSpace>(space, system.controls.size());
    controls->setBounds(boundsOf(system.controls));
    auto si = std::make_shared<oc::SpaceInformation>(space, controls);

    const SystemDynamics dynamics = system.dynamics;
    const oc::ODESolver::ODE ode = [dynamics](const oc::ODESolver::StateType& q,
                                              const oc::Control* control,
                                              oc::ODESolver::StateType& qdot) {
        qdot.assign(q.size(), 0.0);
        dynamics(q, control->as<oc::RealVectorControlSpace::ControlType>()->values, qdot);
    };
    // The solver lives in the propagator that `si` owns; its pointer back to `si` must not own
    // it, or the two would keep each other alive forever.
    const oc::SpaceInformationPtr notOwned(oc::SpaceInformationPtr(), si.get());
    const auto solver = std::make_shared<oc::ODEBasicSolver<>>(notOwned, ode);
    const ob::StateSpace* rawSpace = space.get();
    si->setStatePropagator(oc::ODESolver::getStatePropagator(
        solver, [system = &system, rawSpace](const ob::State*, const oc::Control*, double,
                                             ob::State* result) {
            afterStep(*system, *rawSpace, result);
        }));

    // control::SpaceInformation::setup's own choices, made here so that it does not warn.
    si->setMinMaxControlDuration(1, 10);
    si->setPropagationStepSize(space->getLongestValidSegmentFraction() * space->getMaximumExtent());
    return si;
}

const ob::State* poseOf(const KinodynamicSystem& system, const ob::State* state) {
    return system.velocityParts.empty() ? state : state->as<ob::CompoundState>()->components[0];
}

ob::State* poseOf(const KinodynamicSystem& system, ob::State* state) {
    return system.velocityParts.empty() ? state : state->as<ob::CompoundState>()->components[0];
}

ob::ScopedState<> kinodynamicState(const KinodynamicSystem& system, const ob::StateSpacePtr& space,
                                   const Pose& pose) {
    ob::ScopedState<> state(space);
    state = 0.0;  // at rest
    ob::State* poseState = poseOf(system, state.get());
    if (system.kind == ProblemKind::SE2) {
        auto& se2 = *poseState->as<ob::SE2StateSpace::StateType>();
        se2.setXY(pose.x, pose.y);
        se2.setYaw(pose.theta);
        return state;
    }
    auto& se3 = *poseState->as<ob::SE3StateSpace::StateType>();
    se3.setXYZ(pose.x, pose.y, pose.z);
    auto& rotation = se3.rotation();
    rotation.setAxisAngle(pose.axisX, pose.axisY, pose.axisZ, pose.theta);
    if (!system.keepsOnlyTwistAboutZ) return state;
    // Never 0: qw = cos(theta / 2) is not exactly 0 for any double theta.
    const double norm = std::sqrt(rotation.z * rotation.z + rotation.w * rotation.w);
    const double z = rotation.z / norm, w = rotation.w / norm;
    rotation.x = rotation.y = 0;
    rotation.z = z;
    rotation.w = w;
    return state;
}

}  // namespace bench_mpi::problem
