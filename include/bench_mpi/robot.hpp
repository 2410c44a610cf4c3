#pragma once
// Robots in planning scenes, with MoveIt's meaning (docs/robots.md): a URDF read by urdfdom with
// its SRDF (tinyxml2), a MoveIt planning scene and motion plan request (yaml-cpp), forward
// kinematics by KDL, collision checking by FCL with a broad phase (link meshes through the
// geometry module's assimp loading). No OMPL here: a configuration is a value per joint.
//
// Every mistake in a file is a JobError at the file's line ("scene0001.yaml:23: ..."); a file
// that cannot be read at the cfg line that names it.

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "bench_mpi/config.hpp"

namespace bench_mpi {

// A value beyond a joint's limit by at most this much is at the limit: URDFs round their limits
// (±3.14159) where states hold ±pi exactly.
constexpr double kJointLimitTolerance = 1e-5;

enum class JointType { Revolute, Continuous, Prismatic, Fixed, Floating, Planar };
const char* jointTypeName(JointType type);

struct JointMimic {
    std::size_t leader = 0;  // into RobotModel::joints()
    double multiplier = 1, offset = 0;
};

struct RobotJoint {
    std::string name;
    JointType type = JointType::Fixed;
    std::size_t parentLink = 0, childLink = 0;  // into RobotModel::links()
    double lower = 0, upper = 0;                // the limits of revolute and prismatic joints
    std::optional<JointMimic> mimic;            // its value follows its leader's
    int line = 0;                               // of its <joint> in the URDF

    // Revolute, continuous and prismatic joints have one value; fixed ones none, floating and
    // planar ones a transform.
    bool hasValue() const;
    bool isBounded() const { return type == JointType::Revolute || type == JointType::Prismatic; }
    // "[-2.9671, 2.9671]" for a bounded joint, "continuous" for a continuous one.
    std::string limitsText() const;
};

struct RobotLink {
    std::string name;
    std::optional<std::size_t> parentJoint;  // none for the root
    std::size_t collisionShapes = 0;         // its <collision> elements
};

struct PlanningGroup {
    std::string name;
    std::vector<std::size_t> variables;  // its joints with a value but mimic ones, in tree order
};

// A robot's configuration: a value for each joint (those with one use it), a transform for each
// floating or planar joint, and the root link's pose in the world (the SRDF's virtual joint).
struct RobotConfiguration {
    std::vector<double> values;                      // by joint index
    std::vector<Eigen::Isometry3d> jointTransforms;  // by joint index
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
};

class RobotModel {
  public:
    struct Data;  // the module's own (src/robot/model_data.hpp)

    // Reads the URDF, its collision meshes and the SRDF. Throws JobError: at the cfg line of a
    // file that cannot be read, at the file's line for malformed XML, a package:// that does not
    // resolve, a mesh that cannot be loaded, or an SRDF naming a link, joint or group the robot
    // lacks.
    static std::shared_ptr<const RobotModel> load(const JobFile& urdf, const JobFile& srdf);
    explicit RobotModel(std::unique_ptr<Data> data);
    ~RobotModel();

    const std::string& name() const;
    const JobFile& urdf() const;
    const JobFile& srdf() const;
    const std::vector<RobotLink>& links() const;
    // In tree order (a parent's joints before its children's; siblings by name, as urdfdom and
    // MoveIt order them).
    const std::vector<RobotJoint>& joints() const;
    std::optional<std::size_t> jointNamed(std::string_view name) const;
    std::optional<std::size_t> linkNamed(std::string_view name) const;

    // The SRDF's groups; null for a name it does not define.
    const PlanningGroup* group(std::string_view name) const;
    std::vector<std::string> groupNames() const;
    // An SRDF group state's joint values; null when the group has no state of that name.
    const std::vector<std::pair<std::size_t, double>>* groupState(std::string_view group,
                                                                  std::string_view name) const;
    std::vector<std::string> groupStateNames(std::string_view group) const;
    // The SRDF's virtual joint ("virtual_joint"); empty when it declares none.
    const std::string& virtualJointName() const;

    // Pairs of links the SRDF's disable_collisions names (never checked).
    bool srdfDisables(std::size_t linkA, std::size_t linkB) const;
    std::size_t srdfDisabledPairs() const;
    // Whether two links are one rigid body: joined by fixed joints only.
    bool rigidlyJoined(std::size_t linkA, std::size_t linkB) const;

    // Every value 0 (within the limits: the nearest limit), every transform the identity.
    RobotConfiguration zeroConfiguration() const;
    // Every link's pose in the world. `poses` is resized to links().size().
    void linkPoses(const RobotConfiguration& configuration,
                   std::vector<Eigen::Isometry3d>& poses) const;

