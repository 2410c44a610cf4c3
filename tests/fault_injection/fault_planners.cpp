// Planners that misbehave, one way each, for testing that a run's sandbox contains whatever a
// planner does. Each solve() does exactly the one thing its comment says. Most of them kill,
// hang or flood the process that runs them: never run them in a test's own process.

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>
#include <bench_mpi/plugin.hpp>
#include <bench_mpi/records.hpp>
#include <bench_mpi/wire.hpp>

namespace fault_injection {
namespace {

namespace ob = ompl::base;

// Spins until the process dies, never looking at a termination condition. The volatile counter
// keeps the loop from being optimised away (an empty endless loop is undefined behaviour).
[[noreturn]] void spinForever() {
    volatile unsigned long turns = 0;
    for (;;) turns = turns + 1;
}

// What a well-behaved planner that finds nothing does: stop when told, report a timeout.
ob::PlannerStatus waitForTermination(const ob::PlannerTerminationCondition& ptc) {
    while (!ptc) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return ob::PlannerStatus::TIMEOUT;
}

// Writes through a null pointer: SIGSEGV.
class SegfaultPlanner : public ob::Planner {
  public:
    explicit SegfaultPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Segfault") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
        volatile int* volatile nowhere = nullptr;  // volatile: the compiler keeps the write
        *nowhere = 1;
        return ob::PlannerStatus::CRASH;
    }
};

// std::abort(): SIGABRT.
class AbortPlanner : public ob::Planner {
  public:
    explicit AbortPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Abort") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override { std::abort(); }
};

// Throws an exception out of solve().
class ThrowsPlanner : public ob::Planner {
  public:
    explicit ThrowsPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Throws") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
        throw std::runtime_error("fault injection: the 'throws' planner throws");
    }
};

// Throws what is no std::exception: `throw 42;`.
class ThrowsIntPlanner : public ob::Planner {
  public:
    explicit ThrowsIntPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "ThrowsInt") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override { throw 42; }
};

// Returns at once an exact solution of `states` states: the start, then states at x = y =
// `value` (NaN, inf, -inf, 1e308), a path that no state space holds. For SE2 problems: the
// angle stays the start's, so that OMPL's own PlannerSolution (which measures the path's
// length as it is added) takes it, as it takes a NaN length.
class BadPathPlanner : public ob::Planner {
  public:
    BadPathPlanner(const ob::SpaceInformationPtr& si, const std::string& name, double value,
                   std::size_t states)
        : ob::Planner(si, name), value_(value), states_(states) {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
        checkValidity();
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        for (std::size_t i = 0; i < states_; ++i) {
            ob::State* state = si_->allocState();
            if (i == 0)
                si_->copyState(state, pdef_->getStartState(0));
            else {
                si_->copyState(state, pdef_->getStartState(0));
                state->as<ob::SE2StateSpace::StateType>()->setXY(value_, value_);
            }
            path->append(state);
            si_->freeState(state);
        }
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

  private:
    double value_;
    std::size_t states_;
};

template <std::size_t States>
ob::PlannerPtr badPath(const ob::SpaceInformationPtr& si, const char* name, double value) {
    return std::make_shared<BadPathPlanner>(si, name, value, States);
}

// std::terminate(), as an exception escaping a noexcept function would.
class TerminatePlanner : public ob::Planner {
  public:
    explicit TerminatePlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Terminate") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override { std::terminate(); }
};

// std::exit(0): a clean exit, with atexit handlers, before any result.
class Exit0Planner : public ob::Planner {
  public:
    explicit Exit0Planner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Exit0") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override { std::exit(0); }
};

// _exit(3): an immediate exit, no handlers, no flushing, before any result.
class Exit3Planner : public ob::Planner {
  public:
    explicit Exit3Planner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Exit3") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override { _exit(3); }
};

// Loops forever without polling the termination condition.
class SpinPlanner : public ob::Planner {
  public:
    explicit SpinPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Spin") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override { spinForever(); }
};

// Makes SIGTERM powerless, then loops forever: only SIGKILL stops it. Blocking it covers this
// thread; ignoring it covers the process, which would otherwise die of a SIGTERM delivered to
// another of its threads.
class SpinBlockSigtermPlanner : public ob::Planner {
  public:
    explicit SpinBlockSigtermPlanner(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "SpinBlockSigterm") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
        sigset_t sigterm;
        sigemptyset(&sigterm);
        sigaddset(&sigterm, SIGTERM);
        sigprocmask(SIG_BLOCK, &sigterm, nullptr);
        signal(SIGTERM, SIG_IGN);
        spinForever();
    }
};

