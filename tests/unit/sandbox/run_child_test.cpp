#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <thread>

#include <ompl/base/Planner.h>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/sandbox.hpp"
#include "easy_problems.hpp"
#include "process_tree.hpp"
#include "run_child.hpp"

namespace bench_mpi {
namespace {

#ifdef BENCH_MPI_SANITIZED_BUILD
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif

// Counts iterations as a progress property and never looks at its termination condition.
class ProgressThenHang : public ompl::base::Planner {
  public:
    explicit ProgressThenHang(const ompl::base::SpaceInformationPtr& si)
        : Planner(si, "ProgressThenHang") {
        addPlannerProgressProperty("iterations INTEGER",
                                   [this] { return std::to_string(iterations_.load()); });
    }
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition&) override {
        while (true) ++iterations_;
    }

  private:
    std::atomic<long> iterations_{0};
};

PlannerRegistry faultRegistry() {
    PlannerRegistry registry = PlannerRegistry::builtin();
    loadPlugin(registry, BENCH_MPI_FAULT_PLUGIN);
    registry.add({"progressthenhang", "test::ProgressThenHang",
                  [](const ompl::base::SpaceInformationPtr& si) {
                      return std::make_shared<ProgressThenHang>(si);
                  }});
    return registry;
}

// While it lives, IsolatedRuns made meanwhile cap memory with the watchdog alone.
struct WatchdogOnly {
    explicit WatchdogOnly(bool on) : on_(on) {
        if (on_) setenv(kNoCgroupVariable, "1", 1);
    }
    ~WatchdogOnly() {
        if (on_) unsetenv(kNoCgroupVariable);
    }
    WatchdogOnly(const WatchdogOnly&) = delete;
    WatchdogOnly& operator=(const WatchdogOnly&) = delete;

  private:
    bool on_;
};

// One run of `planner` on the easy problem, in a child, with short limits; each run in a
// memory cgroup of its own where this process can make one.
class RunInChild : public ::testing::Test {
  protected:
    explicit RunInChild(bool watchdogOnly = false) : watchdogOnly_(watchdogOnly) {}

    RunRecord run(const std::string& planner, double timeLimit = 0.3, double grace = 0.2,
                  double memLimit = 300) {
        job_.experiments = {test::easySE2Experiment(dir_, planner)};
        BenchmarkSpec& benchmark = job_.experiments[0].benchmark;
        benchmark.timeLimit = timeLimit;
        benchmark.grace = grace;
        benchmark.memLimit = memLimit;
        TaskRunner runner(job_, registry_);
        return runs_.run(runner, Task{5, 0, 0, 0, 77});
    }

    static std::string termination(const RunRecord& run) {
        return terminationNames().at(std::stoi(run.properties.at("termination ENUM")));
    }

    // Once the next run has started (or the runs have ended), nothing of a run is left: not
    // below this process (a child subreaper, to which whatever left its parent came), and
    // not a zombie.
    void expectNoChildLeft() {
        runs_.finish();
        const auto tasks = "/proc/" + std::to_string(getpid()) + "/task";
        for (const auto& task : std::filesystem::directory_iterator(tasks)) {
            std::ifstream children(task.path() / "children");
            std::string line;
            std::getline(children, line);
            EXPECT_EQ(line, "") << "a process of the run is still alive";
        }
    }

    // Where this process's runs get memory cgroups (as IsolatedRuns finds them); nullptr:
    // the watchdog alone caps memory.
    const sandbox::RunCgroups* cgroups() const {
        static const std::optional<sandbox::RunCgroups> found = sandbox::RunCgroups::find();
        return !sandbox::cgroupsDisabled() && found ? &*found : nullptr;
    }

    // The runs' cgroups that exist: none once a run has been finished.
    std::vector<std::filesystem::path> runCgroupsLeft() const {
        std::vector<std::filesystem::path> left;
        for (const auto& entry : std::filesystem::directory_iterator(cgroups()->parent()))
            if (entry.path().filename().string().rfind("bench_mpi-run-", 0) == 0)
                left.push_back(entry.path());
        return left;
    }