    const Data& data() const { return *data_; }

  private:
    std::unique_ptr<Data> data_;
};

// The robot models of one process, each loaded once: the experiments of a job that share a robot
// share its model and its meshes.
class RobotModels {
  public:
    std::shared_ptr<const RobotModel> load(const JobFile& urdf, const JobFile& srdf);

  private:
    std::map<std::pair<std::string, std::string>, std::shared_ptr<const RobotModel>> models_;
};

// Values and transforms a state message gives (moveit_msgs/RobotState): joint_state's names and
// positions, multi_dof_joint_state's joint names and transforms.
struct RobotStateMessage {
    struct Value {
        std::size_t joint;
        double value;
        int line;
    };
    struct Transform {
        std::optional<std::size_t> joint;  // none: the virtual joint
        Eigen::Isometry3d transform;
        int line;
    };
    std::vector<Value> values;
    std::vector<Transform> transforms;
    // Joints it names that the robot lacks but the job ignores (`ignored_joints`): their values
    // are left out. (Published sets name joints their URDFs dropped: Fetch's l_wheel_joint.)
    std::vector<std::string> ignoredJoints;

    // `configuration` with these values and transforms on it; mimic joints follow their leaders.
    void applyTo(const RobotModel& robot, RobotConfiguration& configuration) const;
};

// One world object of a planning scene, as `check` and --dry-run describe it.
struct SceneObject {
    std::string id;
    std::vector<std::string> shapes;  // "box 0.7 x 0.7 x 0.04 at (0.57, 0.16, -0.49)"
    int line = 0;
};

// A planning scene file (moveit_msgs/PlanningScene): its world objects, its allowed collision
// matrix and its robot state.
class RobotScene {
  public:
    struct Data;  // src/robot/scene_data.hpp

    // Throws JobError at the file's line for an unknown primitive type, a wrong number of
    // dimensions, a matrix that is not square, a joint the robot lacks (but those in
    // `ignoredJoints`), malformed YAML.
    static RobotScene load(const JobFile& file, const RobotModel& robot,
                           const std::vector<std::string>& ignoredJoints);
    RobotScene(RobotScene&&) noexcept;
    ~RobotScene();

    const JobFile& file() const;
    const std::vector<SceneObject>& objects() const;
    const RobotStateMessage& robotState() const;
    // What the matrix says of two names (links or objects): allowed or not; nothing when it
    // names not both (nor has a default entry for one).
    std::optional<bool> matrixAllows(std::string_view a, std::string_view b) const;

    const Data& data() const { return *data_; }

  private:
    explicit RobotScene(std::unique_ptr<Data> data);
    std::unique_ptr<Data> data_;
};

struct JointConstraint {
    std::size_t joint = 0;
    double position = 0, above = 0, below = 0;  // the tolerances (0 when absent)
    int line = 0;
};

// A motion plan request file (moveit_msgs/MotionPlanRequest).
struct MotionRequest {
    JobFile file;
    std::string group;
    int groupLine = 0;
    RobotStateMessage start;
    std::vector<std::vector<JointConstraint>> goals;  // each of goal_constraints
    std::optional<double> allowedPlanningTime;        // recorded, not obeyed
    std::string plannerId;                            // recorded, not obeyed

    // Throws JobError at the file's line for a joint the robot lacks (in the start state, but
    // those in `ignoredJoints`), a position or orientation constraint, malformed YAML.
    static MotionRequest load(const JobFile& file, const RobotModel& robot,
                              const std::vector<std::string>& ignoredJoints);
};

// The link pairs and link-object pairs a scene has, and how many of them are checked.
struct PairCounts {
    std::size_t checked = 0, allowed = 0;
};

// Collision checks of one robot in one scene: each link's shapes, placed by forward kinematics,
// against each world object and each other link, but the pairs the scene's matrix or the SRDF
// allows, and pairs of links that are one rigid body and that neither names (docs/robots.md).
// Contact is penetration or touching. Queries are const and safe from several threads at once.
class RobotCollisionChecker {
  public:
    RobotCollisionChecker(std::shared_ptr<const RobotModel> robot, const RobotScene& scene);
    ~RobotCollisionChecker();

    bool inCollision(const RobotConfiguration& configuration) const;
    // The first pair in contact ("panda_link5 x side_cap", "panda_link1 x panda_link7").
    std::optional<std::string> contact(const RobotConfiguration& configuration) const;
    // The smallest distance of a checked pair; 0 in contact, +inf without checked pairs.
    double clearance(const RobotConfiguration& configuration) const;

