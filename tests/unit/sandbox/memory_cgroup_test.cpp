// The memory cgroups of runs: finding this process's cgroups in /proc's text, the files'
// formats, and (where a cgroup can be made here) one emptied of every process and removed.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "memory_cgroup.hpp"
#include "test_support.hpp"

namespace bench_mpi::sandbox {
namespace {

namespace fs = std::filesystem;

// A machine of cgroup v1 with a cgroup2 mount beside it (this one's), abridged.
constexpr const char* kHybridCgroup =
    "9:name=systemd:/\n4:memory:/process_api/bba9e7\n3:cpu,cpuacct:/\n0::/\n";
constexpr const char* kHybridMountinfo =
    "31 22 0:28 / /sys/fs/cgroup rw,relatime - tmpfs tmpfs rw,mode=755\n"
    "32 31 0:29 / /sys/fs/cgroup/cpu,cpuacct rw,relatime - cgroup cgroup rw,cpu,cpuacct\n"
    "35 31 0:32 / /sys/fs/cgroup/memory rw,relatime - cgroup cgroup rw,memory\n"
    "41 31 0:38 / /sys/fs/cgroup/unified rw,relatime - cgroup2 cgroup2 rw\n";

TEST(MemoryCgroupPlaces, TheV1MemoryHierarchysCgroupOfThisProcess) {
    // The cgroup2 mount is left out: its directory has no cgroup.controllers naming memory.
    EXPECT_EQ(memoryCgroupsOf(kHybridCgroup, kHybridMountinfo),
              (std::vector<CgroupPlace>{
                  {CgroupVersion::V1, "/sys/fs/cgroup/memory/process_api/bba9e7"}}));
}

TEST(MemoryCgroupPlaces, TheCgroup2MountsFirstWhenItHasTheMemoryController) {
    test::ScratchDir dir;
    // A mount whose root is a cgroup below the hierarchy's (as in a cgroup namespace).
    const fs::path job = dir.path() / "step_0" / "task_1";
    fs::create_directories(job);
    std::ofstream(job / "cgroup.controllers") << "cpuset cpu io memory pids\n";
    const std::string cgroup = "0::/slurm/job_7/step_0/task_1\n";
    const std::string mountinfo = "29 23 0:26 /slurm/job_7 " + dir.path().string() +
                                  " rw,nosuid - cgroup2 cgroup2 rw,nsdelegate\n";
    EXPECT_EQ(memoryCgroupsOf(cgroup, mountinfo),
              (std::vector<CgroupPlace>{{CgroupVersion::V2, job}}));
    // Outside the mount's root: not reachable through it.
    EXPECT_EQ(memoryCgroupsOf("0::/other/job\n", mountinfo), std::vector<CgroupPlace>{});
}

TEST(MemoryCgroupPlaces, NoneWithoutAMemoryHierarchy) {
    EXPECT_EQ(
        memoryCgroupsOf("1:cpu:/\n", "32 31 0:29 / /sys/fs/cgroup/cpu rw - cgroup cgroup rw,cpu\n"),
        std::vector<CgroupPlace>{});
    // Directories that are no cgroups: nothing is found to work there.
    test::ScratchDir dir;
    EXPECT_FALSE(RunCgroups::findIn({{CgroupVersion::V1, dir.path()}}).has_value());
    EXPECT_FALSE(RunCgroups::findIn({{CgroupVersion::V2, dir.path()}}).has_value());
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 0);
}

TEST(MemoryCgroupFiles, KeyedValuesAndPids) {
    EXPECT_EQ(keyedValue("oom_kill_disable 0\nunder_oom 0\noom_kill 2\n", "oom_kill"), 2u);
    EXPECT_EQ(keyedValue("low 0\nhigh 0\nmax 5\noom 1\noom_kill 1\noom_group_kill 0\n", "oom"), 1u);
    EXPECT_EQ(keyedValue("oom_kill_disable 0\nunder_oom 0\n", "oom_kill"), std::nullopt);
    EXPECT_EQ(pidsIn("12\n345\n"), (std::vector<pid_t>{12, 345}));
    EXPECT_EQ(pidsIn(""), std::vector<pid_t>{});
}

// Processes that joined a run's cgroup, one of them in a session of its own and not this
// process's child: the cgroup is emptied of all of them and removed.
TEST(RunCgroup, IsEmptiedOfEveryProcessAndRemoved) {
    std::optional<RunCgroups> cgroups = RunCgroups::find();
    if (!cgroups)
        GTEST_SKIP() << "no memory cgroup can be made here (it needs root, or a delegated cgroup "
                        "v2 subtree with the memory controller)";
    std::optional<RunCgroup> cgroup = cgroups->create(64u << 20);
    const fs::path directory = cgroup->directory();
    EXPECT_TRUE(fs::exists(directory));
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    pid_t parentOfDaemon = -1;
    for (int i = 0; i < 2; ++i) {
        const pid_t child = fork();
        if (child == 0) {
            if (cgroup->join() != 0) _exit(1);
            if (i == 1 && fork() != 0) _exit(0);  // its child is orphaned (to init)
            if (i == 1) setsid();
            if (write(ready[1], "x", 1) != 1) _exit(1);
            for (;;) pause();
        }
        if (i == 1) parentOfDaemon = child;
    }
    int status = 0;
    ASSERT_EQ(waitpid(parentOfDaemon, &status, 0), parentOfDaemon);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    char byte;
    for (int i = 0; i < 2; ++i) ASSERT_EQ(read(ready[0], &byte, 1), 1);
    std::ifstream procs(directory / "cgroup.procs");
    const std::vector<pid_t> joined = pidsIn({std::istreambuf_iterator<char>(procs), {}});
    EXPECT_EQ(joined.size(), 2u);
    cgroup->empty();
    std::ifstream after(directory / "cgroup.procs");
    EXPECT_EQ(pidsIn({std::istreambuf_iterator<char>(after), {}}), std::vector<pid_t>{});
    cgroup.reset();
    EXPECT_FALSE(fs::exists(directory));
    while (waitpid(-1, nullptr, 0) > 0) {
    }
    close(ready[0]);
    close(ready[1]);
}

// A helper killed during a run leaves its run's cgroup: the next cgroup made there (or its
// worker) removes it, and never one whose helper lives.
TEST(RunCgroup, ThoseOfDeadHelpersAreRemovedAndNoOthers) {
    std::optional<RunCgroups> cgroups = RunCgroups::find();
    if (!cgroups)
        GTEST_SKIP() << "no memory cgroup can be made here (it needs root, or a delegated cgroup "
                        "v2 subtree with the memory controller)";
    int made[2];
    ASSERT_EQ(pipe(made), 0);
    const pid_t helper = fork();
    if (helper == 0) {  // makes one and dies with it, as a killed helper does
        RunCgroup abandoned = RunCgroups::find()->create(64u << 20);  // a helper's own
        const std::string path = abandoned.directory().string();
        if (write(made[1], path.data(), path.size()) != static_cast<ssize_t>(path.size())) _exit(1);
        _exit(0);
    }
    ASSERT_EQ(waitpid(helper, nullptr, 0), helper);
    close(made[1]);
    char path[4096];
    const ssize_t size = read(made[0], path, sizeof path);
    close(made[0]);
    ASSERT_GT(size, 0);
    const fs::path abandoned(std::string(path, static_cast<std::size_t>(size)));
    ASSERT_TRUE(fs::exists(abandoned));
    std::optional<RunCgroup> live = cgroups->create(64u << 20);
    EXPECT_FALSE(fs::exists(abandoned));
    removeAbandonedRunCgroups(cgroups->parent());
    EXPECT_TRUE(fs::exists(live->directory()));
}

}  // namespace
}  // namespace bench_mpi::sandbox