// Takes memory at about 1 GB/s, touching every page, never freeing it, never polling: 10 MB
// every 10 ms. Ends only when an allocation fails (std::bad_alloc) or the process is killed.
class MemBombPlanner : public ob::Planner {
  public:
    explicit MemBombPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "MemBomb") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
        constexpr std::size_t kChunkBytes = 10u << 20;
        constexpr auto kPeriod = std::chrono::milliseconds(10);
        std::vector<char*> chunks;  // kept, so that no allocation can be elided
        for (auto next = std::chrono::steady_clock::now();; next += kPeriod) {
            chunks.push_back(new char[kChunkBytes]);
            std::memset(chunks.back(), 1, kChunkBytes);
            std::this_thread::sleep_until(next + kPeriod);
        }
    }
};

// Leaves 8 threads spinning forever behind it, then ends as a well-behaved planner.
class ThreadsPlanner : public ob::Planner {
  public:
    explicit ThreadsPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Threads") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        for (int i = 0; i < 8; ++i) std::thread(spinForever).detach();
        return waitForTermination(ptc);
    }
};

// Leaves 3 child processes sleeping forever behind it, then ends as a well-behaved planner.
class ChildrenPlanner : public ob::Planner {
  public:
    explicit ChildrenPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Children") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        for (int i = 0; i < 3; ++i) {
            if (fork() == 0) {
                for (;;) pause();  // async-signal-safe, as a forked child of threads must be
            }
        }
        return waitForTermination(ptc);
    }
};

// Writes to stdout and stderr as fast as it can until told to stop.
class FloodPlanner : public ob::Planner {
  public:
    explicit FloodPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Flood") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        while (!ptc) {
            std::fputs("flood: planner output on stdout\n", stdout);
            std::fputs("flood: planner output on stderr\n", stderr);
        }
        return ob::PlannerStatus::TIMEOUT;
    }
};

// Stops the process that runs it (SIGSTOP to its parent, the sandbox helper), then waits for
// its termination condition: a helper that no longer answers, as a wedged one would not.
class StopsHelperPlanner : public ob::Planner {
  public:
    explicit StopsHelperPlanner(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "StopsHelper") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        kill(getppid(), SIGSTOP);
        return waitForTermination(ptc);
    }
};

// Stops its helper as StopsHelper does, but only while the file named by the environment
// variable BENCH_MPI_FAULT_MARKER does not exist (it creates it): a helper that stalls once.
// Otherwise it behaves as Sleepy.
class StopsHelperOncePlanner : public ob::Planner {
  public:
    explicit StopsHelperOncePlanner(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "StopsHelperOnce") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        const char* marker = std::getenv("BENCH_MPI_FAULT_MARKER");
        if (marker && access(marker, F_OK) != 0) {
            if (std::FILE* created = std::fopen(marker, "w")) std::fclose(created);
            kill(getppid(), SIGSTOP);
        }
        return waitForTermination(ptc);
    }
};

// The processes the planners below start are named (their comm, as pgrep sees it) so that a
// test can tell whether any of them is left.
void nameThisProcess(const char* name) { prctl(PR_SET_NAME, name); }

// A new session in a forked child, as a daemon starts: out of the run's process group.
pid_t forkIntoNewSession(const char* name) {
    const pid_t child = fork();
    if (child == 0) {
        setsid();
        nameThisProcess(name);
    }
    return child;
}

// A frame header as bench_mpi's wire format writes it (kind, then size).
std::string frameHeader(std::int64_t kind, std::uint64_t size) {
    std::string header(reinterpret_cast<const char*>(&kind), sizeof kind);
    header.append(reinterpret_cast<const char*>(&size), sizeof size);
    return header;
}

