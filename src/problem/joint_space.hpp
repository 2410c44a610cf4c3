#pragma once
// A robot problem in OMPL's terms (docs/robots.md): the planning group's joint space (bounded
// revolute and prismatic joints as real dimensions, continuous joints as SO(2)), a validity checker
// that places the robot by forward kinematics and checks it for collisions, the goal. Internal to
// the problem module.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "bench_mpi/robot.hpp"

namespace bench_mpi::problem {

class JointSpace {
  public:
    explicit JointSpace(const RobotProblem& robot);

    const ompl::base::StateSpacePtr& space() const { return space_; }
    const RobotProblem& robot() const { return robot_; }

    // A state's values of the group's variables, in the group's order, and back.
    void valuesOf(const ompl::base::State* state, double* values) const;
    void setValues(const double* values, ompl::base::State* state) const;
    // The robot at a state: the start with the group's variables set. The configuration is the
    // calling thread's own, reused by its next call.
    const RobotConfiguration& configurationAt(const ompl::base::State* state) const;

    // VAMP's checker while the robot plans with it (`collision_checker = vamp`); null where the
    // job chose FCL, and after checkPathsWithFcl(true): a run's path is checked with FCL on the
    // meshes, whatever planned it (docs/robots.md#vamp).
    const VampCollisionChecker* planningVamp() const;
    void checkPathsWithFcl(bool fcl) { pathsWithFcl_ = fcl; }

  private:
    const RobotProblem& robot_;
    ompl::base::StateSpacePtr space_;
    std::vector<ompl::base::StateSpace::ValueLocation> locations_;  // by variable
    std::uint64_t identity_;  // tells one JointSpace's thread buffers from another's
    std::atomic<bool> pathsWithFcl_{false};
};

// Valid: within the joint limits and no pair in contact that is checked.
ompl::base::StateValidityCheckerPtr makeJointSpaceChecker(const ompl::base::SpaceInformationPtr& si,
                                                          const JointSpace& space);

// Where the robot plans with VAMP: its motions at VAMP's resolution (and those that need the last
// valid state, OMPL's discrete checks of VAMP's states); with FCL's discrete checks after
// checkPathsWithFcl(true).
ompl::base::MotionValidatorPtr makeJointSpaceMotionValidator(
    const ompl::base::SpaceInformationPtr& si, const JointSpace& space);

// The goal: OMPL's goal states with `threshold` when every goal constraint is exact, else a region
// of the constraints' tolerance boxes that planners can sample.
ompl::base::GoalPtr makeJointSpaceGoal(const ompl::base::SpaceInformationPtr& si,
                                       const JointSpace& space, double threshold);

// What --dry-run, check and the log's setup say of the robot problem: the robot, its group's
// joints with their limits, the pairs checked and allowed, the scene's objects, start and goal.
std::vector<std::string> robotFacts(const JointSpace& space);

}  // namespace bench_mpi::problem
