#include <sstream>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/tools/config/SelfConfig.h>

#include "joint_space.hpp"
#include "kinodynamic_systems.hpp"
#include "problem_geometry.hpp"
#include "space_defaults.hpp"

namespace bench_mpi {

using namespace problem;  // the module's internals

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

// Spec 8.5: SE2 is a turn about z, then a move to (x, y, 0); SE3 a rotation by the state's
// quaternion (stored x, y, z, w), then a move.
Eigen::Isometry3d transformOf(ProblemKind kind, const ob::State* pose) {
    if (kind == ProblemKind::SE2) {
        const auto& se2 = *pose->as<ob::SE2StateSpace::StateType>();
        return Eigen::Translation3d(se2.getX(), se2.getY(), 0.0) *
               Eigen::AngleAxisd(se2.getYaw(), Eigen::Vector3d::UnitZ());
    }
    const auto& se3 = *pose->as<ob::SE3StateSpace::StateType>();
    const auto& q = se3.rotation();
    return Eigen::Translation3d(se3.getX(), se3.getY(), se3.getZ()) *
           Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

// OMPL.app's FCLStateValidityChecker: the full state in bounds and no triangle of the robot
// touching one of the world; the clearance is FCL's exact distance.
class MeshValidityChecker : public ob::StateValidityChecker {
  public:
    MeshValidityChecker(const ob::SpaceInformationPtr& si, const Problem& problem)
        : ob::StateValidityChecker(si), problem_(problem) {
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
    }

    bool isValid(const ob::State* state) const override {
        return si_->satisfiesBounds(state) &&
               !problem_.scene().inCollision(problem_.robotPose(state));
    }

    double clearance(const ob::State* state) const override {
        return problem_.scene().clearance(problem_.robotPose(state));
    }

  private:
    const Problem& problem_;
};

ob::StateSpacePtr makeStateSpace(const ProblemSpec& problem) {
    if (problem.kind == ProblemKind::SE3) return std::make_shared<ob::SE3StateSpace>();
    switch (problem.stateSpace) {
        case StateSpaceKind::Dubins:
            return std::make_shared<ob::DubinsStateSpace>(problem.turningRadius);
        case StateSpaceKind::DubinsSymmetric:
            return std::make_shared<ob::DubinsStateSpace>(problem.turningRadius, true);
        case StateSpaceKind::ReedsShepp:
            return std::make_shared<ob::ReedsSheppStateSpace>(problem.turningRadius);
        case StateSpaceKind::SE2:
            break;
    }
    return std::make_shared<ob::SE2StateSpace>();
}

void setPositionBounds(ob::StateSpace& space, ProblemKind kind,
                       const ob::RealVectorBounds& bounds) {
    if (kind == ProblemKind::SE2)
        space.as<ob::SE2StateSpace>()->setBounds(bounds);
    else
        space.as<ob::SE3StateSpace>()->setBounds(bounds);
}

}  // namespace

Problem::Problem(const ExperimentSpec& experiment) : spec_(experiment) {
    RobotModels robots;  // this problem's alone
    build(robots);
}

Problem::Problem(const ExperimentSpec& experiment, RobotModels& robots) : spec_(experiment) {
    build(robots);
}

void Problem::build(RobotModels& robots) {
    if (isRobot())
        buildRobot(robots);
    else
        buildRigidBody();
    finishSetup();
}

void Problem::buildRobot(RobotModels& robots) {
    robot_ = std::make_unique<RobotProblem>(*spec_.problem.robotScene, robots);
    jointSpace_ = std::make_unique<problem::JointSpace>(*robot_);
    si_ = std::make_shared<ob::SpaceInformation>(jointSpace_->space());
    si_->setStateValidityChecker(problem::makeJointSpaceChecker(si_, *jointSpace_));
    if (robot_->vampChecker())
        si_->setMotionValidator(problem::makeJointSpaceMotionValidator(si_, *jointSpace_));
}

void Problem::buildRigidBody() {
    const ProblemSpec& problem = spec_.problem;
    const Mesh robot = loadMesh(problem.robot);
    const std::optional<Mesh> world =
        problem.world ? std::optional<Mesh>(loadMesh(*problem.world)) : std::nullopt;
    const Mesh* worldMesh = world ? &*world : nullptr;
    scene_ = std::make_unique<CollisionScene>(robot, robotShift(robot, problem.kind), worldMesh);

    const ob::RealVectorBounds bounds = positionBounds(problem, worldMesh).box;
    if (isControl()) {
        si_ = makeKinodynamicSpaceInformation(kinodynamicSystem(problem.control), bounds);
    } else {
        const ob::StateSpacePtr space = makeStateSpace(problem);
        setPositionBounds(*space, problem.kind, bounds);
        // The SpaceInformation picks the motion validator for the space itself: discrete
        // checking, or the Dubins / Reeds-Shepp validators that follow the curves.
        si_ = std::make_shared<ob::SpaceInformation>(space);
    }
    si_->setStateValidityChecker(std::make_shared<MeshValidityChecker>(si_, *this));
}

void Problem::finishSetup() {
    si_->setup();
    const ob::StateSpacePtr& space = si_->getStateSpace();
    defaults_ = std::make_unique<Defaults>(
        Defaults{space->getLongestValidSegmentFraction(), space->getValidSegmentCountFactor()});
    if (isControl()) {
        const auto& control = static_cast<const oc::SpaceInformation&>(*si_);
        defaults_->control =
            ControlDefaults{control.getPropagationStepSize(), control.getMinControlDuration(),
                            control.getMaxControlDuration()};
    }
}

Problem::~Problem() = default;

ob::ScopedState<> Problem::stateAt(const Pose& pose) const {
    const ob::StateSpacePtr& space = si_->getStateSpace();
    if (isControl()) return kinodynamicState(kinodynamicSystem(spec_.problem.control), space, pose);
    ob::ScopedState<> state(space);
    if (spec_.problem.kind == ProblemKind::SE2) {
        // The yaw is kept as written: outside [-pi, pi) it is an invalid state, as in OMPL.
        auto& se2 = *state->as<ob::SE2StateSpace::StateType>();
        se2.setXY(pose.x, pose.y);
        se2.setYaw(pose.theta);
    } else {
        auto& se3 = *state->as<ob::SE3StateSpace::StateType>();
        se3.setXYZ(pose.x, pose.y, pose.z);
        se3.rotation().setAxisAngle(pose.axisX, pose.axisY, pose.axisZ, pose.theta);
    }
    return state;
}

ob::ScopedState<> Problem::startState() const {
    if (!isRobot()) return stateAt(spec_.problem.start);
    ob::ScopedState<> state(si_);
    jointSpace_->setValues(robot_->startValues().data(), state.get());
    return state;
}

// A robot problem's first goal: the state its constraints name (not its tolerance box's
// middle, which a joint limit may have cut).
ob::ScopedState<> Problem::goalState() const {
    if (!isRobot()) return stateAt(spec_.problem.goal);
    ob::ScopedState<> state(si_);
    jointSpace_->setValues(robot_->goals().front().target.data(), state.get());
    return state;
}

void Problem::checkPathsWithMeshes() {
    if (isRobot()) jointSpace_->checkPathsWithFcl(true);
}

const RobotConfiguration& Problem::robotAt(const ob::State* state) const {
    return jointSpace_->configurationAt(state);
}

std::vector<ExperimentParameter> Problem::loadedParameters() const {
    if (!isRobot()) return {};
    const SourceLocation& where = spec_.problem.robotScene->urdf.where;
    const RobotSceneSpec& spec = *spec_.problem.robotScene;
    const bool vamp = spec.collisionBackend == RobotCollisionBackend::Vamp;
    return {{"collision_checker", "STRING", vamp ? "vamp" : "fcl", spec.collisionBackendAt},
            {"planning_group", "STRING", robot_->group().name, where},
            {"robot", "STRING", robot_->robot().name(), where}};
}

Eigen::Isometry3d Problem::robotPose(const ob::State* state) const {
    const ob::State* pose =
        isControl() ? poseOf(kinodynamicSystem(spec_.problem.control), state) : state;
    return transformOf(spec_.problem.kind, pose);
}

std::string Problem::describe(const ob::ProblemDefinitionPtr& pdef) const {
    std::ostringstream out;
    if (isRobot()) {
        for (const std::string& fact : problem::robotFacts(*jointSpace_)) out << fact << "\n";
        out << "\n";
    }
    si_->printProperties(out);
    si_->printSettings(out);
    // OMPL.app's SimpleSetup::setup() gives its SimpleSetup OMPL's default planner, so the
    // SimpleSetup::print() of the log shows that planner too.
    const ob::PlannerPtr planner = ompl::tools::SelfConfig::getDefaultPlanner(pdef->getGoal());
    planner->setProblemDefinition(pdef);
    planner->setup();
    planner->printProperties(out);
    planner->printSettings(out);
    pdef->print(out);
    return out.str();
}

}  // namespace bench_mpi
