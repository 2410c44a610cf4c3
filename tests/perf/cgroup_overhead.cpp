// What a run's memory cgroup costs: a child forked, that exits at once, reaped, per run,
// without a cgroup and with one made for it (limit written, joined by the child, emptied and
// removed after), as the sandbox helper does; making and removing a cgroup alone; and joining
// one cgroup that stays. Needs a node where this process can make memory cgroups (root, or a
// delegated cgroup v2 subtree).
//
//   perf_cgroup_overhead [runs, default 500]

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "memory_cgroup.hpp"
#include "step_timing.hpp"

namespace {

using bench_mpi::perf::timeEach;
using bench_mpi::perf::Timing;
using bench_mpi::sandbox::RunCgroup;
using bench_mpi::sandbox::RunCgroups;

void forkAndReap(const RunCgroup* cgroup) {
    const pid_t child = fork();
    if (child == 0) _exit(cgroup && cgroup->join() != 0 ? 1 : 0);
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "the child could not join its cgroup\n");
        std::exit(1);
    }
}

void print(const char* what, const Timing& timing) {
    std::printf("%-44s %10.3f %10.3f\n", what, timing.median * 1e3, timing.mean * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::atoi(argv[1]) : 500;
    std::optional<RunCgroups> cgroups = RunCgroups::find();
    if (!cgroups) {
        std::fprintf(stderr, "no memory cgroup can be made here\n");
        return 1;
    }
    const std::uint64_t limit = std::uint64_t{300} << 20;
    std::printf("cgroup %s under %s, %d runs\n\n",
                cgroups->version() == bench_mpi::sandbox::CgroupVersion::V1 ? "v1" : "v2",
                cgroups->parent().c_str(), runs);
    std::printf("%-44s %10s %10s\n", "", "median ms", "mean ms");
    const Timing plain = timeEach(runs, [](std::size_t) { forkAndReap(nullptr); });
    const Timing inCgroup = timeEach(runs, [&](std::size_t) {
        RunCgroup cgroup = cgroups->create(limit);
        forkAndReap(&cgroup);
    });
    const Timing makeAndRemove =
        timeEach(runs, [&](std::size_t) { RunCgroup cgroup = cgroups->create(limit); });
    const Timing joinOnly = [&] {
        RunCgroup cgroup = cgroups->create(limit);
        return timeEach(runs, [&](std::size_t) { forkAndReap(&cgroup); });
    }();
    print("fork, exit, reap", plain);
    print("the same in a cgroup made and removed for it", inCgroup);
    print("per-run overhead", {inCgroup.median - plain.median, inCgroup.mean - plain.mean});
    print("making and removing an empty cgroup alone", makeAndRemove);
    print("fork, join one cgroup, exit, reap", joinOnly);
    return 0;
}
