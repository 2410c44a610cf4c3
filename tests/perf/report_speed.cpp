// How long `bench_mpi report` takes on a big database, and how big the page is.
//
//   perf_report_speed [RUNS [PROBLEMS [DB]]]      (default 1000000 runs over 1000 problems)
//
// Generates logs as OMPL 1.5.2 writes them (generated_log.hpp: each of the PROBLEMS
// experiments, "problem0001", ..., gets RUNS / PROBLEMS runs over four planners, 25 run
// properties, 10 progress samples per run of the two optimizing planners), imports them into a
// database, then writes the report of that database and prints the wall time of writeReport
// (reading the database, the statistics, the suite of the problems, the page), its CPU time
// (user + system: what it costs on a machine that others share) and the page's size. With DB,
// the database is kept there, and taken as it is if it exists (to measure again).

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/report.hpp"
#include "bench_mpi/results.hpp"
#include "generated_log.hpp"

namespace {

double cpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& time) {
        return static_cast<double>(time.tv_sec) + static_cast<double>(time.tv_usec) / 1e6;
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

}  // namespace

int main(int argc, char** argv) {
    const std::size_t runs = argc > 1 ? std::stoul(argv[1]) : 1000000;
    const std::size_t problems = argc > 2 ? std::stoul(argv[2]) : 1000;
    std::string folder =
        (std::filesystem::temp_directory_path() / "perf_report_speed_XXXXXX").string();
    if (!mkdtemp(folder.data())) return 1;
    const auto log = std::filesystem::path(folder) / "runs.log";
    const auto database =
        argc > 3 ? std::filesystem::path(argv[3]) : std::filesystem::path(folder) / "runs.db";
    const auto page = std::filesystem::path(folder) / "runs.html";
    if (!std::filesystem::exists(database)) {
        auto store = bench_mpi::ResultStore::create(database);
        for (std::size_t p = 0; p < problems; ++p) {
            char name[32];
            std::snprintf(name, sizeof name, "problem%04zu", p + 1);
            const std::size_t share = runs / problems + (p < runs % problems ? 1 : 0);
            bench_mpi::perf::writeGeneratedLog(log, share, problems > 1 ? name : "maze_se2",
                                               static_cast<unsigned>(42 + p));
            bench_mpi::importLog(store, log);
        }
        std::filesystem::remove(log);
    }

    const double cpuStart = cpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    const bench_mpi::WrittenReport written = bench_mpi::writeReport({database}, page);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpuSeconds() - cpuStart;
    std::printf("%9s %9s %9s %9s %11s %10s\n", "runs", "problems", "db MB", "report s",
                "report cpu s", "report MB");
    std::printf("%9llu %9zu %9.1f %9.2f %11.2f %10.2f\n",
                static_cast<unsigned long long>(written.runs), problems,
                static_cast<double>(std::filesystem::file_size(database)) / 1e6, seconds, cpu,
                static_cast<double>(written.bytes) / 1e6);
    std::filesystem::remove_all(folder);
    return written.runs == runs ? 0 : 1;
}
