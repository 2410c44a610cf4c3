// How long `bench_mpi report` takes on a big database, and how big the page is.
//
//   perf_report_speed [RUNS [DB]]      (default 1000000)
//
// Generates a log as OMPL 1.5.2 writes it (generated_log.hpp: RUNS runs over four planners,
// 25 run properties, 10 progress samples per run of the two optimizing planners), imports it
// into a database, then writes the report of that database and prints the wall time of
// writeReport (reading the database, the statistics, the page), its CPU time (user + system:
// what it costs on a machine that others share) and the page's size. With DB,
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
    std::string folder =
        (std::filesystem::temp_directory_path() / "perf_report_speed_XXXXXX").string();
    if (!mkdtemp(folder.data())) return 1;
    const auto log = std::filesystem::path(folder) / "runs.log";
    const auto database =
        argc > 2 ? std::filesystem::path(argv[2]) : std::filesystem::path(folder) / "runs.db";
    const auto page = std::filesystem::path(folder) / "runs.html";
    if (!std::filesystem::exists(database)) {
        bench_mpi::perf::writeGeneratedLog(log, runs);
        auto store = bench_mpi::ResultStore::create(database);
        bench_mpi::importLog(store, log);
        std::filesystem::remove(log);
    }

    const double cpuStart = cpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    const bench_mpi::WrittenReport written = bench_mpi::writeReport({database}, page);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpuSeconds() - cpuStart;
    std::printf("%9s %9s %9s %11s %10s\n", "runs", "db MB", "report s", "report cpu s",
                "report MB");
    std::printf("%9llu %9.1f %9.2f %11.2f %10.2f\n", static_cast<unsigned long long>(written.runs),
                static_cast<double>(std::filesystem::file_size(database)) / 1e6, seconds, cpu,
                static_cast<double>(written.bytes) / 1e6);
    std::filesystem::remove_all(folder);
    return written.runs == runs ? 0 : 1;
}
