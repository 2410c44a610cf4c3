#pragma once
// An experiment's planning problem in OMPL terms, built from its ProblemSpec exactly as
// OMPL.app 1.5.2 builds it (spec sections 4 and 8): state space and bounds (given, or
// inferred from the world and enlarged to hold start and goal), the mesh validity checker,
// start, goal, threshold and objective. Built once per experiment and reused for every run.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include "bench_mpi/config.hpp"
#include "bench_mpi/geometry.hpp"

namespace bench_mpi {

class Problem {
  public:
    // Loads the meshes and builds the space. Throws JobError naming the cfg line of the
    // offending key (a mesh that cannot be loaded, bounds that cannot hold start and goal).
    explicit Problem(const ExperimentSpec& experiment);
    ~Problem();
    Problem(const Problem&) = delete;
    Problem& operator=(const Problem&) = delete;

    const ExperimentSpec& spec() const { return spec_; }
    const ompl::base::SpaceInformationPtr& spaceInformation() const { return si_; }
    const CollisionScene& scene() const { return *scene_; }

    // Configures the SpaceInformation for one planner instance and returns a fresh problem
    // definition for it. The problem's own defaults are restored first, then `context` (the
    // instance's merged context, or the global one) is applied: SpaceInformation parameters,
    // the valid-state sampler and its parameters, objective.threshold. So no instance ever
    // inherits another's settings. Throws JobError for an unknown key or a bad value.
    ompl::base::ProblemDefinitionPtr prepare(const std::vector<Setting>& context);

    // Start and goal as states of the space.
    ompl::base::ScopedState<> startState() const;
    ompl::base::ScopedState<> goalState() const;

    // The robot's pose for a state (the geometric component: SE2 or SE3).
    Eigen::Isometry3d robotPose(const ompl::base::State* state) const;

    // The "setup" text of the OMPL log: what SimpleSetup::print shows for this problem.
    std::string describe(const ompl::base::ProblemDefinitionPtr& pdef) const;

  private:
    struct Defaults;
    ExperimentSpec spec_;
    std::unique_ptr<CollisionScene> scene_;
    ompl::base::SpaceInformationPtr si_;
    std::unique_ptr<Defaults> defaults_;
};

// What `bench_mpi check` reports.
struct StateCheck {
    std::string what;  // "start", "goal", or "path line 12"
    bool inBounds = false;
    bool collisionFree = false;
    double clearance = 0;
    bool valid() const { return inBounds && collisionFree; }
};

struct MotionCheck {
    int fromLine = 0, toLine = 0;  // path file lines of the two states
    bool valid = false;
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
// [-pi, pi) and quaternions are renormalised, as readers of these files must. Throws JobError
// (naming the path file and line) for a malformed file.
PathCheck checkPath(Problem& problem, const std::filesystem::path& pathFile);

}  // namespace bench_mpi
