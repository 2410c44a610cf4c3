#pragma once
// Every run in a process of its own, with hard limits. A worker starts one sandbox helper:
// bench_mpi itself, started with exec (so no MPI in it), which builds each experiment's
// problem once and fork()s a fresh child for every run, sharing the loaded problem
// copy-on-write. The child seeds OMPL, runs the planner and streams what it learns (progress
// samples as they are taken, the solve's properties once solve returns, then the whole
// record) through a pipe of its own; its stdout and stderr go to another pipe, of which the
// helper keeps the tail. The helper kills the child's whole process group at
// time_limit + grace or when it grows past mem_limit, reaps it with wait4, and turns what it
// saw into exactly one RunRecord with a truthful status and termination reason. Whatever a
// planner does costs that one run. This header knows no OMPL.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_mpi/matrix.hpp"
#include "bench_mpi/records.hpp"

namespace bench_mpi {

// Where a process gets the job from: the master sends it to every worker, a worker to its
// helper, so that every process runs the job the master checked.
struct JobSource {
    std::string file;  // relative meshes and plugins resolve against its folder
    std::string text;
    std::vector<std::string> plugins;  // --plugin libraries, absolute

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& file& text& plugins;
    }
};

// The worker's handle on its helper process.
class Sandbox {
  public:
    // Starts the helper (`program` is the bench_mpi executable) and hands it the job.
    Sandbox(const std::string& program, const JobSource& job);
    // Ends the helper and reaps it.
    ~Sandbox();
    Sandbox(const Sandbox&) = delete;
    Sandbox& operator=(const Sandbox&) = delete;

    // Runs the task in a fresh child of the helper. The helper itself ends a run at
    // time_limit + grace; should it not answer within `answerWithinSeconds` (it is wedged:
    // stopped, or stuck in the kernel), it is killed with its run and replaced, and the run
    // starts again on the new helper; if that one does not answer either, the run is a hard
    // timeout that says so. Throws std::runtime_error only if the helper is gone (which no
    // planner can cause).
    RunRecord run(const Task& task, double answerWithinSeconds);

  private:
    struct Helper;
    void startHelper();
    void endHelper();
    // The helper's answer, or nothing if it gave none in time (it has then been replaced).
    std::optional<RunRecord> runOnHelper(const Task& task, double answerWithinSeconds);
    void replaceHelper();  // kills the helper (and its run) and starts a new one
    void reapAbandoned();  // those of the killed helpers that have died

    std::string program_;
    JobSource job_;
    std::unique_ptr<Helper> helper_;
    std::vector<int> abandoned_;  // pids of helpers killed for not answering
};

// The argument that makes bench_mpi a sandbox helper, and the helper's whole life: reads the
// job and then tasks from the pipe the Sandbox gave it, answers each with a RunRecord, until
// the task pipe closes. Returns the process's exit status.
constexpr const char* kSandboxHelperArgument = "--sandbox-helper";
int runSandboxHelper();

// This process's executable, for starting helpers (/proc/self/exe).
std::string currentExecutable();

}  // namespace bench_mpi