// Writes to every descriptor 0..1023, whatever it is, in order: a valid-looking header that
// announces an 8 EB payload, a result frame (kind 3) of garbage, a frame of an unknown kind,
// and a well-formed record claiming another task (task 424242, solved). Then behaves as Sleepy.
class ForgeFramesPlanner : public ob::Planner {
  public:
    explicit ForgeFramesPlanner(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "ForgeFrames") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        bench_mpi::RunRecord forged;
        forged.taskId = 424242;
        forged.properties = {{"solved BOOLEAN", "1"}, {"status ENUM", "6"}};
        const std::string garbage(64, '\x5a');
        const std::string frames[] = {
            frameHeader(3, std::uint64_t{1} << 63),
            frameHeader(3, garbage.size()) + garbage,
            frameHeader(99, 0),
            frameHeader(3, bench_mpi::encode(forged).size()) + bench_mpi::encode(forged),
        };
        for (int fd = 0; fd < 1024; ++fd)
            for (const std::string& frame : frames)
                if (write(fd, frame.data(), frame.size()) < 0) break;
        return waitForTermination(ptc);
    }
};

// Closes every descriptor it has, then behaves as Sleepy.
class CloseFdsPlanner : public ob::Planner {
  public:
    explicit CloseFdsPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "CloseFds") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        close_range(0, ~0U, 0);
        return waitForTermination(ptc);
    }
};

// Whether this process is in its sandbox helper's PID namespace: its /proc's PID 1 is the
// helper (outside one, PID 1 is the system's init).
bool inTheHelpersPidNamespace() {
    std::ifstream cmdline("/proc/1/cmdline");
    const std::string text{std::istreambuf_iterator<char>(cmdline), {}};
    return getppid() == 1 && text.find("--sandbox-helper") != std::string::npos;
}

// Starts a daemon that sleeps forever (so that something is left when its helper dies), then
// SIGKILL to its parent, the sandbox helper; inside the helper's PID namespace (where that
// does nothing) also to every process it may signal (kill(-1): outside a namespace that
// would be every process of the user, so it is done only inside). Then behaves as Sleepy.
class KillsHelperPlanner : public ob::Planner {
  public:
    explicit KillsHelperPlanner(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "KillsHelper") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        const bool contained = inTheHelpersPidNamespace();
        if (forkIntoNewSession("fault_daemon") == 0)
            for (;;) pause();
        kill(getppid(), SIGKILL);
        if (contained) kill(-1, SIGKILL);
        return waitForTermination(ptc);
    }
};

// Opens its helper's pipe to the worker through /proc/<helper>/fd/4 and, if that works,
// writes a well-formed answer there for another task (424242); then behaves as Sleepy.
class ForgesHelperAnswerPlanner : public ob::Planner {
  public:
    explicit ForgesHelperAnswerPlanner(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "ForgesHelperAnswer") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        const std::string pipe = "/proc/" + std::to_string(getppid()) + "/fd/4";
        const int fd = open(pipe.c_str(), O_WRONLY);
        if (fd >= 0) {
            bench_mpi::RunRecord forged;
            forged.taskId = 424242;
            const std::string payload = bench_mpi::encode(forged);
            const std::string frame = frameHeader(3, payload.size()) + payload;
            if (write(fd, frame.data(), frame.size()) < 0) std::perror("forgeshelperanswer");
            close(fd);
        }
        return waitForTermination(ptc);
    }
};

// Leaves its process group and session as a daemon does (setsid, then fork, so that the
// grandchild is orphaned), the grandchild touching 400 MB and sleeping forever; the run
// itself waits for its termination condition, holding nothing.
class EscapingBombPlanner : public ob::Planner {
  public:
    explicit EscapingBombPlanner(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "EscapingBomb") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        const pid_t child = forkIntoNewSession("fault_bomb");
        if (child == 0) {
            if (fork() == 0) {
                // mmap and memset, not new: a forked child of threads may only make safe calls.
                constexpr std::size_t kBytes = std::size_t{400} << 20;
                void* memory = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE,
                                    MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
                if (memory != MAP_FAILED) std::memset(memory, 1, kBytes);
                for (;;) pause();
            }
            _exit(0);
        }
        waitpid(child, nullptr, 0);
        return waitForTermination(ptc);
    }
};

