#pragma once
// Every run in a process of its own, with hard limits. A worker starts one sandbox helper:
// bench_mpi itself, started with exec (so no MPI in it), which builds each experiment's
// problem once and fork()s a fresh child for every run, sharing the loaded problem
// copy-on-write. The child seeds OMPL, runs the planner and streams what it learns (progress
// samples as they are taken, the solve's properties once solve returns, then the whole
// record) through a pipe of its own; its stdout and stderr go to another pipe, of which the
// helper keeps the tail. The helper kills the child and every process below it at
// time_limit + grace or when it grows past mem_limit, reaps it with wait4, and turns what it
// saw into exactly one RunRecord with a truthful status and termination reason. Whatever a
// planner does costs that one run: never a forged result, a dead or hung worker, or a
// process left behind. This header knows no OMPL.

#include <memory>
#include <string>
#include <vector>

#include "bench_mpi/matrix.hpp"
#include "bench_mpi/records.hpp"

namespace bench_mpi {

// How a node keeps a run's processes apart from everything else. PidNamespace: the helper is
// PID 1 of a PID namespace of its own (with its own /proc), so no run can signal it or see
// anything outside, and when the helper dies the kernel kills every process in it.
// Subreaper: where the kernel allows no namespace, the helper is a child subreaper, which
// adopts whatever a run leaves, but runs can signal it and see the rest of the system.
enum class ProcessIsolation { PidNamespace, Subreaper };

// How a node caps a run's memory at mem_limit. Watchdog: the helper sums the resident memory
// of the run's processes every 5 ms and kills them all past the cap. CgroupV1, CgroupV2: where
// the helper may make cgroups (root, or a delegated cgroup v2 subtree), each run is in a memory
// cgroup of its own whose limit the kernel keeps, exactly, on the memory the run touches; the
// watchdog stays as a backstop.
enum class MemoryCap { Watchdog, CgroupV1, CgroupV2 };

struct SandboxIsolation {
    ProcessIsolation processes = ProcessIsolation::Subreaper;
    MemoryCap memory = MemoryCap::Watchdog;
};
// As bench_nodes.isolation records it: "pid namespace" or "subreaper", followed by
// ", cgroup v1 memory" or ", cgroup v2 memory" where a cgroup caps the runs' memory.
std::string isolationName(const SandboxIsolation& isolation);

// What this node's helpers use: a PID namespace where the kernel allows one (root, or an
// unprivileged user namespace), and a memory cgroup per run where this process can make one
// (it tries: it makes one and removes it); each tried once per process. Set
// kNoPidNamespaceVariable (to any non-empty value) to have helpers started as subreapers, e.g.
// to let a run signal its helper in a test, or to trace runs from outside; set
// kNoCgroupVariable to have the watchdog alone cap memory.
constexpr const char* kNoPidNamespaceVariable = "BENCH_MPI_NO_PID_NAMESPACE";
constexpr const char* kNoCgroupVariable = "BENCH_MPI_NO_CGROUP";
SandboxIsolation sandboxIsolation();

namespace sandbox {
class HelperSupervisor;
}

// The worker's handle on its helper process. With ProcessIsolation::Subreaper it makes its
// process a child subreaper, and ends every child of it that is not one of its helpers.
class Sandbox {
  public:
    // Starts the helper (`program` is the bench_mpi executable) and hands it the job.
    Sandbox(const std::string& program, const JobSource& job);
    // Ends the helper and reaps it.
    ~Sandbox();
    Sandbox(const Sandbox&) = delete;
    Sandbox& operator=(const Sandbox&) = delete;

    // Runs the task in a fresh child of the helper. The helper itself ends a run at
    // time_limit + grace. Should the helper fail during the run (not answer within
    // `answerWithinSeconds`: stopped, or stuck in the kernel; die, be killed; fail to fork;
    // answer with bytes that are no record of this task), it is killed with its run and
    // replaced, and the run starts again on the new helper, with its seed. If that one fails
    // too, the run is recorded as a hard timeout (neither answered in time) or a sandbox
    // failure, whose console tail says what happened both times. Throws std::runtime_error
    // for a job error the helper met (a mesh missing on this node, a planner plugin that does
    // not load there), or if no helper can be started: failures of the worker, not of a run.
    RunRecord run(const Task& task, double answerWithinSeconds);

  private:
    std::unique_ptr<sandbox::HelperSupervisor> helpers_;
};

// The argument that makes bench_mpi a sandbox helper, and the helper's whole life: reads the
// job and then tasks from the pipe the Sandbox gave it, answers each with a RunRecord, until
// the task pipe closes. Returns the process's exit status.
constexpr const char* kSandboxHelperArgument = "--sandbox-helper";
int runSandboxHelper();

// A worker's runs of one job, each in a Sandbox whose helper is this executable. The job's
// limits say how long a run's helper has to answer: the helper ends a run by time_limit +
// grace + measurement_limit, and kHelperMarginSeconds more covers building a problem.
class SandboxedRuns {
  public:
    static constexpr double kHelperMarginSeconds = 30;
    explicit SandboxedRuns(const JobSource& job);
    RunRecord run(const Task& task);

  private:
    std::vector<double> answerWithinSeconds_;  // by experiment
    Sandbox sandbox_;
};

}  // namespace bench_mpi
