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
};

struct ProgressSample {
    std::vector<std::string> names;
    std::vector<std::string> values;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& names& values;
    }
};

// Runs tasks, each in a fresh child process forked from this one (so the problems already
// built here are shared copy-on-write), and watches each until it has reported or is gone.
// Where this process can make memory cgroups (and kNoCgroupVariable is not set), each run is
// in one of its own, capped at mem_limit, and its peak `memory REAL` is the cgroup's.
class IsolatedRuns {
  public:
    IsolatedRuns();  // makes this process a child subreaper, and looks for memory cgroups
    ~IsolatedRuns();
    IsolatedRuns(const IsolatedRuns&) = delete;
    IsolatedRuns& operator=(const IsolatedRuns&) = delete;

    // Always returns one record, whatever the planner did. The task's problem is built here,
    // before the fork, so no run pays for loading meshes.
    RunRecord run(TaskRunner& runner, const Task& task);

    // Ends and reaps the last run's process (sent SIGKILL once it had reported) and
    // whatever it left behind, and removes its cgroup. Each run() starts with this; the
    // destructor ends with it.
    void finish();

  private:
    std::optional<RunCgroups> cgroups_;
    std::optional<RunCgroup> cgroup_;
};

}  // namespace bench_mpi::sandbox
