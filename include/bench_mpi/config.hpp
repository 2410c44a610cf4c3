#pragma once
// Jobs: an OMPL.app benchmark .cfg (one experiment) or a bench_mpi job holding several
// experiments, parsed strictly. Every value keeps the file and line it came from, so that
// later checks (meshes, planners, planner parameters) can report "file:line: what is wrong".
// This module knows nothing of OMPL: keys it cannot judge alone (planner parameters,
// SpaceInformation parameters) are kept as Settings and checked by the modules that can.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace bench_mpi {

struct SourceLocation {
    std::string file;
    int line = 0;  // 1-based; 0 when the error concerns the whole file

    std::string str() const;  // "file:line" (or "file" when line is 0)
};

// An error the user caused and can fix, reported as "file:line: message".
class JobError : public std::runtime_error {
  public:
    JobError(SourceLocation where, const std::string& message);
    const SourceLocation& where() const { return where_; }
    const std::string& message() const { return message_; }

  private:
    SourceLocation where_;
    std::string message_;
};

// One `key = value` line as written (key without its section prefix).
struct Setting {
    std::string key;
    std::string value;
    SourceLocation where;
};

// One value a sweep gave a planner instance or an experiment (docs/jobs.md, "Sweeps and
// experiment parameters"): `rrt.range = sweep(1, 2, 4)` gives three instances, each with one
// SweptValue{"range", ...}.
struct SweptValue {
    std::string key;       // as written: "range" (a planner parameter), "goal.theta", "world",
                           // "parameter.width"
    std::string value;     // the text the key gets: as listed, or as a range computes it ("0.15")
    SourceLocation where;  // the line of the sweep
};

// An experiment parameter: an OMPL experiment property (a "<name> <TYPE> = <value>" line of
// the log, a column of experiments after the twelfth). Declared as `parameter.NAME = VALUE`,
// or made by a sweep of a problem key.
struct ExperimentParameter {
    std::string name;   // a bare SQL identifier (ompl_benchmark_statistics inserts it unquoted):
                        // NAME, or the swept key with each '.' and '-' as '_' ("goal_theta")
    std::string type;   // "INTEGER", "REAL", "BOOLEAN" or "STRING"
    std::string value;  // as text (a BOOLEAN as 0 or 1)
    SourceLocation where;
};

enum class ProblemKind { SE2, SE3 };
enum class StateSpaceKind { SE2, Dubins, DubinsSymmetric, ReedsShepp };  // SE2 problems only
// `control =`: OMPL.app's kinodynamic systems, planned with control planners. The cars move in
// SE2 problems, the blimp and the quadrotor in SE3 ones.
enum class ControlSystem { None, KinematicCar, DynamicCar, Blimp, Quadrotor };
enum class ObjectiveKind { None, PathLength, MaxMinClearance, MechanicalWork };
enum class SavePaths { None, All, Best };

// A start or goal pose as the cfg writes it. For SE2, theta is the yaw; for SE3 it is the angle
// of the rotation about (axisX, axisY, axisZ) (OMPL's setAxisAngle).
struct Pose {
    double x = 0, y = 0, z = 0;
    double theta = 0;
    double axisX = 0, axisY = 0, axisZ = 0;
    SourceLocation where;  // the first line of the pose's keys
};

// A file a job names: a mesh, a robot's URDF, a planner plugin library (`plugin = path` in
// [benchmark], see bench_mpi/plugin.hpp).
struct JobFile {
    std::filesystem::path path;  // resolved: as written if absolute, else against the cfg folder
    std::string asWritten;
    SourceLocation where;
};
using MeshFile = JobFile;
using PluginFile = JobFile;

// Position bounds, 2 axes for SE2 problems and 3 for SE3.
struct Box {
    std::vector<double> low, high;
    SourceLocation where;
};

// A start or goal that the job gives a robot problem (`start =`, `goal =`), instead of the
// request's: an SRDF group state of the planning group (`ready`), values of some of the
// robot's joints (`panda_joint1=0.3, panda_joint4=-2`), or a value for each of the group's
// variables in the group's order (`0 -0.785 0 -2.356 0 1.571 0.785`).
struct JointTarget {
    std::string groupState;
    std::vector<std::pair<std::string, double>> jointValues;
    std::vector<double> groupValues;
    SourceLocation where;
};

