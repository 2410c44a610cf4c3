// How fast the study module reads a large database, and how much memory it takes.
//
//   perf_study_read_speed [RUNS] [--keep FOLDER]     (default 1000000 runs)
//
// Generates a log of RUNS runs (see generated_log.hpp: four planners, 25 run properties, 10
// progress samples per run of the two optimizing ones), imports it (not timed), then times what
// a report and `summary` ask of the database: open it, every run attribute's distribution per
// experiment and planner in one pass, the summary's three, time by node, every progress sample
// of best cost, the abnormal runs. Prints each step's wall time and the peak resident set.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "bench_mpi/study.hpp"
#include "generated_log.hpp"

namespace {

rusage usageNow() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage;
}

double cpuSecondsOf(const rusage& usage) {
    auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec / 1e6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

class Stopwatch {
  public:
    // Prints the wall and CPU time since the last lap (or since construction) after `what`.
    void lap(const char* what) {
        const auto now = std::chrono::steady_clock::now();
        const rusage usage = usageNow();
        const double wall = std::chrono::duration<double>(now - last_).count();
        const double cpu = cpuSecondsOf(usage) - lastCpu_;
        std::printf("%-44s %6.2f s wall %6.2f s CPU  (peak RSS %.0f MB)\n", what, wall, cpu,
                    static_cast<double>(usage.ru_maxrss) / 1024);  // KB on Linux
        totalWall_ += wall;
        totalCpu_ += cpu;
        last_ = now;
        lastCpu_ = cpuSecondsOf(usage);
    }
    void total() const {
        std::printf("%-44s %6.2f s wall %6.2f s CPU\n", "all of it", totalWall_, totalCpu_);
    }

  private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
    double lastCpu_ = cpuSecondsOf(usageNow());
    double totalWall_ = 0, totalCpu_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
    const bench_mpi::perf::GeneratedLogWork work(argc, argv, "perf_study_read");
    const std::size_t runs = work.runs;
    const std::filesystem::path log = work.folder / "generated.log",
                                database = work.folder / "study.db";
    if (!std::filesystem::exists(database)) {
        bench_mpi::perf::writeGeneratedLog(log, runs);
        {
            auto store = bench_mpi::ResultStore::create(database);
            importLog(store, log);
        }
        std::filesystem::remove(log);
    }
    std::printf("%zu runs, database %.0f MB\n", runs,
                static_cast<double>(std::filesystem::file_size(database)) / 1e6);

    Stopwatch stopwatch;
    const auto study = bench_mpi::Study::open(database);
    stopwatch.lap("open");
    std::vector<std::string> columns;
    for (const auto& attribute : study.runAttributes()) columns.push_back(attribute.column);
    const auto all = study.runGroups(columns);
    stopwatch.lap(
        ("every run attribute (" + std::to_string(columns.size()) + "), one pass").c_str());
    const auto summary = study.runGroups({"solved", "time", "best_cost"});
    stopwatch.lap("solved, time, best cost, one pass");
    const auto nodes = study.byNode("time");
    stopwatch.lap("time by node");
    std::size_t samples = 0;
    study.forEachProgressSample("best_cost", [&](const bench_mpi::ProgressSample&) { ++samples; });
    stopwatch.lap(("progress: best cost (" + std::to_string(samples) + " samples)").c_str());
    const auto abnormal = study.abnormalRuns(100);
    stopwatch.lap("abnormal runs");
    stopwatch.total();
    std::uint64_t counted = 0;
    for (const auto& group : all) counted += group.runs;
    if (counted != runs) {
        std::fprintf(stderr, "%llu runs read, %zu generated\n",
                     static_cast<unsigned long long>(counted), runs);
        return 1;
    }
    return 0;
}
