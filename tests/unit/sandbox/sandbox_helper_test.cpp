// The worker's side of the sandbox: the helper process it starts, and what happens when that
// helper stops answering.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>

#include "bench_mpi/config.hpp"
#include "bench_mpi/run.hpp"
#include "bench_mpi/sandbox.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

// A job of one experiment on the project's small 2D maze, with the given planners.
JobSource mazeJob(const test::ScratchDir& dir, const std::string& planners) {
    const auto meshes = test::sourceDir() / "jobs" / "meshes";
    const std::string text =
        "[problem]\nname = maze\nrobot = " + (meshes / "block2d_robot.ply").string() +
        "\nworld = " + (meshes / "maze2d_world.obj").string() +
        "\nstart.x = -15\nstart.y = -15\nstart.theta = 0\n"
        "goal.x = 15\ngoal.y = 15\ngoal.theta = 1.5708\n"
        "[benchmark]\ntime_limit = 0.5\nmem_limit = 500\nrun_count = 1\n"
        "seed = 7\n[planner]\n" +
        planners;
    const auto file = dir.write("maze.cfg", text);
    return JobSource{file.string(), text, {BENCH_MPI_FAULT_PLUGIN}};
}

// Task `id` of the job's only experiment: a run of the planner called `name`, with `seed`.
Task taskOf(const JobSource& source, const std::string& name, std::uint64_t id = 0,
            std::uint32_t seed = 11) {
    const Job job = parseJob(source.text, source.file);
    const auto& planners = job.experiments.at(0).planners;
    for (std::uint32_t i = 0; i < planners.size(); ++i)
        if (planners[i].shortName == name) return Task{id, 0, i, 0, seed};
    throw std::runtime_error("no planner " + name);
}

// Helpers started as subreapers while it lives: only then can a run signal its helper.
class SubreaperHelpers {
  public:
    SubreaperHelpers() { setenv(kNoPidNamespaceVariable, "1", 1); }
    ~SubreaperHelpers() { unsetenv(kNoPidNamespaceVariable); }
    SubreaperHelpers(const SubreaperHelpers&) = delete;
    SubreaperHelpers& operator=(const SubreaperHelpers&) = delete;
};

std::string terminationOf(const RunRecord& record) {
    return terminationNames().at(std::stoi(record.properties.at("termination ENUM")));
}

std::set<pid_t> childrenOfThisProcess() {
    std::set<pid_t> children;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::ifstream list(task.path() / "children");
        pid_t child = 0;
        while (list >> child) children.insert(child);
    }
    return children;
}