// A chain of three daemons, each in a session of its own and the parent of the next, that
// sleep forever; then behaves as Sleepy.
class DaemonsPlanner : public ob::Planner {
  public:
    explicit DaemonsPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Daemons") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        for (int depth = 0; depth < 3; ++depth)
            if (forkIntoNewSession("fault_daemon") != 0) {
                if (depth > 0)
                    for (;;) pause();
                break;
            }
        return waitForTermination(ptc);
    }
};

// Leaves the run's process group (a spinning child in a group of its own, and the run itself
// in its helper's), then spins forever, never polling the termination condition.
class LeavesGroupPlanner : public ob::Planner {
  public:
    explicit LeavesGroupPlanner(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "LeavesGroup") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
        if (fork() == 0) {
            setpgid(0, 0);
            nameThisProcess("fault_spinner");
            spinForever();
        }
        setpgid(0, getpgid(getppid()));
        spinForever();
    }
};

// Reserves 8 GB (malloc) without touching it, then behaves as Sleepy: resident memory is what
// a run uses, not what it reserves.
class UntouchedPlanner : public ob::Planner {
  public:
    explicit UntouchedPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Untouched") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        void* volatile reserved = std::malloc(std::size_t{8} << 30);
        if (!reserved) return ob::PlannerStatus::ABORT;  // the node refused: not this test
        const ob::PlannerStatus status = waitForTermination(ptc);
        std::free(reserved);
        return status;
    }
};

// Starts a child in a session of its own that keeps the run's descriptors (its result and
// output pipes) open and sleeps forever; then behaves as Sleepy.
class HoldsPipesPlanner : public ob::Planner {
  public:
    explicit HoldsPipesPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "HoldsPipes") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        if (forkIntoNewSession("fault_holder") == 0)
            for (;;) pause();
        return waitForTermination(ptc);
    }
};

// The well-behaved reference: polls the termination condition every 1 ms, finds nothing.
class SleepyPlanner : public ob::Planner {
  public:
    explicit SleepyPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "Sleepy") {}
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        return waitForTermination(ptc);
    }
};

// The four below solve as RRTConnect does, then misbehave in what bench_mpi calls after
// solve() returns, while it measures the run: getPlannerData.
class SolvesThenMisbehaves : public ompl::geometric::RRTConnect {
  public:
    SolvesThenMisbehaves(const ob::SpaceInformationPtr& si, const std::string& name)
        : RRTConnect(si) {
        setName(name);
    }
};

// Takes 2 s to hand over its planner data: longer than the faults jobs' time_limit + grace.
class SlowDataPlanner : public SolvesThenMisbehaves {
  public:
    explicit SlowDataPlanner(const ob::SpaceInformationPtr& si)
        : SolvesThenMisbehaves(si, "SlowData") {}
    void getPlannerData(ob::PlannerData& data) const override {
        std::this_thread::sleep_for(std::chrono::seconds(2));
        RRTConnect::getPlannerData(data);
    }
};

// Never hands over its planner data.
class HangDataPlanner : public SolvesThenMisbehaves {
  public:
    explicit HangDataPlanner(const ob::SpaceInformationPtr& si)
        : SolvesThenMisbehaves(si, "HangData") {}
    void getPlannerData(ob::PlannerData&) const override {
        for (;;) pause();
    }
};

// Writes through a null pointer when asked for its planner data: SIGSEGV after the solution
// was measured.
class CrashDataPlanner : public SolvesThenMisbehaves {
  public:
    explicit CrashDataPlanner(const ob::SpaceInformationPtr& si)
        : SolvesThenMisbehaves(si, "CrashData") {}
    void getPlannerData(ob::PlannerData&) const override {
        volatile int* volatile nowhere = nullptr;
        *nowhere = 1;
    }
};

// Reports run properties named like bench_mpi's own measurements, and values that are not
// of their type.
class ClashingDataPlanner : public SolvesThenMisbehaves {
  public:
    explicit ClashingDataPlanner(const ob::SpaceInformationPtr& si)
        : SolvesThenMisbehaves(si, "ClashingData") {}
    void getPlannerData(ob::PlannerData& data) const override {
        RRTConnect::getPlannerData(data);
        data.properties["time REAL"] = "0.001";
        data.properties["termination ENUM"] = "not a number";
        data.properties["Memory INTEGER"] = "1";
        data.properties["status ENUM"] = "6";
        data.properties["best cost REAL"] = "cheap";
        data.properties["iterations INTEGER"] = "42";
    }
};

