#pragma once
// The plain data that crosses process boundaries: the job a process is sent, what a run
// produced, what a planner configuration, an experiment's setup and a node look like. No OMPL
// and no MPI here, so that the run code can produce these, the sandbox and the MPI farm can
// carry them, and the result store can write them, without any of them knowing the others.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

struct rusage;

namespace bench_mpi {

// Property names carry their type as the last word, exactly as OMPL writes them:
// "time REAL", "status ENUM", "graph states INTEGER".
using PropertyMap = std::map<std::string, std::string>;

// Where a process gets the job from: the master sends it to every worker, a worker to its
// sandbox helper, so that every process runs the job the master checked.
struct JobSource {
    std::string file;  // relative meshes and plugins resolve against its folder
    std::string text;
    std::vector<std::string> plugins;  // --plugin libraries, absolute

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& file& text& plugins;
    }
};

// One finished run, as OMPL's Benchmark records it plus bench_mpi's additions.
struct RunRecord {
    std::uint64_t taskId = 0;
    PropertyMap properties;                          // values formatted as OMPL formats them
    std::vector<std::string> progressNames;          // sorted, "time REAL" included; empty if none
    std::vector<std::vector<std::string>> progress;  // one row per sample, in progressNames order
    // Only when the job saves paths and the run has a solution: the path as OMPL.app's .path
    // file holds it, and its cost under the problem's objective (path length without one),
    // signed so that lower is better whatever the objective.
    std::string pathText;
    double pathCost = 0;
    // The end of what the run printed (stdout and stderr), kept for runs that did not end
    // normally.
    std::string consoleTail;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& taskId& properties& progressNames& progress& pathText& pathCost& consoleTail;
    }
};

// A planner configuration as the OMPL log names it: "geometric_RRTConnect" plus its common
// properties (planner parameters and SpaceInformation parameters).
struct PlannerRecord {
    std::string name;
    PropertyMap commonProperties;  // "range" -> "0.879845"

    // The plannerConfigs.settings text of ompl_benchmark_statistics: each "key = value\n"
    // followed by ';'.
    std::string settings() const;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& name& commonProperties;
    }
};

// What a worker learns when it builds an experiment's problem: the setup text of the log and
// one PlannerRecord per planner instance, in the job's planner order.
struct ExperimentSetupRecord {
    std::uint32_t experiment = 0;
    std::string setupText;  // ends with '\n'
    std::vector<PlannerRecord> planners;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& experiment& setupText& planners;
    }
};

// The machine a worker runs on, as it announces itself.
struct NodeRecord {
    std::string hostname;
    std::string cpuInfo;  // lscpu's output, as OMPL records it
    unsigned cores = 0;   // online CPUs
    std::uint64_t memoryBytes = 0;
    std::string os;  // uname: system, release, machine
    std::string omplVersion;
    std::string benchMpiVersion;
    std::string schedulerJobId;  // SLURM_JOB_ID, PBS_JOBID or LSB_JOBID; empty outside a batch job
    // How its runs are kept apart: "pid namespace", "subreaper" (the sandbox's), or
    // "in process" (--in-process: no sandbox).
    std::string isolation;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& hostname& cpuInfo& cores& memoryBytes& os& omplVersion& benchMpiVersion& schedulerJobId&
            isolation;
    }
};

// How a run ended, recorded as the run property "termination ENUM" (with its own enum line
// in the log); "termination signal INTEGER" holds the signal number when there was one. The
// status property stays within OMPL's own enum (Timeout for a hard timeout, Crash for the
// rest), so Planner Arena reads it.
enum class Termination : int {
    Completed = 0,           // the planner returned and every property was measured
    HardTimeout = 1,         // killed at time_limit + grace
    MemoryLimit = 2,         // killed (or refused memory) for exceeding mem_limit
    Signal = 3,              // died of a signal (segfault, abort, ...)
    Exception = 4,           // the planner threw
    ExitWithoutResult = 5,   // the run's process exited before reporting a result
    MeasurementTimeout = 6,  // solve() returned, but simplifying or measuring overran its limit
    MalformedResult = 7,     // the run's process sent bytes that are not a result
    SandboxFailure = 8,      // the run's helper failed twice (died, stalled, could not fork)
};
const std::vector<std::string>& terminationNames();  // by value: "completed", "hard timeout", ...

// OMPL's PlannerStatus::StatusType, the value of "status ENUM" (src/run checks it against
// OMPL's own).
enum class PlannerStatusCode : int {
    Unknown = 0,
    InvalidStart = 1,
    InvalidGoal = 2,
    UnrecognizedGoalType = 3,
    Timeout = 4,
    ApproximateSolution = 5,
    ExactSolution = 6,
    Crash = 7,
    Abort = 8,
};
std::string enumText(PlannerStatusCode status);  // as "status ENUM" holds it: "4"
std::string enumText(Termination termination);   // as "termination ENUM" holds it: "1"

// OMPL 1.5.2's status enum line, 0-based in this order (PlannerStatus::asString).
const std::vector<std::string>& plannerStatusNames();

// Marks a run that did not end by itself, or whose result was lost: `termination`, OMPL's
// nearest status unless solve() had returned one (Timeout for a hard timeout, Crash for the
// rest), not solved, and the seconds it had where known. What the properties already hold
// (measured before it went wrong) is kept.
void markUnfinished(PropertyMap& properties, Termination termination, bool solveReturned,
                    std::optional<double> seconds);
// The whole row of such a run of task `taskId` with `seed`, nothing measured: `why` is its
// console tail.
RunRecord unfinishedRun(std::uint64_t taskId, std::uint32_t seed, Termination termination,
                        std::optional<double> seconds, const std::string& why);

// User plus system CPU time of a getrusage() or wait4() answer, in seconds.
double cpuSeconds(const ::rusage& usage);

// Formats a double as OMPL's ompl::toString does: classic locale, 6 significant digits.
std::string formatReal(double value);

}  // namespace bench_mpi
