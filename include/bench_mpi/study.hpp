#pragma once
// Reading a finished or running study: any database of OMPL's benchmark schema (bench_mpi's
// own, a running job's, imported OMPL and MoveIt logs, merged ones, ompl_benchmark_statistics'
// own), read-only and the way Planner Arena reads it (columns by position, enums for labels,
// planner names without geometric_/control_), and aggregated per experiment and planner in one
// pass over the runs, so that a database of a million runs is never held in memory as rows;
// then per value of what a study sweeps (experiment parameters, planners named by their values).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bench_mpi {

namespace study {
struct StudyData;
}

// A database that is missing, unreadable or not of the schema: what() is "<file>: <what>".
class StudyError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

enum class AttributeKind { Real, Integer, Boolean, Enum, Text };

// A column of runs (after id, experimentid, plannerid), of progress (after runid, time) or of
// experiments (after the twelfth, an experiment parameter).
struct Attribute {
    std::string column;        // as in the table: "solution_length"
    std::string label;         // underscores shown as spaces: "solution length"
    std::string declaredType;  // as declared: "REAL", "BOOLEAN", "ENUM", "INTEGER", ...
    AttributeKind kind = AttributeKind::Text;
    // Enum: the label of each value, from the enums rows of that name (enumLabels[value]).
    std::vector<std::string> enumLabels;
    // "s" for a time (a REAL column `time` or ending in `_time`, as OMPL and MoveIt name
    // them: seconds), else "".
    std::string unit;

    bool numeric() const { return kind == AttributeKind::Real || kind == AttributeKind::Integer; }
};

// One experiments row: the twelve fixed columns, then the experiment parameters.
struct Experiment {
    std::int64_t id = 0;
    std::string name;
    double totalTime = 0;       // seconds
    double timeLimit = 0;       // seconds per run
    double memoryLimit = 0;     // MB per run
    std::int64_t runCount = 0;  // runs per planner as announced; -1 if the log had none
    std::string version;        // "OMPL 1.5.2"
    std::string hostname;
    std::string cpuInfo;
    std::string date;
    std::string seed;
    std::string setup;
    // The value (as text) of each of Study::experimentParameters(), in order; nullopt: NULL.
    std::vector<std::optional<std::string>> parameters;
    // The name without the values a problem sweep appended to it: each "_KEY=VALUE" (or
    // " KEY=VALUE") whose KEY, '.' read as '_', is a parameter this row has a value of
    // ("narrow" of "narrow_world=passage-1.5.obj"). The name itself when there is none.
    std::string baseName;
};

struct PlannerConfig {
    std::int64_t id = 0;
    std::string settings;  // plannerConfigs.settings as stored ("name = value\n;...")
};

// The configurations of one name, grouped as Planner Arena groups them.
struct Planner {
    std::string name;                    // plannerConfigs.name: "geometric_RRTConnect"
    std::string displayName;             // without geometric_ / control_: "RRTConnect"
    std::vector<PlannerConfig> configs;  // in id order
    // A planner sweep names each instance by its values: "RRT range=2 goal_bias=0.05" is
    // sweepBase "RRT" with {range, 2}, {goal_bias, 0.05}. A name that is not of that form
    // ("RRT", "RRT fast") has no values and its displayName as sweepBase.
    std::string sweepBase;
    std::vector<std::pair<std::string, std::string>> sweptValues;
};

// A machine of bench_mpi's node table (bench_nodes).
struct Node {
    std::int64_t id = 0;
    std::string hostname;
    std::string cpuModel;  // lscpu's "Model name"; "" if not there
    std::string cpuInfo;   // the whole lscpu text
    std::int64_t cores = 0;
    std::int64_t memoryBytes = 0;
    std::string os;
    std::string omplVersion;
    std::string benchMpiVersion;
    std::string schedulerJobId;  // "" outside a batch scheduler
    std::string isolation;       // "pid namespace", "subreaper" or "in process"
};

// How many runs had one value of a boolean or enum attribute (or one way of ending).
struct ValueCount {
    std::int64_t value = 0;  // as stored; for an ending, its index in Study::endings()
    std::string label;       // the enum label, "false"/"true", the ending
    std::uint64_t count = 0;
};