// For batch mode, where one process runs many runs: solves as RRTConnect and reports the
// process it ran in ("process id INTEGER"). `crashEvery`: every so many solve() calls in a
// process (counted in static memory) the call writes through a null pointer instead; `touchMb`:
// the first call in a process touches that many MB and frees them before it solves.
class BatchProbePlanner : public ompl::geometric::RRTConnect {
  public:
    BatchProbePlanner(const ob::SpaceInformationPtr& si, const std::string& name, int crashEvery,
                      std::size_t touchMb)
        : RRTConnect(si), crashEvery_(crashEvery), touchMb_(touchMb) {
        setName(name);
    }
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        static int calls = 0;
        ++calls;
        if (crashEvery_ > 0 && calls % crashEvery_ == 0) {
            volatile int* volatile nowhere = nullptr;
            *nowhere = 1;
        }
        if (touchMb_ > 0 && calls == 1) {
            std::vector<char> touched((touchMb_ << 20) + 1, 1);
            volatile char sink = touched.back();
            (void)sink;
        }
        return RRTConnect::solve(ptc);
    }
    void getPlannerData(ob::PlannerData& data) const override {
        RRTConnect::getPlannerData(data);
        data.properties["process id INTEGER"] = std::to_string(getpid());
    }

  private:
    int crashEvery_;
    std::size_t touchMb_;
};

// Sleeps delay + jitter * u seconds, u uniform in [0, 1) from the run's seeded RNG, then solves
// as RRTConnect: a planner made slower on purpose, for compare's tests. A run's time follows
// its seed (the jitter) far more than the machine's load, so two jobs of other seeds differ
// only as two samples of one distribution do.
class DelayedPlanner : public ompl::geometric::RRTConnect {
  public:
    explicit DelayedPlanner(const ob::SpaceInformationPtr& si) : RRTConnect(si) {
        setName("Delayed");
        declareParam<double>("delay", this, &DelayedPlanner::setDelay, &DelayedPlanner::delay,
                             "0.:0.01:10.");
        declareParam<double>("jitter", this, &DelayedPlanner::setJitter, &DelayedPlanner::jitter,
                             "0.:0.01:10.");
    }
    void setDelay(double seconds) { delay_ = seconds; }
    double delay() const { return delay_; }
    void setJitter(double seconds) { jitter_ = seconds; }
    double jitter() const { return jitter_; }
    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        ompl::RNG rng;
        const auto end = std::chrono::steady_clock::now() +
                         std::chrono::duration<double>(delay_ + jitter_ * rng.uniform01());
        while (!ptc && std::chrono::steady_clock::now() < end)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return RRTConnect::solve(ptc);
    }

  private:
    double delay_ = 0;
    double jitter_ = 0;
};

template <class P>
ob::PlannerPtr allocate(const ob::SpaceInformationPtr& si) {
    return std::make_shared<P>(si);
}

}  // namespace
}  // namespace fault_injection

namespace fi = fault_injection;

