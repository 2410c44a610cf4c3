#pragma once
// The sandbox helper's one operation: run a task in a fresh child process and watch it.

#include <sys/types.h>

#include "bench_mpi/matrix.hpp"
#include "bench_mpi/records.hpp"
#include "bench_mpi/run.hpp"
#include "memory_cgroup.hpp"

namespace bench_mpi::sandbox {

// Frames from a run's process to the helper.
enum class ChildMessage : int {
    ProgressSample = 1,  // ProgressSample
    Measured = 2,        // PropertyMap: all known so far, once solve() has returned (repeated)
    Final = 3,           // RunRecord (its progress was streamed before)
    Failed = 4,          // std::string: an error outside the planner's solve()
    Task = 5,            // Task, from the helper to a batch's process: its next run
};

struct ProgressSample {
    std::vector<std::string> names;
    std::vector<std::string> values;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& names& values;
    }
};

struct RunProcess;

// Runs tasks, each in a fresh child process forked from this one (so the problems already
// built here are shared copy-on-write), and watches each until it has reported or is gone.
// Where this process can make memory cgroups (and kNoCgroupVariable is not set), each run is
// in one of its own, capped at mem_limit, and its peak `memory REAL` is the cgroup's. In batch
// mode (`batch = 1`) one child runs the tasks of a planner instance one after another, each
// with its own peak (VmHWM reset, and the cgroup's) and CPU time; it is replaced by a fresh one
// for another planner instance, or after a run that did not end with its record.
class IsolatedRuns {
  public:
    // Makes this process a child subreaper that ignores SIGPIPE (a batch's process may be gone
    // when its next task is written), and looks for memory cgroups.
    IsolatedRuns();
    ~IsolatedRuns();
    IsolatedRuns(const IsolatedRuns&) = delete;
    IsolatedRuns& operator=(const IsolatedRuns&) = delete;

    // Always returns one record, whatever the planner did. The task's problem is built here,
    // before the fork, so no run pays for loading meshes.
    RunRecord run(TaskRunner& runner, const Task& task);

    // Ends and reaps the last run's process (sent SIGKILL once it had reported) and
    // whatever it left behind, and removes its cgroup. Each run() starts with this (but the
    // next of a batch); the destructor ends with it.
    void finish();

  private:
    bool batchGoesOn(const Task& task) const;  // the live batch process runs this task's planner

    std::optional<RunCgroups> cgroups_;
    std::optional<RunCgroup> cgroup_;
    std::unique_ptr<RunProcess> process_;  // the last run's, until finish()
};

}  // namespace bench_mpi::sandbox
