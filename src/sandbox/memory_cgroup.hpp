#pragma once
// A memory cgroup of its own for each run, where the node lets the sandbox helper make one
// (root, or a delegated cgroup v2 subtree): the kernel then caps exactly the memory the run's
// processes touch (page cache and kernel memory included, swap refused), keeps its peak,
// OOM-kills inside the run alone, and lists every process of the run, however it hid.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bench_mpi::sandbox {

enum class CgroupVersion { V1, V2 };

// A cgroup this process is in, on a hierarchy that has the memory controller.
struct CgroupPlace {
    CgroupVersion version;
    std::filesystem::path directory;  // where its files are

    bool operator==(const CgroupPlace& other) const {
        return version == other.version && directory == other.directory;
    }
};

// This process's memory cgroups, from the text of /proc/self/cgroup and
// /proc/self/mountinfo: the cgroup2 mount's first (the hierarchy Slurm and systemd delegate),
// then the v1 memory hierarchy's. Empty where no hierarchy with a memory controller is
// mounted.
std::vector<CgroupPlace> memoryCgroupsOf(const std::string& procSelfCgroup,
                                         const std::string& mountinfo);

class RunCgroup;

// Whether kNoCgroupVariable (sandbox.hpp) is set: the watchdog alone caps memory.
bool cgroupsDisabled();

// Where a helper makes its runs' cgroups: below a cgroup it may write in.
class RunCgroups {
  public:
    // The first of this process's memory cgroups that lets it make a capped cgroup (it tries:
    // it makes one, writes its limit and removes it); nullopt where none does. On cgroup v2 a
    // cgroup with processes cannot give its children the memory controller: a process alone in
    // its cgroup moves itself into a leaf below it first, and a process whose own cgroup
    // cannot (the sandbox helper, in its worker's leaf) makes them beside it.
    static std::optional<RunCgroups> find();
    // The same, from these places.
    static std::optional<RunCgroups> findIn(const std::vector<CgroupPlace>& places);

    // Cgroups under `parent` (one whose subtree_control has the memory controller, on v2),
    // made by a process in `home`.
    RunCgroups(CgroupVersion version, std::filesystem::path parent, std::filesystem::path home);

    CgroupVersion version() const { return version_; }
    const std::filesystem::path& parent() const { return parent_; }

    // A new, empty cgroup for one run, bench_mpi-run-<tag>-<n>: `limitBytes` of memory, no
    // swap. Its RunCgroup holds a lock (flock) on it while it lives; those left unlocked under
    // the same parent (by a helper that was killed) are emptied and removed first. Throws
    // std::runtime_error if it cannot be made.
    RunCgroup create(std::uint64_t limitBytes);

  private:
    CgroupVersion version_;
    std::filesystem::path parent_, home_;
    std::string tag_;  // random: tells its cgroups from those of other helpers
    unsigned made_ = 0;
};

// One run's memory cgroup. Its owner (the helper) stays outside it; the run's process joins
// it first thing after fork.
class RunCgroup {
  public:
    // `home`: the cgroup of its owner.
    RunCgroup(CgroupVersion version, std::filesystem::path directory, std::filesystem::path home);
    ~RunCgroup();  // empties and removes it
    RunCgroup(RunCgroup&& other) noexcept;
    RunCgroup& operator=(RunCgroup&&) = delete;
    RunCgroup(const RunCgroup&) = delete;
    RunCgroup& operator=(const RunCgroup&) = delete;

    const std::filesystem::path& directory() const { return directory_; }

    // Called by the run's process, with no allocation (it may be a fork of a threaded
    // process): moves it into the cgroup. Returns 0 or the errno of the failure.
    int join() const;

    // Where the kernel keeps no peak (cgroup v2 before Linux 5.19), the memory in use now
    // counts towards it: called as often as the run is watched.
    void sample();
    // The most the run's processes held at once, in bytes.
    std::uint64_t peakBytes() const;
    // The peak starts again at what its processes hold now (cgroup v1: memory.max_usage_in_bytes;
    // elsewhere it is sampled from then on): for the next run of a batch.
    void resetPeak();
    // Whether the kernel killed a process of the run for going past the limit.
    bool oomKilled() const;

    // Kills every process in it until none is left (cgroup.kill where the kernel has it, Linux
    // 5.14, else by pid from cgroup.procs, pass after pass); gives up after 10 s, leaving
    // processes stuck in the kernel to end later. Its owner, should a run as root have moved
    // it in, goes back home first.
    void empty();

  private:
    CgroupVersion version_;
    std::filesystem::path directory_;  // empty once moved from
    std::filesystem::path home_;
    int lockFd_ = -1;   // the directory, locked while this lives
    int procsFd_ = -1;  // cgroup.procs, open for join()
    std::uint64_t sampledPeak_ = 0;
    bool keptPeak_ = false;  // memory.peak or memory.max_usage_in_bytes exists
};

// Empties and removes the runs' cgroups under `parent` whose helper died before it could.
void removeAbandonedRunCgroups(const std::filesystem::path& parent);

// The pids listed in a cgroup.procs file's text.
std::vector<pid_t> pidsIn(const std::string& procsText);

// The value of `key` in a flat-keyed file's text ("key value" lines: memory.events,
// memory.oom_control); nullopt when the key is absent.
std::optional<std::uint64_t> keyedValue(const std::string& text, const std::string& key);

}  // namespace bench_mpi::sandbox
