// How fast bench_mpi writes an OMPL log from its database, next to how fast it imports the same
// log, in the same run (both in this process, wall and CPU time).
//
//   perf_log_write_speed [RUNS] [--keep FOLDER]     (default 1000000 runs)
//
// Generates a log of RUNS runs (see generated_log.hpp), imports it into a new database, writes
// the database's log, and checks that importing that log gives the same number of runs. With
// --keep, the database and both logs stay in FOLDER (to compare the writer's output between
// two builds: the same RUNS give the same database).

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "generated_log.hpp"

namespace {

struct Timing {
    double seconds = 0;
    double cpuSeconds = 0;
};

double cpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec / 1e6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

Timing timed(const std::function<void()>& work) {
    const auto start = std::chrono::steady_clock::now();
    const double cpuAtStart = cpuSeconds();
    work();
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            cpuSeconds() - cpuAtStart};
}

}  // namespace

int main(int argc, char** argv) {
    const bench_mpi::perf::GeneratedLogWork work(argc, argv, "perf_log_write");
    const std::size_t runs = work.runs;
    const std::string folder = work.folder.string();
    const std::filesystem::path generated = folder + "/generated.log",
                                database = folder + "/imported.db",
                                written = folder + "/written.log", again = folder + "/again.db";
    for (const auto& file : {database, again}) std::filesystem::remove(file);
    bench_mpi::perf::writeGeneratedLog(generated, runs);

    auto store = bench_mpi::ResultStore::create(database);
    bench_mpi::ImportedLog imported;
    const Timing import = timed([&] { imported = importLog(store, generated); });
    const Timing write = timed([&] {
        std::ofstream out(written);
        writeLog(store, imported.experimentId, out);
    });
    bench_mpi::ImportedLog back;
    const Timing importWritten = timed([&] {
        auto reimported = bench_mpi::ResultStore::create(again);
        back = importLog(reimported, written);
    });
    if (back.runs != runs || imported.runs != runs) {
        std::fprintf(stderr, "runs: %zu generated, %llu imported, %llu read back\n", runs,
                     static_cast<unsigned long long>(imported.runs),
                     static_cast<unsigned long long>(back.runs));
        return 1;
    }
    std::printf("%zu runs, log %.1f MB\n", runs,
                static_cast<double>(std::filesystem::file_size(written)) / 1e6);
    std::printf("write the log:          %6.2f s wall, %6.2f s CPU\n", write.seconds,
                write.cpuSeconds);
    std::printf("import the generated:   %6.2f s wall, %6.2f s CPU\n", import.seconds,
                import.cpuSeconds);
    std::printf("import the written log: %6.2f s wall, %6.2f s CPU\n", importWritten.seconds,
                importWritten.cpuSeconds);
    std::printf("write / import (wall): %.2f\n", write.seconds / importWritten.seconds);
    return 0;
}