// Makes `sandbox` for `source` and returns the helper it started: the one new child of this
// process (0 if there is not exactly one).
pid_t startSandbox(std::optional<Sandbox>& sandbox, const JobSource& source) {
    const std::set<pid_t> before = childrenOfThisProcess();
    sandbox.emplace(BENCH_MPI_EXECUTABLE, source);
    std::set<pid_t> started;
    for (const pid_t child : childrenOfThisProcess())
        if (!before.count(child)) started.insert(child);
    return started.size() == 1 ? *started.begin() : 0;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(SandboxHelper, AHelperThatStallsOnceIsReplacedAndTheRunStartsAgainOnTheNewOne) {
    test::ScratchDir dir;
    const JobSource source = mazeJob(dir, "stopshelperonce =\n");
    const auto marker = dir.path() / "stopped-once";
    setenv("BENCH_MPI_FAULT_MARKER", marker.c_str(), 1);  // the helper inherits it
    const SubreaperHelpers stoppable;
    Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
    unsetenv("BENCH_MPI_FAULT_MARKER");
    const auto start = std::chrono::steady_clock::now();
    const RunRecord record = sandbox.run(taskOf(source, "stopshelperonce"), 2.0);
    const double seconds = secondsSince(start);
    ASSERT_TRUE(std::filesystem::exists(marker)) << "the first attempt did not stop its helper";
    EXPECT_GE(seconds, 2.0 + 0.5);  // the stalled attempt, then a run of time_limit 0.5 s
    EXPECT_EQ(record.taskId, 0u);
    EXPECT_EQ(terminationOf(record), "completed");
    EXPECT_EQ(record.properties.at("status ENUM"), "4");  // the planner's own timeout
    EXPECT_EQ(record.properties.at("run seed INTEGER"), "11");
    EXPECT_EQ(
        record.consoleTail.rfind("bench_mpi: the sandbox helper did not answer within 2 s", 0), 0u)
        << record.consoleTail;
    EXPECT_NE(record.consoleTail.find("started again"), std::string::npos) << record.consoleTail;
}

TEST(SandboxHelper, ARunWhoseHelperStallsTwiceIsAHardTimeoutThatSaysWhy) {
    test::ScratchDir dir;
    const JobSource source = mazeJob(dir, "stopshelper =\nrrtconnect =\n");
    const SubreaperHelpers stoppable;
    Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
    const auto start = std::chrono::steady_clock::now();
    const RunRecord wedged = sandbox.run(taskOf(source, "stopshelper"), 2.0);
    const double seconds = secondsSince(start);
    EXPECT_GE(seconds, 4.0);
    EXPECT_EQ(wedged.taskId, 0u);
    EXPECT_EQ(terminationOf(wedged), "hard timeout");
    EXPECT_EQ(wedged.properties.at("status ENUM"), "4");
    EXPECT_EQ(wedged.properties.at("solved BOOLEAN"), "0");
    EXPECT_EQ(wedged.properties.at("run seed INTEGER"), "11");
    EXPECT_NE(wedged.consoleTail.find("did not answer within 2 s"), std::string::npos)
        << wedged.consoleTail;
    EXPECT_NE(wedged.consoleTail.find("twice"), std::string::npos) << wedged.consoleTail;
    // The new helper runs the next task as any helper would.
    const RunRecord next = sandbox.run(taskOf(source, "rrtconnect", 1, 12), 30.0);
    EXPECT_EQ(terminationOf(next), "completed");
    EXPECT_EQ(next.properties.at("solved BOOLEAN"), "1");
}

TEST(SandboxHelper, AsRootItsHelpersArePid1OfAPidNamespace) {
    if (getuid() != 0) GTEST_SKIP() << "PID namespaces need root (or a user namespace) here";
    EXPECT_EQ(sandboxIsolation().processes, ProcessIsolation::PidNamespace);
    test::ScratchDir dir;
    std::optional<Sandbox> sandbox;
    const pid_t helper = startSandbox(sandbox, mazeJob(dir, "sleepy =\n"));
    ASSERT_NE(helper, 0);
    // Its pids, outermost namespace first: its own namespace's last, where it is 1.
    std::ifstream status("/proc/" + std::to_string(helper) + "/status");
    std::string line;
    while (std::getline(status, line) && line.rfind("NSpid:", 0) != 0) {
    }
    std::istringstream pids(line.substr(6));
    std::vector<pid_t> nested{std::istream_iterator<pid_t>(pids), {}};
    EXPECT_EQ(nested, (std::vector<pid_t>{helper, 1})) << line;
    const SubreaperHelpers subreapers;
    EXPECT_EQ(sandboxIsolation().processes, ProcessIsolation::Subreaper);
}

// bench_nodes.isolation: the names of bench_mpi before memory cgroups stay what they were.
TEST(SandboxHelper, IsolationNamesSayHowProcessesAndMemoryAreKeptApart) {
    EXPECT_EQ(isolationName({ProcessIsolation::PidNamespace, MemoryCap::Watchdog}),
              "pid namespace");
    EXPECT_EQ(isolationName({ProcessIsolation::Subreaper, MemoryCap::Watchdog}), "subreaper");
    EXPECT_EQ(isolationName({ProcessIsolation::PidNamespace, MemoryCap::CgroupV1}),
              "pid namespace, cgroup v1 memory");
    EXPECT_EQ(isolationName({ProcessIsolation::Subreaper, MemoryCap::CgroupV2}),
              "subreaper, cgroup v2 memory");
    setenv(kNoCgroupVariable, "1", 1);
    EXPECT_EQ(sandboxIsolation().memory, MemoryCap::Watchdog);
    unsetenv(kNoCgroupVariable);
}

// In its helper's PID namespace a run can signal neither its helper (the namespace's init)
// nor anything outside: it runs on as if it had not tried.
TEST(SandboxHelper, InAPidNamespaceARunCannotKillItsHelper) {
    test::ScratchDir dir;
    const JobSource source = mazeJob(dir, "killshelper =\nrrtconnect =\n");
    if (sandboxIsolation().processes != ProcessIsolation::PidNamespace)
        GTEST_SKIP() << "no PID namespace on this node";
    Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
    const RunRecord record = sandbox.run(taskOf(source, "killshelper"), 30.0);
    EXPECT_EQ(terminationOf(record), "completed") << record.consoleTail;
    EXPECT_EQ(record.properties.at("status ENUM"), "4");
    EXPECT_EQ(record.consoleTail, "");  // not started again
}

// As a subreaper its helper can be killed by a run: it is replaced, the run starts again,
// and a run that kills the new helper too is a sandbox failure that says what happened.
// The processes of this one's children called `name` (their comm).
std::vector<pid_t> childrenCalled(const std::string& name) {
    std::vector<pid_t> called;
    for (const pid_t child : childrenOfThisProcess()) {
        std::ifstream comm("/proc/" + std::to_string(child) + "/comm");
        std::string line;
        if (std::getline(comm, line) && line == name) called.push_back(child);
    }
    return called;
}

TEST(SandboxHelper, AHelperKilledTwiceIsASandboxFailureAndTheWorkerGoesOn) {
    test::ScratchDir dir;
    const JobSource source = mazeJob(dir, "killshelper =\nrrtconnect =\n");
    const SubreaperHelpers killable;
    {
        Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
        const RunRecord record = sandbox.run(taskOf(source, "killshelper"), 30.0);
        EXPECT_EQ(record.taskId, 0u);
        EXPECT_EQ(terminationOf(record), "sandbox failure");
        EXPECT_EQ(record.properties.at("status ENUM"), "7");
        EXPECT_EQ(record.properties.at("solved BOOLEAN"), "0");
        EXPECT_EQ(record.properties.at("run seed INTEGER"), "11");
        const std::string ended =
            "the sandbox helper ended before it answered; it was killed by signal 9";
        EXPECT_NE(record.consoleTail.find("First: " + ended), std::string::npos)
            << record.consoleTail;
        EXPECT_NE(record.consoleTail.find("Then: " + ended), std::string::npos)
            << record.consoleTail;
        const RunRecord next = sandbox.run(taskOf(source, "rrtconnect", 1, 12), 30.0);
        EXPECT_EQ(terminationOf(next), "completed");
        EXPECT_EQ(next.properties.at("solved BOOLEAN"), "1");
    }
    // The daemons its runs started outlived their helpers, came to this process (the
    // worker's) and were ended with the sandbox.
    EXPECT_EQ(childrenCalled("fault_daemon"), std::vector<pid_t>{});
}

// Not even as root can a run open its helper's pipe to the worker through /proc: the helper
// is not dumpable, and the run has no CAP_SYS_PTRACE.
TEST(SandboxHelper, ARunCannotReachItsHelpersPipeToTheWorker) {
    test::ScratchDir dir;
    const JobSource source = mazeJob(dir, "forgeshelperanswer =\n");
    for (const bool inNamespace : {true, false}) {
        std::optional<SubreaperHelpers> subreapers;
        if (!inNamespace) subreapers.emplace();
        Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
        const RunRecord record = sandbox.run(Task{0, 0, 0, 0, 11}, 30.0);
        const char* isolation = inNamespace ? "pid namespace" : "subreaper";
        EXPECT_EQ(terminationOf(record), "completed") << isolation << ": " << record.consoleTail;
        EXPECT_EQ(record.consoleTail, "") << isolation;
    }
}

// A helper that cannot fork (its pids cgroup allows it no more processes) says so; its worker
// replaces it and runs the task again on the new one.
TEST(SandboxHelper, AHelperThatCannotForkIsReplacedAndTheRunStartsAgain) {
    const std::filesystem::path cgroup =
        "/sys/fs/cgroup/pids/bench_mpi_sandbox_test_" + std::to_string(getpid());
    std::error_code error;
    if (getuid() != 0 || !std::filesystem::create_directory(cgroup, error))
        GTEST_SKIP() << "needs root and the cgroup v1 pids controller";
    test::ScratchDir dir;
    std::optional<Sandbox> sandbox;
    const pid_t helper = startSandbox(sandbox, mazeJob(dir, "sleepy =\n"));
    ASSERT_NE(helper, 0) << "not one helper started";
    std::ofstream(cgroup / "pids.max") << "1\n";
    std::ofstream(cgroup / "cgroup.procs") << helper << "\n";
    const RunRecord record = sandbox->run(Task{0, 0, 0, 0, 11}, 30.0);
    EXPECT_EQ(terminationOf(record), "completed") << record.consoleTail;
    EXPECT_EQ(record.properties.at("status ENUM"), "4");
    EXPECT_EQ(record.consoleTail.rfind("bench_mpi: the sandbox helper could not run it (fork: "
                                       "Resource temporarily unavailable); it exited with status "
                                       "1; it was killed with this run and replaced, and the run "
                                       "was started again\n",
                                       0),
              0u)
        << record.consoleTail;
    // The first helper was reaped when it failed: its cgroup is empty.
    EXPECT_TRUE(std::filesystem::remove(cgroup, error)) << error.message();
}

// A helper that died between two tasks: giving it the next one is an error (EPIPE), not the
// worker's death by SIGPIPE, and the task runs on a new helper.
TEST(SandboxHelper, AHelperThatDiedBeforeItsTaskIsReplacedWithoutSigpipe) {
    test::ScratchDir dir;
    std::optional<Sandbox> sandbox;
    const pid_t helper = startSandbox(sandbox, mazeJob(dir, "sleepy =\n"));
    ASSERT_NE(helper, 0) << "not one helper started";
    ASSERT_EQ(kill(helper, SIGKILL), 0);
    // Dead (a zombie, whose pipes are closed), not yet reaped: the sandbox reaps it.
    siginfo_t info{};
    ASSERT_EQ(waitid(P_PID, helper, &info, WEXITED | WNOWAIT), 0);
    const RunRecord record = sandbox->run(Task{0, 0, 0, 0, 11}, 30.0);
    EXPECT_EQ(terminationOf(record), "completed") << record.consoleTail;
    EXPECT_EQ(record.consoleTail.rfind("bench_mpi: the sandbox helper could not be given the task "
                                       "(write to pipe: Broken pipe); it was killed by signal 9; "
                                       "it was killed with this run and replaced, and the run was "
                                       "started again\n",
                                       0),
              0u)
        << record.consoleTail;
}

// The master bounds a job's sweeps (unless --allow-large-sweep); the helper and the in-process
// runner parse the job it accepted without the bound, or a confirmed large sweep would fail on
// every worker.
TEST(SandboxHelper, RunsAJobPastTheSweepBoundThatTheMasterAccepted) {
    test::ScratchDir dir;
    const JobSource source =
        mazeJob(dir, "rrt =\nrrt.range = sweep(1 .. 10000 step 1)\nrrtconnect =\n");
    EXPECT_THROW(parseJob(source.text, source.file, ParseOptions{kDefaultMaxPlannerInstances}),
                 JobError);
    Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
    const RunRecord record = sandbox.run(taskOf(source, "rrtconnect"), 30.0);
    EXPECT_EQ(terminationOf(record), "completed") << record.consoleTail;
    EXPECT_NO_THROW(InProcessRuns{source});
}

}  // namespace
}  // namespace bench_mpi