    PairCounts linkPairs() const;    // link x link, of links with collision shapes
    PairCounts objectPairs() const;  // link x world object

  private:
    struct Checks;
    std::unique_ptr<Checks> checks_;
};

class RobotProblem;

// VAMP's collision checks (`collision_checker = vamp`, docs/robots.md#vamp): the sphere model
// VAMP has of its robots (panda, ur5, fetch, baxter) against the scene's boxes, spheres and
// cylinders (as capsules), with SIMD. Values are the planning group's variables in the group's
// order. Queries are const and safe from several threads at once.
class VampCollisionChecker {
  public:
    // Whether this bench_mpi was built with VAMP (BENCH_MPI_VAMP).
    static bool available();
    // Throws JobError at `where` (the `collision_checker` line) when built without VAMP, or for a
    // group whose variables are not the joints of one of VAMP's robots, or a robot whose root is
    // not at the world's origin; at the scene's line for an object with a shape VAMP lacks (a
    // mesh, a cone, a plane).
    VampCollisionChecker(const RobotProblem& problem, const SourceLocation& where);
    ~VampCollisionChecker();

    bool isValid(const double* values) const;
    // The straight motion, at VAMP's resolution for the robot.
    bool motionValid(const double* from, const double* to) const;
    // "VAMP's panda, 59 spheres; the scene as 6 cuboids, 2 capsules, 0 spheres"
    std::string description() const;

    struct Checks;  // src/robot/vamp_checker.cpp

  private:
    std::unique_ptr<Checks> checks_;
};

// A robot problem resolved from its job keys and files: the robot (shared through `models`), the
// scene, the request, the planning group, the start (the scene's robot state, the request's start
// state on it, the job's `start` on that) and the goal (the request's joint constraints, or the
// job's `goal`), each value within the limits by kJointLimitTolerance put at the limit.
class RobotProblem {
  public:
    // Throws JobError: a group the SRDF does not define, a joint the robot lacks, a goal outside
    // the joint limits or unreachable by the group, a group without variables or with a floating
    // or planar joint, and every error of the files.
    RobotProblem(const RobotSceneSpec& spec, RobotModels& models);
    ~RobotProblem();

    const RobotModel& robot() const { return *robot_; }
    const RobotScene& scene() const { return *scene_; }
    const MotionRequest& request() const { return request_; }
    const PlanningGroup& group() const { return *group_; }
    const RobotCollisionChecker& checker() const { return *checker_; }
    // VAMP's checker, where the job chose it (`collision_checker = vamp`); else null.
    const VampCollisionChecker* vampChecker() const { return vampChecker_.get(); }

    // The start: every joint's value, the rest of the robot's among them.
    const RobotConfiguration& start() const { return start_; }
    // The group's variables at the start, in the group's order.
    std::vector<double> startValues() const;
    // The goal: for each goal constraint, a box of the group's variables (low == high where the
    // constraint has no tolerance; a variable it does not name spans its limits) and the goal
    // itself: the constraints' positions, the start's value where none names the variable.
    struct GoalBox {
        std::vector<double> low, high, target;
        bool isPoint() const { return low == high; }
    };
    const std::vector<GoalBox>& goals() const { return goals_; }
    std::string goalSource() const;  // where the goal comes from, for describe()

    // `start()` with the group's variables set to `values` (mimic joints following).
    void setGroupValues(const double* values, RobotConfiguration& configuration) const;
    // Why a configuration is invalid (the first joint outside its limits, or the first pair in
    // contact), or nothing when it is valid.
    std::optional<std::string> whyInvalid(const RobotConfiguration& configuration) const;
    // A variable of the group beyond its limits by more than kJointLimitTolerance (the rest of
    // the robot does not move, and MoveIt checks the group's bounds).
    std::optional<std::string> outsideLimits(const RobotConfiguration& configuration) const;

  private:
    RobotConfiguration withTarget(const JointTarget& target, const RobotConfiguration& base) const;
    GoalBox goalBox(const std::vector<JointConstraint>& constraints) const;

    std::shared_ptr<const RobotModel> robot_;
    std::unique_ptr<RobotScene> scene_;
    MotionRequest request_;
    const PlanningGroup* group_ = nullptr;
    std::unique_ptr<RobotCollisionChecker> checker_;
    std::unique_ptr<VampCollisionChecker> vampChecker_;
    RobotConfiguration start_;
    std::vector<GoalBox> goals_;
    std::string goalSource_;
};

}  // namespace bench_mpi
