#include <sstream>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/tools/config/SelfConfig.h>

#include "problem_geometry.hpp"
#include "space_defaults.hpp"

namespace bench_mpi {

namespace ob = ompl::base;

namespace {

// Spec 8.5: SE2 is a turn about z, then a move to (x, y, 0); SE3 a rotation by the state's
// quaternion (stored x, y, z, w), then a move.
Eigen::Isometry3d poseOf(ProblemKind kind, const ob::State* state) {
    if (kind == ProblemKind::SE2) {
        const auto& se2 = *state->as<ob::SE2StateSpace::StateType>();
        return Eigen::Translation3d(se2.getX(), se2.getY(), 0.0) *
               Eigen::AngleAxisd(se2.getYaw(), Eigen::Vector3d::UnitZ());
    }
    const auto& se3 = *state->as<ob::SE3StateSpace::StateType>();
    const auto& q = se3.rotation();
    return Eigen::Translation3d(se3.getX(), se3.getY(), se3.getZ()) *
           Eigen::Quaterniond(q.w, q.x, q.y, q.z);
}

// OMPL.app's FCLStateValidityChecker: in bounds and no triangle of the robot touching one of
// the world; the clearance is FCL's exact distance.
class MeshValidityChecker : public ob::StateValidityChecker {
  public:
    MeshValidityChecker(const ob::SpaceInformationPtr& si, const CollisionScene& scene,
                        ProblemKind kind)
        : ob::StateValidityChecker(si), scene_(scene), kind_(kind) {
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
    }

    bool isValid(const ob::State* state) const override {
        return si_->satisfiesBounds(state) && !scene_.inCollision(poseOf(kind_, state));
    }

    double clearance(const ob::State* state) const override {
        return scene_.clearance(poseOf(kind_, state));
    }

  private:
    const CollisionScene& scene_;
    ProblemKind kind_;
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
    const ProblemSpec& problem = spec_.problem;
    const Mesh robot = loadMesh(problem.robot);
    const std::optional<Mesh> world =
        problem.world ? std::optional<Mesh>(loadMesh(*problem.world)) : std::nullopt;
    const Mesh* worldMesh = world ? &*world : nullptr;
    scene_ = std::make_unique<CollisionScene>(robot, robotShift(robot, problem.kind), worldMesh);

    const ob::StateSpacePtr space = makeStateSpace(problem);
    setPositionBounds(*space, problem.kind, positionBounds(problem, worldMesh).box);
    // The SpaceInformation picks the motion validator for the space itself: discrete
    // checking, or the Dubins / Reeds-Shepp validators that follow the curves.
    si_ = std::make_shared<ob::SpaceInformation>(space);
    si_->setStateValidityChecker(std::make_shared<MeshValidityChecker>(si_, *scene_, problem.kind));
    si_->setup();
    defaults_ = std::make_unique<Defaults>(
        Defaults{space->getLongestValidSegmentFraction(), space->getValidSegmentCountFactor()});
}

Problem::~Problem() = default;

namespace {

ob::ScopedState<> stateAt(const ob::StateSpacePtr& space, ProblemKind kind, const Pose& pose) {
    ob::ScopedState<> state(space);
    if (kind == ProblemKind::SE2) {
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

}  // namespace

ob::ScopedState<> Problem::startState() const {
    return stateAt(si_->getStateSpace(), spec_.problem.kind, spec_.problem.start);
}

ob::ScopedState<> Problem::goalState() const {
    return stateAt(si_->getStateSpace(), spec_.problem.kind, spec_.problem.goal);
}

Eigen::Isometry3d Problem::robotPose(const ob::State* state) const {
    return poseOf(spec_.problem.kind, state);
}

std::string Problem::describe(const ob::ProblemDefinitionPtr& pdef) const {
    std::ostringstream out;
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