// What checks a robot's states and motions while it plans (`collision_checker`,
// docs/robots.md): FCL on the URDF's and the scene's shapes, or VAMP's sphere model of a robot
// VAMP knows. Paths are checked with FCL either way.
enum class RobotCollisionBackend { Fcl, Vamp };

// A robot in a MoveIt planning scene, planned for as a motion plan request asks (docs/robots.md):
// `urdf`, `srdf`, and `scene` with `request`, or one problem of a set (`problems =`, a folder of
// MotionBenchMaker's sceneNNNN.yaml and requestNNNN.yaml).
struct RobotSceneSpec {
    JobFile urdf, srdf, scene, request;
    std::optional<Setting> group;  // `group =`: the planning group, instead of the request's
    std::optional<JointTarget> start, goal;
    // `ignored_joints`: joints the scenes' and requests' states name that the robot lacks (its
    // URDF dropped them: Fetch's wheels), whose values are left out; any other unknown joint in
    // a state is an error.
    std::vector<std::string> ignoredJoints;
    SourceLocation ignoredJointsAt;
    // A problem of a set: the set's name (the experiment's name without its number), and this
    // problem's number as its files write it ("0001"); both empty for a single problem.
    std::string setName, number;
    // `problems.invalid = skip`: a problem whose start or goal is invalid is left out of the
    // job (counted and named) instead of being an error.
    bool skipInvalid = false;
    RobotCollisionBackend collisionBackend = RobotCollisionBackend::Fcl;
    SourceLocation collisionBackendAt;  // of `collision_checker`; the urdf's line without one
};

struct ProblemSpec {
    // The experiment name ("NO_NAME" when the cfg has none, as OMPL writes), followed, in an
    // experiment a sweep made, by "_key=value" per swept key ("maze_world=alpha-1.0.dae").
    std::string name;
    ProblemKind kind = ProblemKind::SE2;
    MeshFile robot;
    std::optional<MeshFile> world;  // absent: no obstacles
    Pose start, goal;
    double threshold = 1e-6;
    std::optional<Box> volume;  // absent: inferred from the world as OMPL.app does
    ObjectiveKind objective = ObjectiveKind::None;
    std::optional<double> objectiveThreshold;
    SourceLocation objectiveAt;
    StateSpaceKind stateSpace = StateSpaceKind::SE2;
    double turningRadius = 1.0;
    ControlSystem control = ControlSystem::None;  // None: a geometric problem
    // A robot problem (`urdf =`) instead of a rigid body: then robot, world, start, goal,
    // volume and the SE2 keys are unused.
    std::optional<RobotSceneSpec> robotScene;
    // Keys of [problem] that OMPL.app passes on as "context": `sampler` and its parameters,
    // and SpaceInformation parameters such as longest_valid_segment_fraction (and, for control
    // problems, min_control_duration, max_control_duration, propagation_step_size). Checked by
    // the problem module against what the space declares.
    std::vector<Setting> context;
};

struct PlannerSpec {
    std::string shortName;        // registry name, lower case ("rrtconnect")
    SourceLocation where;         // the line that created this instance
    std::optional<Setting> name;  // `p.name = X`: the log shows geometric_X
    std::vector<Setting> params;  // `p.param = v`, key = param, in file order
    // The global context with this instance's `problem.K = V` lines on top (instance wins).
    std::vector<Setting> context;
    // The instance as declared, before sweeps expand it: its index among the experiment's
    // declared instances in OMPL.app's order, and the values its sweeps gave it (empty when it
    // sweeps nothing; then `params` hold them too). Seeds derive from these, so adding a value
    // to a sweep leaves the other values' seeds as they were.
    std::uint32_t declared = 0;
    std::vector<SweptValue> swept;
};