    test::ScratchDir dir_;
    Job job_;
    PlannerRegistry registry_ = faultRegistry();
    WatchdogOnly watchdogOnly_;
    sandbox::IsolatedRuns runs_;
};

// The same with the watchdog alone (as where no cgroup can be made).
class RunInChildWatchdog : public RunInChild {
  protected:
    RunInChildWatchdog() : RunInChild(true) {}
};

#define SKIP_WITHOUT_CGROUP()                                                                 \
    if (!cgroups())                                                                           \
    GTEST_SKIP() << "no memory cgroup: BENCH_MPI_NO_CGROUP is set, or none can be made here " \
                    "(it needs root, or a delegated cgroup v2 subtree with the memory "       \
                    "controller)"

TEST_F(RunInChild, ANormalPlannerCompletesWithTheSameResultAsInProcess) {
    const RunRecord child = run("rrtconnect", 5);
    EXPECT_EQ(termination(child), "completed");
    EXPECT_EQ(child.properties.at("status ENUM"), "6");
    EXPECT_EQ(child.properties.at("task id INTEGER"), "5");
    EXPECT_EQ(child.properties.at("run seed INTEGER"), "77");
    // Its peak: in a cgroup what it added (a few hundred KB here), else its whole resident
    // set, the problem it shares with this process included.
    EXPECT_GT(std::stod(child.properties.at("memory REAL")), cgroups() ? 0.0 : 1.0);
    EXPECT_EQ(child.properties.count("cpu time REAL"), 1u);
    EXPECT_TRUE(child.consoleTail.empty());
    TaskRunner runner(job_, registry_);
    const RunRecord here = runner.run(Task{5, 0, 0, 0, 77});
    for (const char* property :
         {"graph states INTEGER", "solution length REAL", "simplified solution length REAL"})
        EXPECT_EQ(child.properties.at(property), here.properties.at(property)) << property;
    expectNoChildLeft();
}

TEST_F(RunInChild, ASegfaultIsACrashBySignal11) {
    const RunRecord record = run("segfault");
    EXPECT_EQ(record.properties.at("status ENUM"), "7");
    ASSERT_EQ(termination(record), "signal") << "the run printed:\n" << record.consoleTail;
    EXPECT_EQ(record.properties.at("termination signal INTEGER"), "11");
    EXPECT_EQ(record.properties.at("solved BOOLEAN"), "0");
    expectNoChildLeft();
}

TEST_F(RunInChild, AbortAndTerminateAreCrashesBySignal6) {
    for (const char* planner : {"abort", "terminate"}) {
        const RunRecord record = run(planner);
        EXPECT_EQ(record.properties.at("status ENUM"), "7") << planner;
        ASSERT_EQ(termination(record), "signal") << planner << ", the run printed:\n"
                                                 << record.consoleTail;
        EXPECT_EQ(record.properties.at("termination signal INTEGER"), "6") << planner;
    }
    // What the run printed is kept: the C++ runtime's last words.
    EXPECT_NE(run("terminate").consoleTail.find("terminate called"), std::string::npos);
    expectNoChildLeft();
}

TEST_F(RunInChild, AnExceptionIsACrashWithItsReason) {
    const RunRecord record = run("throws");
    EXPECT_EQ(record.properties.at("status ENUM"), "7");
    EXPECT_EQ(termination(record), "exception");
    // The run measured the rest: OMPL's properties are all there.
    EXPECT_EQ(record.properties.count("graph states INTEGER"), 1u);
}

// `throw 42;` is the planner's act like any other throw, not the sandbox's failure.
TEST_F(RunInChild, AThrowOfWhatIsNoStdExceptionIsACrashByException) {
    const RunRecord record = run("throwsint");
    EXPECT_EQ(record.properties.at("status ENUM"), "7");
    EXPECT_EQ(termination(record), "exception");
    EXPECT_NE(record.consoleTail.find("not a std::exception"), std::string::npos)
        << record.consoleTail;
    EXPECT_EQ(record.properties.count("graph states INTEGER"), 1u);
}

// No value a planner returns may crash bench_mpi's own checking and measuring of it: an exact
// path of states no space holds (NaN, infinite, far outside the bounds), or of no or one
// state, is a completed run whose solution is not correct. Its path is saved when asked for
// only if it can be interpolated.
TEST_F(RunInChild, AnExactPathOfStatesNoSpaceHoldsIsCompletedAndNotCorrect) {
    for (const char* planner :
         {"nanpath", "infpath", "minusinfpath", "hugepath", "emptypath", "onestatepath"}) {
        job_.experiments = {test::easySE2Experiment(dir_, planner)};
        job_.experiments[0].benchmark.savePaths = SavePaths::All;
        TaskRunner runner(job_, registry_);
        const RunRecord record = runs_.run(runner, Task{2, 0, 0, 0, 9});
        ASSERT_EQ(termination(record), "completed") << planner << ":\n" << record.consoleTail;
        EXPECT_EQ(record.properties.at("status ENUM"), "6") << planner;
        EXPECT_EQ(record.properties.at("solved BOOLEAN"), "1") << planner;
        EXPECT_EQ(record.properties.at("correct solution BOOLEAN"), "0") << planner;
        EXPECT_EQ(record.properties.at("correct solution strict BOOLEAN"), "0") << planner;
        EXPECT_EQ(record.properties.count("simplified solution length REAL"), 0u) << planner;
        EXPECT_EQ(record.pathText, "") << planner;
    }
    expectNoChildLeft();
}

TEST_F(RunInChild, ExitingBeforeAResultIsAnExitWithoutResult) {
    for (const char* planner : {"exit0", "exit3"}) {
        const RunRecord record = run(planner);
        EXPECT_EQ(record.properties.at("status ENUM"), "7") << planner;
        EXPECT_EQ(termination(record), "exit without result") << planner;
    }
}

TEST_F(RunInChild, APlannerThatNeverStopsIsKilledAtTheLimitPlusGrace) {
    if (kSanitizedBuild) GTEST_SKIP() << "timings under the sanitizers are not a normal build's";
    for (const char* planner : {"spin", "spinblocksigterm"}) {
        const RunRecord record = run(planner, 0.3, 0.2);
        EXPECT_EQ(record.properties.at("status ENUM"), "4") << planner;
        EXPECT_EQ(termination(record), "hard timeout") << planner;
        // The run's time, from its fork to its reaping, cannot end before the limit plus grace;
        // how late it ends depends on the machine's load (tests/perf/hard_timeout_overshoot.sh
        // prints it). Its CPU time comes from the kernel, though the child never reported it.
        const double runSeconds = std::stod(record.properties.at("time REAL"));
        EXPECT_GE(runSeconds, 0.5) << planner;
        EXPECT_GT(std::stod(record.properties.at("cpu time REAL")), 0) << planner;
    }
    expectNoChildLeft();
}

TEST_F(RunInChildWatchdog, AMemoryBombIsStoppedNearItsCap) {
    if (kSanitizedBuild) GTEST_SKIP() << "AddressSanitizer's shadow memory counts as the run's";
    ASSERT_EQ(cgroups(), nullptr);
    const double capMb = 400;
    // The peak of a run that adds almost nothing: what it inherited, plus the few MB of code
    // and data any run faults in, which count against the cap too.
    const double idle = std::stod(run("sleepy", 0.05).properties.at("memory REAL"));
    const RunRecord record = run("membomb", 30, 1, capMb);
    EXPECT_EQ(record.properties.at("status ENUM"), "7");
    EXPECT_EQ(termination(record), "memory limit");
    // It added at most 5% more than its cap (the bomb adds 10 MB at a time), and was not
    // stopped short of it by more than an idle run's own few MB.
    const double added = std::stod(record.properties.at("memory REAL")) - idle;
    EXPECT_LT(added, capMb * 1.05);
    EXPECT_GT(added, capMb - 10);
    expectNoChildLeft();
}

// The kernel keeps the cap: the peak is the cgroup's, never above it, whatever the load.
TEST_F(RunInChild, InACgroupAMemoryBombIsKilledAtItsCap) {
    if (kSanitizedBuild) GTEST_SKIP() << "AddressSanitizer's shadow memory counts as the run's";
    SKIP_WITHOUT_CGROUP();
    const double capMb = 200;
    const RunRecord record = run("membomb", 30, 1, capMb);
    EXPECT_EQ(record.properties.at("status ENUM"), "7");
    EXPECT_EQ(termination(record), "memory limit");
    const double peak = std::stod(record.properties.at("memory REAL"));
    EXPECT_LE(peak, capMb);
    EXPECT_GT(peak, capMb - 10);  // the bomb adds 10 MB at a time
    expectNoChildLeft();
    EXPECT_EQ(runCgroupsLeft(), std::vector<std::filesystem::path>{});
}

// A chain of daemons, the last holding 400 MB (above the 100 MB cap), each in a session of its
// own: they are in the run's cgroup all the same, the kernel kills at the cap, and when the run
// is over no process of it is left in the cgroup, which is removed.
TEST_F(RunInChild, InACgroupDaemonsHoldingMemoryAreCountedAndEndWithTheRun) {
    SKIP_WITHOUT_CGROUP();
    const RunRecord bomb = run("escapingbomb", 30, 1, 100);
    EXPECT_EQ(bomb.properties.at("status ENUM"), "7");
    EXPECT_EQ(termination(bomb), "memory limit");
    EXPECT_LE(std::stod(bomb.properties.at("memory REAL")), 100);
    expectNoChildLeft();
    EXPECT_EQ(runCgroupsLeft(), std::vector<std::filesystem::path>{});
    // A run that completes, its daemons still running: they are in its cgroup until the run is
    // finished, at the next run's start, or at once where its process was reaped with its
    // record (which comes first depends on how fast the process exits).
    const RunRecord daemons = run("daemons");
    EXPECT_EQ(termination(daemons), "completed");
    EXPECT_LE(runCgroupsLeft().size(), 1u);
    runs_.finish();
    EXPECT_EQ(runCgroupsLeft(), std::vector<std::filesystem::path>{});
    expectNoChildLeft();
}

// Batch mode: the runs of one planner instance, one after another in one process.
class RunInBatch : public RunInChild {
  protected:
    RunRecord runNext(std::uint32_t seed) {
        TaskRunner runner(job_, registry_);
        return runs_.run(runner, Task{seed, 0, 0, seed, seed});
    }
    void startBatch(const std::string& planner) {
        job_.experiments = {test::easySE2Experiment(dir_, planner)};
        job_.experiments[0].benchmark.batch = true;
        job_.experiments[0].benchmark.memLimit = 400;
    }
    static std::string processOf(const RunRecord& record) {
        return record.properties.at("process id INTEGER");
    }
};

// Each run has a fresh planner and its own seed, and gives what the same seed gives in this
// process; all of them run in one process.
TEST_F(RunInBatch, RunsOfAPlannerInstanceShareOneProcessEachWithItsOwnSeed) {
    startBatch("reportspid");
    std::set<std::string> processes;
    for (const std::uint32_t seed : {3u, 4u, 5u}) {
        const RunRecord batched = runNext(seed);
        ASSERT_EQ(termination(batched), "completed") << batched.consoleTail;
        EXPECT_EQ(batched.properties.at("run seed INTEGER"), std::to_string(seed));
        EXPECT_EQ(batched.properties.count("cpu time REAL"), 1u);
        processes.insert(processOf(batched));
        TaskRunner here(job_, registry_);
        const RunRecord alone = here.run(Task{seed, 0, 0, seed, seed});
        EXPECT_EQ(batched.properties.at("graph states INTEGER"),
                  alone.properties.at("graph states INTEGER"));
    }
    EXPECT_EQ(processes.size(), 1u);
    expectNoChildLeft();
}

// A crash costs its run one truthful row; a fresh process takes the next run.
TEST_F(RunInBatch, ACrashCostsOneRowAndAFreshProcessGoesOnWithTheBatch) {
    startBatch("crashessecond");  // every second run in a process crashes
    const RunRecord first = runNext(1);
    ASSERT_EQ(termination(first), "completed") << first.consoleTail;
    const RunRecord crashed = runNext(2);
    EXPECT_EQ(termination(crashed), "signal");
    EXPECT_EQ(crashed.properties.at("termination signal INTEGER"), "11");
    EXPECT_EQ(crashed.properties.at("status ENUM"), "7");
    EXPECT_EQ(crashed.properties.at("run seed INTEGER"), "2");
    const RunRecord next = runNext(3);
    ASSERT_EQ(termination(next), "completed") << next.consoleTail;
    EXPECT_NE(processOf(next), processOf(first));
    expectNoChildLeft();
}

// The peak is each run's own: the first run touched 150 MB and gave them back, the second did
// not.
TEST_F(RunInBatch, EachRunHasItsOwnMemoryPeak) {
    if (kSanitizedBuild) GTEST_SKIP() << "AddressSanitizer's shadow memory counts as the run's";
    startBatch("touchesonce");
    const RunRecord first = runNext(1);
    ASSERT_EQ(termination(first), "completed") << first.consoleTail;
    const RunRecord second = runNext(2);
    ASSERT_EQ(termination(second), "completed") << second.consoleTail;
    EXPECT_EQ(processOf(first), processOf(second));
    const double firstPeak = std::stod(first.properties.at("memory REAL"));
    const double secondPeak = std::stod(second.properties.at("memory REAL"));
    EXPECT_GE(firstPeak, 150);
    EXPECT_LT(secondPeak, firstPeak - 100) << "first " << firstPeak << " MB";
    expectNoChildLeft();
}

TEST_F(RunInChild, ThreadsAndChildProcessesEndWithTheRun) {
    for (const char* planner : {"threads", "children"}) {
        const RunRecord record = run(planner);
        EXPECT_EQ(termination(record), "completed") << planner;
        EXPECT_EQ(record.properties.at("status ENUM"), "4") << planner;
        expectNoChildLeft();
    }
}

TEST_F(RunInChild, FloodingOutputNeitherBlocksNorCorruptsTheResult) {
    const RunRecord record = run("flood");
    EXPECT_EQ(termination(record), "completed");
    EXPECT_EQ(record.properties.at("status ENUM"), "4");
    EXPECT_EQ(record.properties.at("task id INTEGER"), "5");
}

TEST_F(RunInChild, ProgressSamplesTakenBeforeAKillAreKept) {
    job_.experiments = {test::easySE2Experiment(dir_, "progressthenhang")};
    job_.experiments[0].benchmark.progressInterval = 0.05;
    // Time enough for the first samples on a loaded machine; how many come is the machine's.
    job_.experiments[0].benchmark.timeLimit = 0.3;
    job_.experiments[0].benchmark.grace = 1.7;
    TaskRunner runner(job_, registry_);
    const RunRecord record = runs_.run(runner, Task{1, 0, 0, 0, 3});
    EXPECT_EQ(termination(record), "hard timeout");
    EXPECT_EQ(record.progressNames, (std::vector<std::string>{"iterations INTEGER", "time REAL"}));
    // Every sample the run took before its kill, in order, each within its 2 s.
    ASSERT_GE(record.progress.size(), 1u);
    double last = 0;
    for (const auto& sample : record.progress) {
        const double time = std::stod(sample.at(1));
        EXPECT_GT(time, last);
        EXPECT_LT(time, 2.0);
        last = time;
    }
}

// Once solve() has returned, the run has measurement_limit for the rest, whatever time_limit
// and grace are: a run that simplifies and measures for longer than grace is not a timeout.
TEST_F(RunInChild, MeasuringAfterSolveHasItsOwnLimit) {
    const RunRecord record = run("slowdata", 0.3, 0.2);  // its planner data takes 2 s
    ASSERT_EQ(termination(record), "completed") << record.consoleTail;
    EXPECT_EQ(record.properties.at("status ENUM"), "6");
    EXPECT_EQ(record.properties.count("graph states INTEGER"), 1u);
}

TEST_F(RunInChild, AnOverrunWhileMeasuringIsAMeasurementTimeoutThatKeepsWhatWasMeasured) {
    job_.experiments = {test::easySE2Experiment(dir_, "hangdata")};
    job_.experiments[0].benchmark.timeLimit = 5;
    job_.experiments[0].benchmark.measurementLimit = 0.5;
    TaskRunner runner(job_, registry_);
    const RunRecord record = runs_.run(runner, Task{1, 0, 0, 0, 3});
    EXPECT_EQ(termination(record), "measurement timeout");
    // The planner's own status and every property measured before the overrun.
    EXPECT_EQ(record.properties.at("status ENUM"), "6");
    EXPECT_EQ(record.properties.at("solved BOOLEAN"), "1");
    EXPECT_EQ(record.properties.at("correct solution BOOLEAN"), "1");
    EXPECT_EQ(record.properties.count("simplified solution length REAL"), 1u);
    EXPECT_LT(std::stod(record.properties.at("time REAL")), 5.0);  // solve()'s time, kept
    EXPECT_EQ(record.properties.count("graph states INTEGER"), 0u);
    expectNoChildLeft();
}

TEST_F(RunInChild, ACrashWhileMeasuringKeepsWhatWasMeasuredBefore) {
    const RunRecord record = run("crashdata", 5);
    ASSERT_EQ(termination(record), "signal") << record.consoleTail;
    EXPECT_EQ(record.properties.at("termination signal INTEGER"), "11");
    EXPECT_EQ(record.properties.at("status ENUM"), "6");
    EXPECT_EQ(record.properties.at("solved BOOLEAN"), "1");
    EXPECT_EQ(record.properties.at("correct solution BOOLEAN"), "1");
    EXPECT_EQ(record.properties.count("simplified correct solution BOOLEAN"), 1u);
    expectNoChildLeft();
}

TEST_F(RunInChild, APlannersPropertiesNeverReplaceMeasuredOnes) {
    const RunRecord record = run("clashingdata", 5);
    ASSERT_EQ(termination(record), "completed") << record.consoleTail;
    const PropertyMap& properties = record.properties;
    EXPECT_EQ(properties.at("status ENUM"), "6");
    EXPECT_NE(properties.at("time REAL"), "0.001");
    EXPECT_EQ(properties.at("planner time REAL"), "0.001");
    EXPECT_EQ(properties.at("planner status ENUM"), "6");
    EXPECT_EQ(properties.at("planner Memory INTEGER"), "1");
    EXPECT_EQ(properties.at("planner termination ENUM"), "");  // not a number: NULL
    EXPECT_EQ(properties.at("best cost REAL"), "");
    EXPECT_EQ(properties.at("iterations INTEGER"), "42");
    EXPECT_NE(record.consoleTail.find("'best cost REAL' = 'cheap' is not of type REAL"),
              std::string::npos)
        << record.consoleTail;
    EXPECT_NE(record.consoleTail.find("'time REAL' is stored as 'planner time REAL'"),
              std::string::npos)
        << record.consoleTail;
}

// A run's process holds its result pipe, its output pipe and /dev/null, and nothing else:
// whatever it writes to any descriptor reaches only those, and bytes on the result pipe that
// are no frame of its own cost that run alone.
TEST_F(RunInChild, ForgedFramesOnEveryDescriptorAreAMalformedResult) {
    const RunRecord record = run("forgeframes");
    EXPECT_EQ(record.properties.at("status ENUM"), "7");
    EXPECT_EQ(termination(record), "malformed result");
    EXPECT_EQ(record.properties.at("task id INTEGER"), "5");
    EXPECT_EQ(record.taskId, 5u);
    EXPECT_EQ(record.properties.at("solved BOOLEAN"), "0");
    // The first frame on its result pipe announced 8 EB: refused on its header.
    EXPECT_NE(record.consoleTail.find("bench_mpi: the run's process sent a malformed result (a "
                                      "frame of 9223372036854775808 bytes, over the limit of"),
              std::string::npos)
        << record.consoleTail;
    // The same run again, behaving: the helper goes on as before.
    EXPECT_EQ(termination(run("sleepy")), "completed");
    expectNoChildLeft();
}

TEST_F(RunInChild, ARunThatClosesEveryDescriptorExitsWithoutResult) {
    const RunRecord record = run("closefds");
    EXPECT_EQ(record.properties.at("status ENUM"), "7");
    EXPECT_EQ(termination(record), "exit without result");
    expectNoChildLeft();
}

// A grandchild in a session of its own, orphaned, still counts against the run's cap.
TEST_F(RunInChildWatchdog, MemoryOfADaemonizedGrandchildCountsAgainstTheRunsCap) {
    const RunRecord record = run("escapingbomb", 30, 1, 100);
    EXPECT_EQ(record.properties.at("status ENUM"), "7");
    EXPECT_EQ(termination(record), "memory limit");
    expectNoChildLeft();
}

TEST_F(RunInChild, AChainOfDaemonsEndsWithTheRun) {
    const RunRecord record = run("daemons");
    EXPECT_EQ(termination(record), "completed");
    EXPECT_EQ(record.properties.at("status ENUM"), "4");
    expectNoChildLeft();
}

// Out of its process group, it is still killed at its limit, by the helper (not as a helper
// that stopped answering).
TEST_F(RunInChild, ARunThatLeavesItsProcessGroupIsStillKilledAtItsLimit) {
    const RunRecord record = run("leavesgroup", 0.3, 0.2);
    EXPECT_EQ(record.properties.at("status ENUM"), "4");
    EXPECT_EQ(termination(record), "hard timeout");
    EXPECT_GE(std::stod(record.properties.at("time REAL")), 0.5);
    expectNoChildLeft();
}

// Under a cgroup where there is one, and under the watchdog alone.
void expectUntouchedReservationCompletes(const RunRecord& record) {
    EXPECT_EQ(terminationNames().at(std::stoi(record.properties.at("termination ENUM"))),
              "completed")
        << record.consoleTail;
    EXPECT_EQ(record.properties.at("status ENUM"), "4");  // 3 (abort): malloc itself failed
    EXPECT_LT(std::stod(record.properties.at("memory REAL")), 1024);
}

TEST_F(RunInChild, MemoryReservedButNeverTouchedIsNotRefused) {
    if (kSanitizedBuild) GTEST_SKIP() << "AddressSanitizer's allocator writes shadow memory for it";
    expectUntouchedReservationCompletes(run("untouched", 0.3, 0.2, 100));
    expectNoChildLeft();
}

TEST_F(RunInChildWatchdog, MemoryReservedButNeverTouchedIsNotRefused) {
    if (kSanitizedBuild) GTEST_SKIP() << "AddressSanitizer's allocator writes shadow memory for it";
    expectUntouchedReservationCompletes(run("untouched", 0.3, 0.2, 100));
    expectNoChildLeft();
}

// A process that keeps the run's pipes open and never ends does not hold the run up: it
// completes, and the process is ended with it.
TEST_F(RunInChild, AProcessHoldingTheRunsPipesDoesNotHoldTheRunUp) {
    const RunRecord record = run("holdspipes");
    EXPECT_EQ(termination(record), "completed");
    EXPECT_EQ(record.properties.at("status ENUM"), "4");
    expectNoChildLeft();
}

}  // namespace
}  // namespace bench_mpi
