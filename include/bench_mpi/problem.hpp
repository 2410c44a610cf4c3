#pragma once
// An experiment's planning problem in OMPL terms, built from its ProblemSpec exactly as
// OMPL.app 1.5.2 builds it (docs/cfg-format.md, geometry.md, kinodynamic.md): state space and
// bounds (given, or inferred from the world and enlarged to hold start and goal), the mesh validity
// checker, start, goal, threshold and objective. A `control =` problem gets a
// control::SpaceInformation: the system's state and control spaces, its dynamics integrated by
// OMPL's ODE solver, and its propagation step and control durations. Built once per experiment and
// reused for every run.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include "bench_mpi/config.hpp"
#include "bench_mpi/geometry.hpp"
#include "bench_mpi/robot.hpp"

namespace bench_mpi {

namespace problem {
class JointSpace;
}

class Problem {
  public:
    // Loads the meshes and builds the space. Throws JobError naming the cfg line of the
    // offending key (a mesh that cannot be loaded, bounds that cannot hold start and goal), or
    // for a robot problem the file and line of what is wrong (docs/robots.md).
    explicit Problem(const ExperimentSpec& experiment);
    // A robot problem's robot comes from `robots`, so that the experiments of one robot share
    // its model and meshes.
    Problem(const ExperimentSpec& experiment, RobotModels& robots);
    ~Problem();
    Problem(const Problem&) = delete;
    Problem& operator=(const Problem&) = delete;

    const ExperimentSpec& spec() const { return spec_; }
    // A control::SpaceInformation when isControl().
    const ompl::base::SpaceInformationPtr& spaceInformation() const { return si_; }
    bool isControl() const { return spec_.problem.control != ControlSystem::None; }
    // A robot in a planning scene (`urdf =`), planned in its group's joint space.
    bool isRobot() const { return spec_.problem.robotScene.has_value(); }
    // A rigid body's world (not for a robot problem).
    const CollisionScene& scene() const { return *scene_; }
    // A robot problem's robot, scene, request and goal, and its joint space.
    const RobotProblem& robot() const { return *robot_; }
    const problem::JointSpace& jointSpace() const { return *jointSpace_; }
    // A robot problem's robot at a state: the start with the group's variables set (the calling
    // thread's own configuration, reused by its next call).
    const RobotConfiguration& robotAt(const ompl::base::State* state) const;
    // The experiment parameters that a robot problem's loaded files name: the robot, its
    // planning group and the checker it plans with (`robot`, `planning_group`,
    // `collision_checker`: fcl or vamp); none for a rigid body.
    std::vector<ExperimentParameter> loadedParameters() const;

    // Configures the SpaceInformation for one planner instance and returns a fresh problem
    // definition for it. The problem's own defaults are restored first, then `context` (the
    // instance's merged context, or the global one) is applied: SpaceInformation parameters,
    // the valid-state sampler and its parameters, objective.threshold (and for control
    // problems min_control_duration, max_control_duration, propagation_step_size). So no
    // instance ever inherits another's settings. Throws JobError for an unknown key or a bad
    // value.
    ompl::base::ProblemDefinitionPtr prepare(const std::vector<Setting>& context);

    // After a run's solve(): its path is checked (correct solution, clearance, simplification)
    // with FCL on the meshes also where the robot planned with VAMP's spheres
    // (docs/robots.md#vamp), until the next prepare(). Nothing changes for other problems.
    void checkPathsWithMeshes();

    // Start and goal as states of the space (full states, at rest, for control problems).
    ompl::base::ScopedState<> startState() const;
    ompl::base::ScopedState<> goalState() const;

    // The robot's pose for a state (the geometric component: SE2 or SE3, the state's first
    // component in a control problem with velocities).
    Eigen::Isometry3d robotPose(const ompl::base::State* state) const;

    // The "setup" text of the OMPL log: what SimpleSetup::print shows for this problem.
    std::string describe(const ompl::base::ProblemDefinitionPtr& pdef) const;

  private:
    struct Defaults;
    void build(RobotModels& robots);
    void buildRigidBody();
    void buildRobot(RobotModels& robots);
    void finishSetup();
    ompl::base::ScopedState<> stateAt(const Pose& pose) const;
    ExperimentSpec spec_;
    std::unique_ptr<CollisionScene> scene_;
    std::unique_ptr<RobotProblem> robot_;
    std::unique_ptr<problem::JointSpace> jointSpace_;
    ompl::base::SpaceInformationPtr si_;
    std::unique_ptr<Defaults> defaults_;
};

// What `bench_mpi check` reports.
struct StateCheck {
    std::string what;  // "start", "goal", or "path line 12"
    bool inBounds = false;
    bool collisionFree = false;
    double clearance = 0;
    // A robot problem's reason: the joint outside its limits, or the pair in contact
    // ("panda_link5 × side_cap"); empty when valid.
    std::string why;
    bool valid() const { return inBounds && collisionFree; }
};

struct MotionCheck {
    int fromLine = 0, toLine = 0;  // path file lines of the two states
    bool valid = false;
    std::string why;  // what is wrong with an invalid control motion; empty otherwise
};

struct ProblemCheck {
    std::vector<std::string> facts;  // meshes, triangle counts, bounds and where they came from
    StateCheck start, goal;
    bool ok() const { return start.valid() && goal.valid(); }
};

struct PathCheck {
    std::vector<StateCheck> states;    // one per path line
    std::vector<MotionCheck> motions;  // one per consecutive pair
    double goalDistance = 0;           // from the last state to the goal
    double minClearance = 0;
    std::size_t invalidStates() const;
    std::size_t invalidMotions() const;
};

ProblemCheck checkProblem(Problem& problem);

// Reads an OMPL.app .path file (one state a line: "x y theta" or "x y z qx qy qz qw", the GUI
// and printAsMatrix styles both) and checks every state and every motion between consecutive
// states with the problem's validity checker and motion validator. Yaw is wrapped into
// [-pi, pi) and quaternions are renormalised, as readers of these files must.
// A control problem reads the control path format (docs/path-files.md: the full state, the control
// and its duration on each line; the first line is the start with zero controls and duration). A
// motion is valid when its control is within the control bounds and propagating it from the
// previous line's state, step by step as planners do, keeps every step valid and ends within
// kControlPathTolerance × the space's maximum extent of the line's state. The files hold 6
// significant digits, so a re-propagation cannot match to the last bit: on save_paths output of
// all four systems (OMPL.app's Maze_kcar, BugTrap_dcar, cubicles with the blimp and the
// quadrotor) the worst miss measured 1e-6 × the extent, a hundredth of the tolerance.
// Throws JobError (naming the path file and line) for a malformed file.
PathCheck checkPath(Problem& problem, const std::filesystem::path& pathFile);
constexpr double kControlPathTolerance = 1e-4;

}  // namespace bench_mpi
