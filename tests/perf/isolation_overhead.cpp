// What running each task in its own process costs: the same runs in this process, through the
// sandbox (a helper that holds the loaded problem and forks a child per run) and through the
// sandbox in batch mode (one child runs them all, `batch = 1`), taking turns of 10 runs so that
// the machine's load weighs on the three alike, on OMPL.app's bugtrap problem (a 5212-triangle
// world) with a 1 ms rrtconnect run, so that the planner's share is small and the same in each.
//
//   perf_isolation_overhead BENCH_MPI_BINARY [runs, default 200]

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include <ompl/util/Console.h>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/run.hpp"
#include "bench_mpi/sandbox.hpp"
#include "step_timing.hpp"
#include "test_support.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using bench_mpi::perf::timeEach;
using bench_mpi::perf::Timing;

// bugtrap.cfg with one 1 ms rrtconnect instance, `runs` runs, no simplification; `batch`:
// in batch mode.
std::string bugtrapJob(const std::filesystem::path& cfg, int runs, bool batch) {
    std::ifstream in(cfg);
    std::stringstream text;
    text << in.rdbuf();
    std::string job = text.str();
    job = job.substr(0, job.find("[planner]"));
    job = std::regex_replace(job, std::regex("time_limit=.*"), "time_limit=0.001");
    job = std::regex_replace(
        job, std::regex("run_count=.*"),
        "run_count=" + std::to_string(runs) + "\nsimplify=0\nseed=1" + (batch ? "\nbatch=1" : ""));
    return job + "[planner]\nrrtconnect=\n";
}

std::string loadAverage() {
    std::ifstream in("/proc/loadavg");
    double one = 0, five = 0, fifteen = 0;
    in >> one >> five >> fifteen;
    char text[64];
    std::snprintf(text, sizeof text, "%.2f %.2f %.2f", one, five, fifteen);
    return text;
}

// Median and mean of one mode's runs.
Timing timingOf(std::vector<double> seconds) {
    Timing timing;
    for (double s : seconds) timing.mean += s / seconds.size();
    std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
    timing.median = seconds[seconds.size() / 2];
    return timing;
}

long childPageFaults() {
    rusage usage{};
    getrusage(RUSAGE_CHILDREN, &usage);
    return usage.ru_minflt;
}

// What a forked child pays, per page, the first time it touches a page it shares with its
// parent: `write`, a copy-on-write fault; else a read of a page fork mapped for it already.
double firstTouchMicroseconds(bool write) {
    constexpr std::size_t pages = 4096, pageSize = 4096;
    std::vector<char> shared(pages * pageSize, 1);
    int channel[2];
    if (pipe(channel) != 0) return 0;
    const pid_t child = fork();
    if (child == 0) {
        volatile char sum = 0;
        const auto start = Clock::now();
        for (std::size_t page = 0; page < pages; ++page) {
            if (write)
                shared[page * pageSize] = 2;
            else
                sum = sum + shared[page * pageSize];
        }
        const double perPage =
            std::chrono::duration<double, std::micro>(Clock::now() - start).count() / pages;
        if (::write(channel[1], &perPage, sizeof perPage) != sizeof perPage) _exit(1);
        _exit(0);
    }
    double perPage = 0;
    if (read(channel[0], &perPage, sizeof perPage) != sizeof perPage) perPage = 0;
    waitpid(child, nullptr, 0);
    close(channel[0]);
    close(channel[1]);
    return perPage;
}