// The bounds the parser puts on [benchmark] numbers, so that every conversion downstream fits
// its type. Seconds (time_limit, grace, measurement_limit, progress_interval): at most a week,
// so that their sum plus the sandbox's margins, in milliseconds, fits an int (poll's timeout,
// 24.8 days) and, in nanoseconds, a std::chrono duration. mem_limit: at most 2^40 MB, so that
// its bytes, plus the resident size a run's cap adds to them, fit 64 bits. run_count: at most
// matrix.hpp's kMaxRunSeed, so that one planner instance's runs never share a seed (and it fits an
// int).
constexpr double kMaxSeconds = 7 * 24 * 3600.0;
constexpr double kMaxMemLimitMb = 1099511627776.0;  // 2^40
// A shorter progress interval would have the sampling thread spin instead of sample.
constexpr double kMinProgressInterval = 0.001;
constexpr unsigned kMaxRunCount = 2147483562u;
// A name at most this long keeps the file names made from it (<job>.<name>.log,
// <name>_<planner>_<run>.path) within the 255 bytes a file name may have.
constexpr std::size_t kMaxExperimentNameLength = 128;

struct BenchmarkSpec {
    double timeLimit = 0;  // seconds per run
    double memLimit = 0;   // MB per run
    unsigned runCount = 0;
    SavePaths savePaths = SavePaths::None;
    bool simplify = true;
    double progressInterval = 0.05;  // seconds between progress samples (OMPL's default)
    // Seconds a run's solve() may take beyond time_limit before its process is killed.
    double grace = 1.0;
    // Seconds the run has, once solve() has returned, to simplify and measure its solution
    // (`measurement_limit`; default max(10, time_limit), which OMPL.app's hardest shipped
    // problems need).
    double measurementLimit = 10.0;
    // `batch = 1`, for trusted planners: the sandbox runs a planner instance's runs one after
    // another in one process, replaced only when a run crashes or is killed (docs/sandbox.md).
    bool batch = false;
};

// A run's limits as the run and the sandbox keep them, in seconds and bytes. runLimits() is
// the one place they are made from the job ([benchmark]'s time_limit, grace,
// measurement_limit and mem_limit).
struct RunLimits {
    double timeSeconds = 0;         // the planner is asked to keep it
    double graceSeconds = 0;        // beyond timeSeconds before the run's process is killed
    double measurementSeconds = 0;  // once solve() has returned, to simplify and measure
    std::uint64_t memoryBytes = 0;  // what the run may add to the memory it started with

    double hardTimeSeconds() const { return timeSeconds + graceSeconds; }
};
RunLimits runLimits(const BenchmarkSpec& benchmark);

struct ExperimentSpec {
    ProblemSpec problem;
    BenchmarkSpec benchmark;
    // In OMPL.app's order (by short name, then file order), a swept instance expanded in place.
    std::vector<PlannerSpec> planners;
    SourceLocation where;
    // The experiment as declared (its index among the job's experiments as written) and the
    // values its problem sweeps gave it, as PlannerSpec's.
    std::uint32_t declared = 0;
    std::vector<SweptValue> swept;
    // `parameter.NAME` lines and the swept problem keys, sorted by name as OMPL writes them.
    std::vector<ExperimentParameter> parameters;
};

struct Job {
    std::filesystem::path file;
    std::string text;  // the job file as read (its hash identifies the job)
    // Job-wide keys of [benchmark]; in a job with several experiments they belong in the
    // shared part, before the first [experiment].
    std::optional<std::uint64_t> seed;  // `seed`; absent: the caller chooses one and records it
    std::filesystem::path outputDir;    // `output` against the cfg folder; default: the cfg folder
    std::vector<PluginFile> plugins;    // `plugin`, the one key that may be repeated: file order
    std::vector<ExperimentSpec> experiments;
    // Accepted but noteworthy things (a key OMPL.app ignores too), as "file:line: text".
    std::vector<std::string> warnings;
};

// How many planner instances (over all experiments, after sweeps) a job may have unless the
// user confirms more (`--allow-large-sweep`): a typo in a sweep must not queue a billion runs.
constexpr std::uint64_t kDefaultMaxPlannerInstances = 10000;

struct ParseOptions {
    // A job whose sweeps expand it past this is a JobError at its largest sweep, raised before
    // anything is expanded. (A job without sweeps has the instances it lists.)
    std::uint64_t maxPlannerInstances = UINT64_MAX;
};

// Reads and parses a job file. Throws JobError for every mistake in it.
Job parseJobFile(const std::filesystem::path& file, const ParseOptions& options = {});

// Parses job text as if read from `file` (relative mesh paths resolve against its folder).
Job parseJob(std::string_view text, const std::filesystem::path& file,
             const ParseOptions& options = {});

}  // namespace bench_mpi