// One attribute over the runs of one experiment and planner. Missing values (NULL, or text in
// a numeric column) are left out of `values` and counted.
struct Distribution {
    std::uint64_t missing = 0;
    std::vector<double> values;      // Real, Integer (and Boolean, Enum as numbers): ascending
    std::vector<ValueCount> counts;  // Boolean, Enum: per value present, ascending
};

// The runs of one experiment and one planner (all of that name's configurations).
struct RunGroup {
    std::size_t experiment = 0;  // index into Study::experiments()
    std::size_t planner = 0;     // index into Study::planners()
    std::uint64_t runs = 0;
    // How the runs ended, in Study::endings() order (only the endings that occurred):
    // bench_mpi's termination where the database has it, else from OMPL's status.
    std::vector<ValueCount> endings;
    std::vector<Distribution> attributes;  // one per attribute asked for, in that order
};

// The values of one attribute on one node (bench_nodes) for one experiment and planner.
struct NodeDistribution {
    std::size_t experiment = 0;
    std::size_t planner = 0;
    std::optional<std::int64_t> nodeId;  // nullopt: runs without a node (imported ones)
    Distribution values;
};

// Values swept over experiments rows, found by Study::sweeps.
enum class SweepSource {
    ExperimentParameter,  // a numeric column of experiments after the twelfth
    PlannerName,          // a key of planner names "<base> key=value ..." with numeric values
};

// The runs of one line of a sweep at one value, pooled.
struct SweepPoint {
    double value = 0;
    std::uint64_t runs = 0;
    std::vector<Distribution> attributes;  // as the RunGroups' attributes, pooled
};

struct SweepLine {
    // An experiment parameter's sweep: the planner's displayName. A planner sweep: its
    // sweepBase with the values of its other keys ("RRT goal_bias=0.05").
    std::string name;
    std::vector<SweepPoint> points;  // by value, ascending
};

struct StudySweep {
    SweepSource source = SweepSource::ExperimentParameter;
    std::string key;    // the experiments column ("passage") or the planner names' key ("range")
    std::string label;  // the column's label ("goal theta"), the planner key as written
    // An experiment parameter's sweep: the other parameters (labels) that take several values
    // among the rows of one value, whose runs are pooled there. Empty for a planner sweep.
    std::vector<std::string> pooledOver;
    std::vector<SweepLine> lines;  // in order of the first planner of each
};

// Each run's time and whether it solved, for time to solve (Kaplan-Meier): the pairs that
// Distribution, sorted per attribute, does not keep.
struct RunTime {
    double time = 0;
    bool solved = false;
};
struct RunTimes {
    std::size_t experiment = 0;
    std::size_t planner = 0;
    std::vector<RunTime> runs;  // in run id order
};

// The runs of one experiment and planner split by `solved`, with the values of some numeric
// attributes over the solved runs only: the time to solve or a solution's cost, the unsolved
// runs counted apart (a cost table counts them as infinite, PAR10 as ten time limits).
struct SolvedRuns {
    std::size_t experiment = 0;
    std::size_t planner = 0;
    std::uint64_t solved = 0;    // solved = 1
    std::uint64_t unsolved = 0;  // solved = 0 (any other number too)
    std::uint64_t unknown = 0;   // solved NULL, or no solved column: neither
    // One per attribute asked for: its values over the solved runs (missing: solved runs
    // without a number in it).
    std::vector<Distribution> ofSolved;
};

struct ProgressSample {
    std::size_t experiment = 0;
    std::size_t planner = 0;
    std::int64_t runId = 0;
    double time = 0;
    // One per progress column asked for; nullopt: no value yet (no solution so far).
    std::vector<std::optional<double>> values;
};

// A run that did not end normally: termination other than "completed", or (without bench_mpi's
// termination column) status Crash.
struct AbnormalRun {
    std::int64_t runId = 0;
    std::size_t experiment = 0;
    std::size_t planner = 0;
    std::string ending;  // the termination label ("hard timeout") or "crash"
    std::string status;  // OMPL's status label; "" if NULL
    std::optional<std::int64_t> nodeId;
    std::string console;  // the tail of its stdout and stderr (bench_console); "" if none
};

struct AbnormalRuns {
    std::uint64_t total = 0;         // how many there are
    std::vector<AbnormalRun> first;  // the first of them (by run id), as many as asked for
};

