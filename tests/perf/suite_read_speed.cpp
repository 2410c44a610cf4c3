// How fast the suite module reads a problem set, and how much memory it takes.
//
//   perf_suite_read_speed [PROBLEMS [RUNS [DB]]]     (default 1000 problems, 1000000 runs)
//
// Writes a database of PROBLEMS problems of one problem sweep and RUNS runs over ten planners
// (generated_suite.hpp; not timed; with DB it is kept there and reused), then times
// suitesOf and readSuites on it: one pass over the runs and one over the progress samples of
// best cost, and every view (the cost table, profiles, ranks, Friedman, the critical
// difference, PAR10, data profiles, anytime cost, the 45 pairs). Prints the wall and CPU time
// and the peak resident set.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "bench_mpi/suite.hpp"
#include "generated_suite.hpp"

namespace {

double cpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec / 1e6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double peakMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024;  // KB on Linux
}

}  // namespace

int main(int argc, char** argv) {
    const std::size_t problems = argc > 1 ? std::stoul(argv[1]) : 1000;
    const std::size_t runs = argc > 2 ? std::stoul(argv[2]) : 1000000;
    const std::filesystem::path database =
        argc > 3 ? std::filesystem::path(argv[3])
                 : std::filesystem::temp_directory_path() / "perf_suite_read.db";
    if (argc <= 3 || !std::filesystem::exists(database))
        bench_mpi::perf::writeGeneratedSuite(database, problems, runs);
    std::printf("%zu problems, %zu runs, database %.0f MB\n", problems, runs,
                static_cast<double>(std::filesystem::file_size(database)) / 1e6);

    const auto start = std::chrono::steady_clock::now();
    const double startCpu = cpuSeconds();
    const auto study = bench_mpi::Study::open(database);
    const auto suites = bench_mpi::readSuites(study, bench_mpi::suitesOf(study));
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%zu suite(s), the first of %zu problems and %zu planners\n", suites.size(),
                suites.front().problems.size(), suites.front().planners.size());
    std::printf("readSuites: %.2f s wall, %.2f s CPU, peak RSS %.0f MB\n", wall,
                cpuSeconds() - startCpu, peakMegabytes());
    if (argc <= 3) std::filesystem::remove(database);
    return 0;
}