// The floor of any fork-per-run design here: fork this process (the problem loaded, as the
// helper holds it), let the child exit at once, reap it. Median over `times`.
double bareForkMilliseconds(int times) {
    const auto forkAndReap = [](std::size_t) {
        const pid_t child = fork();
        if (child == 0) _exit(0);
        waitpid(child, nullptr, 0);
    };
    return timeEach(times, forkAndReap).median * 1e3;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s BENCH_MPI_BINARY [runs]\n", argv[0]);
        return 2;
    }
    const int runs = argc > 2 ? std::atoi(argv[2]) : 200;
    const auto problems = bench_mpi::test::omplappProblems();
    if (!problems) {
        std::fprintf(stderr, "OMPL.app's problems folder is needed (BENCH_MPI_OMPLAPP_PROBLEMS)\n");
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto cfg = *problems / "3D" / "bugtrap.cfg";
    const bench_mpi::JobSource source{cfg.string(), bugtrapJob(cfg, runs, false), {}};
    const bench_mpi::JobSource batchSource{cfg.string(), bugtrapJob(cfg, runs, true), {}};
    const bench_mpi::Job job = bench_mpi::parseJob(source.text, source.file);
    const bench_mpi::TaskMatrix matrix(job, 1, bench_mpi::TaskOrder::Ompl);
    std::vector<bench_mpi::Task> tasks;
    for (std::uint64_t position = 0; position < matrix.size(); ++position)
        tasks.push_back(matrix.at(position));

    const auto registry = bench_mpi::PlannerRegistry::builtin();
    bench_mpi::TaskRunner runner(job, registry);
    runner.problem(0);  // every column starts with the problem loaded
    const std::string loadBefore = loadAverage();
    // Each mode's runs: how long each took as its caller waited, the planner's own clock of it
    // (its row's `time`, which the sandbox must not change), and the mode's wall time in all,
    // which also holds what the helper does between runs (a process per run forks the next
    // run's process once it has answered).
    struct Mode {
        const char* name;
        std::function<bench_mpi::RunRecord(const bench_mpi::Task&)> run;
        std::vector<double> seconds = {}, plannerSeconds = {};
        double wallSeconds = 0;
    };
    const long faultsBefore = childPageFaults();
    std::vector<Mode> modes;
    {
        bench_mpi::Sandbox sandbox(argv[1], source);
        bench_mpi::Sandbox batchSandbox(argv[1], batchSource);
        const double answerWithin = 60;  // seconds; the runs here take milliseconds
        modes = {{"in this process", [&](const auto& task) { return runner.run(task); }},
                 {"sandboxed, a process per run",
                  [&](const auto& task) { return sandbox.run(task, answerWithin); }},
                 {"sandboxed, batch mode",
                  [&](const auto& task) { return batchSandbox.run(task, answerWithin); }}};
        // Each helper loads the problem once; the batch's process starts.
        sandbox.run(tasks.at(0), answerWithin);
        batchSandbox.run(tasks.at(0), answerWithin);
        // The modes take turns, kTurn runs each, so that the machine's load weighs on them alike
        // and what a mode does between its runs falls in its own turn.
        constexpr std::size_t kTurn = 10;
        for (std::size_t first = 0; first < tasks.size(); first += kTurn)
            for (Mode& mode : modes) {
                const auto turnStart = Clock::now();
                for (std::size_t i = first; i < std::min(first + kTurn, tasks.size()); ++i) {
                    const auto start = Clock::now();
                    const bench_mpi::RunRecord record = mode.run(tasks[i]);
                    mode.seconds.push_back(
                        std::chrono::duration<double>(Clock::now() - start).count());
                    mode.plannerSeconds.push_back(std::stod(record.properties.at("time REAL")));
                }
                mode.wallSeconds += std::chrono::duration<double>(Clock::now() - turnStart).count();
            }
    }
    const std::string loadAfter = loadAverage();
    // The helpers have been reaped, and with them the counts of the runs they reaped (the
    // batch's process is one of them).
    const double faultsPerRun = double(childPageFaults() - faultsBefore) / (runs + 2);
    const double faultMicroseconds = firstTouchMicroseconds(true);
    const double readMicroseconds = firstTouchMicroseconds(false);
    const double forkMilliseconds = bareForkMilliseconds(runs);

    std::printf("bugtrap (%s), %d runs of rrtconnect with a 1 ms limit, in turns of 10\n",
                cfg.c_str(), runs);
    std::printf("isolation: %s; load average %s before, %s after\n\n",
                bench_mpi::isolationName(bench_mpi::sandboxIsolation()).c_str(), loadBefore.c_str(),
                loadAfter.c_str());
    std::printf("%-30s %10s %10s %12s %14s %16s %14s\n", "", "median ms", "mean ms", "wall/run ms",
                "overhead (med)", "overhead (wall)", "time (med) ms");
    const Timing here = timingOf(modes[0].seconds);
    const double hereWall = modes[0].wallSeconds / runs;
    for (const Mode& mode : modes) {
        const Timing timing = timingOf(mode.seconds);
        const double wall = mode.wallSeconds / runs;
        std::printf("%-30s %10.3f %10.3f %12.3f %14.3f %16.3f %14.3f\n", mode.name,
                    timing.median * 1e3, timing.mean * 1e3, wall * 1e3,
                    (timing.median - here.median) * 1e3, (wall - hereWall) * 1e3,
                    timingOf(mode.plannerSeconds).median * 1e3);
    }
    std::printf(
        "\nA process-per-run run takes %.0f page faults (helpers' included); on this machine a\n"
        "copy-on-write fault costs %.1f us, so they account for %.2f ms of each run.\n",
        faultsPerRun, faultMicroseconds, faultsPerRun * faultMicroseconds / 1e3);
    std::printf("A forked child's first read of a page it shares, mapped by fork: %.2f us.\n",
                readMicroseconds);
    std::printf("fork + immediate exit + wait of this process (problem loaded): %.3f ms\n",
                forkMilliseconds);
    return 0;
}