// An open database, read-only, inside one read transaction: every answer is of the same
// snapshot, and a job that writes the database (WAL) is never blocked or disturbed. Keep it
// for as long as the answers are needed, not longer: while it lives, the writer's WAL cannot
// be checkpointed past its snapshot and grows. Once no one writes the database, closing it
// leaves nothing beside it (no -wal, no -shm: see sqlite::Database::Access::ReadOnly).
class Study {
  public:
    // Throws StudyError naming the file if it is missing, unreadable, not an SQLite database
    // or lacks the tables experiments, plannerConfigs and runs.
    static Study open(const std::filesystem::path& file);

    Study(Study&&) noexcept;
    Study& operator=(Study&&) noexcept;
    ~Study();

    const std::filesystem::path& file() const;

    const std::vector<Experiment>& experiments() const;          // in id order
    const std::vector<Attribute>& experimentParameters() const;  // experiments columns 13...
    const std::vector<Planner>& planners() const;  // by name, in order of the first config id
    const std::vector<Attribute>& runAttributes() const;       // runs columns 4..., in order
    const std::vector<Attribute>& progressAttributes() const;  // progress columns 3..., in order
    const std::vector<Node>& nodes() const;                    // empty without bench_nodes
    // bench_job (key, value) rows: "state" is running, stopped or complete. Empty without it.
    const std::vector<std::pair<std::string, std::string>>& jobValues() const;

    // The run attribute of that column, or nullptr.
    const Attribute* runAttribute(const std::string& column) const;
    // A run's planning time: `time`, or MoveIt's `total_time`; nullptr if there is neither.
    const Attribute* timeAttribute() const;
    // True if runs has bench_mpi's termination column.
    bool hasTermination() const;
    // Every label RunGroup::endings can hold, in order: the termination labels where runs has
    // that column ("completed", "hard timeout", ...), then for runs without a termination
    // "completed" (if not there yet), "crash" (status Crash) and "not recorded" (no status).
    const std::vector<std::string>& endings() const;

    // One pass over runs: every (experiment, planner) with runs, with the distribution of each
    // of the run attributes named (columns). Throws StudyError for a column runs lacks.
    std::vector<RunGroup> runGroups(const std::vector<std::string>& attributeColumns) const;
    // One pass: per experiment and planner, the runs by `solved` and the numeric attributes'
    // values (columns) over the solved runs. Throws StudyError for a column runs lacks.
    std::vector<SolvedRuns> solvedRuns(const std::vector<std::string>& attributeColumns) const;
    // One pass: the attribute's values per experiment, planner and node (runs.node_id); with
    // no node_id column, one entry per experiment and planner without a node.
    std::vector<NodeDistribution> byNode(const std::string& attributeColumn) const;
    // One pass: each run's time (timeAttribute()) and solved per experiment and planner; a run
    // without a time is left out, one with a NULL solved counts as unsolved. Empty without a
    // time attribute.
    std::vector<RunTimes> runTimes() const;
    // Every progress sample, by run id then time, with the values of the attributes (progress
    // columns) named: one pass for all of them. Throws StudyError for a column progress lacks.
    void forEachProgressSample(const std::vector<std::string>& attributeColumns,
                               const std::function<void(const ProgressSample&)>& visit) const;
    // The runs that did not end normally, with their console tails: the first `limit`.
    AbnormalRuns abnormalRuns(std::size_t limit) const;
    // The values swept over these experiments rows (indices into experiments()), with two
    // distinct numbers or more: each numeric experiment parameter (rows without a number in
    // it left out), then each key of the planner names, in order of first appearance. The
    // points pool `groups`, runGroups() of these rows (those of other rows are ignored); no
    // pass over runs.
    std::vector<StudySweep> sweeps(const std::vector<std::size_t>& rows,
                                   const std::vector<const RunGroup*>& groups) const;

  private:
    explicit Study(std::unique_ptr<study::StudyData> data);
    std::unique_ptr<study::StudyData> data_;
};

// Planner Arena's display name: "geometric_RRTConnect" -> "RRTConnect".
std::string plannerDisplayName(const std::string& name);

// The runs of several groups as one distribution (values sorted, counts summed per value).
Distribution pooledDistribution(const std::vector<const Distribution*>& parts);

}  // namespace bench_mpi