BENCH_MPI_PLUGIN_PLANNERS({
    {"segfault", "fault_injection::SegfaultPlanner", fi::allocate<fi::SegfaultPlanner>},
    {"abort", "fault_injection::AbortPlanner", fi::allocate<fi::AbortPlanner>},
    {"throws", "fault_injection::ThrowsPlanner", fi::allocate<fi::ThrowsPlanner>},
    {"terminate", "fault_injection::TerminatePlanner", fi::allocate<fi::TerminatePlanner>},
    {"exit0", "fault_injection::Exit0Planner", fi::allocate<fi::Exit0Planner>},
    {"exit3", "fault_injection::Exit3Planner", fi::allocate<fi::Exit3Planner>},
    {"spin", "fault_injection::SpinPlanner", fi::allocate<fi::SpinPlanner>},
    {"spinblocksigterm", "fault_injection::SpinBlockSigtermPlanner",
     fi::allocate<fi::SpinBlockSigtermPlanner>},
    {"membomb", "fault_injection::MemBombPlanner", fi::allocate<fi::MemBombPlanner>},
    {"threads", "fault_injection::ThreadsPlanner", fi::allocate<fi::ThreadsPlanner>},
    {"children", "fault_injection::ChildrenPlanner", fi::allocate<fi::ChildrenPlanner>},
    {"flood", "fault_injection::FloodPlanner", fi::allocate<fi::FloodPlanner>},
    {"sleepy", "fault_injection::SleepyPlanner", fi::allocate<fi::SleepyPlanner>},
    {"stopshelper", "fault_injection::StopsHelperPlanner", fi::allocate<fi::StopsHelperPlanner>},
    {"stopshelperonce", "fault_injection::StopsHelperOncePlanner",
     fi::allocate<fi::StopsHelperOncePlanner>},
    {"forgeframes", "fault_injection::ForgeFramesPlanner", fi::allocate<fi::ForgeFramesPlanner>},
    {"closefds", "fault_injection::CloseFdsPlanner", fi::allocate<fi::CloseFdsPlanner>},
    {"killshelper", "fault_injection::KillsHelperPlanner", fi::allocate<fi::KillsHelperPlanner>},
    {"escapingbomb", "fault_injection::EscapingBombPlanner", fi::allocate<fi::EscapingBombPlanner>},
    {"daemons", "fault_injection::DaemonsPlanner", fi::allocate<fi::DaemonsPlanner>},
    {"leavesgroup", "fault_injection::LeavesGroupPlanner", fi::allocate<fi::LeavesGroupPlanner>},
    {"forgeshelperanswer", "fault_injection::ForgesHelperAnswerPlanner",
     fi::allocate<fi::ForgesHelperAnswerPlanner>},
    {"untouched", "fault_injection::UntouchedPlanner", fi::allocate<fi::UntouchedPlanner>},
    {"holdspipes", "fault_injection::HoldsPipesPlanner", fi::allocate<fi::HoldsPipesPlanner>},
    {"slowdata", "fault_injection::SlowDataPlanner", fi::allocate<fi::SlowDataPlanner>},
    {"hangdata", "fault_injection::HangDataPlanner", fi::allocate<fi::HangDataPlanner>},
    {"crashdata", "fault_injection::CrashDataPlanner", fi::allocate<fi::CrashDataPlanner>},
    {"clashingdata", "fault_injection::ClashingDataPlanner", fi::allocate<fi::ClashingDataPlanner>},
    {"delayed", "fault_injection::DelayedPlanner", fi::allocate<fi::DelayedPlanner>},
    {"throwsint", "fault_injection::ThrowsIntPlanner", fi::allocate<fi::ThrowsIntPlanner>},
    {"reportspid", "fault_injection::BatchProbePlanner",
     [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
         return std::make_shared<fi::BatchProbePlanner>(si, "ReportsPid", 0, 0);
     }},
    {"crashessecond", "fault_injection::BatchProbePlanner",
     [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
         return std::make_shared<fi::BatchProbePlanner>(si, "CrashesSecond", 2, 0);
     }},
    {"touchesonce", "fault_injection::BatchProbePlanner",
     [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
         return std::make_shared<fi::BatchProbePlanner>(si, "TouchesOnce", 0, 150);
     }},
    {"nanpath", "fault_injection::BadPathPlanner",
     [](const ompl::base::SpaceInformationPtr& si) {
         return fi::badPath<3>(si, "NanPath", std::numeric_limits<double>::quiet_NaN());
     }},
    {"infpath", "fault_injection::BadPathPlanner",
     [](const ompl::base::SpaceInformationPtr& si) {
         return fi::badPath<3>(si, "InfPath", std::numeric_limits<double>::infinity());
     }},
    {"minusinfpath", "fault_injection::BadPathPlanner",
     [](const ompl::base::SpaceInformationPtr& si) {
         return fi::badPath<3>(si, "MinusInfPath", -std::numeric_limits<double>::infinity());
     }},
    {"hugepath", "fault_injection::BadPathPlanner",
     [](const ompl::base::SpaceInformationPtr& si) {
         return fi::badPath<3>(si, "HugePath", 1e308);
     }},
    {"emptypath", "fault_injection::BadPathPlanner",
     [](const ompl::base::SpaceInformationPtr& si) { return fi::badPath<0>(si, "EmptyPath", 0); }},
    {"onestatepath", "fault_injection::BadPathPlanner",
     [](const ompl::base::SpaceInformationPtr& si) {
         return fi::badPath<1>(si, "OneStatePath", 0);
     }},
})
