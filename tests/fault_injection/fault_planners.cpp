// Planners that misbehave, one way each, for testing that a run's sandbox contains whatever a
// planner does. Each solve() does exactly the one thing its comment says. Most of them kill,
// hang or flood the process that runs them: never run them in a test's own process.

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <bench_mpi/plugin.hpp>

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
    {"slowdata", "fault_injection::SlowDataPlanner", fi::allocate<fi::SlowDataPlanner>},
    {"hangdata", "fault_injection::HangDataPlanner", fi::allocate<fi::HangDataPlanner>},
    {"crashdata", "fault_injection::CrashDataPlanner", fi::allocate<fi::CrashDataPlanner>},
    {"clashingdata", "fault_injection::ClashingDataPlanner", fi::allocate<fi::ClashingDataPlanner>},
})
