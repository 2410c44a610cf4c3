// How fast bench_mpi imports an OMPL log, next to ompl_benchmark_statistics on the same log.
//
//   perf_import_speed [RUNS]      (default 100000)
//
// Generates a log as OMPL 1.5.2 writes it: RUNS runs over four planners, 25 run properties,
// progress samples for the two optimizing planners (10 per run). Then imports it with our
// ResultStore (create + importLog) and with /usr/bin/ompl_benchmark_statistics -d, each in a
// child process of its own so that both are measured the same way (wall time; CPU time and the
// peak resident set from wait4), and prints both, the ratios, and, for ours, how much the
// resident set grew while importing. Then the same for a log of half as many runs: memory that does
// not grow with the log's size stays the same.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "generated_log.hpp"

namespace {

const char* const statisticsScript = "/usr/bin/ompl_benchmark_statistics";

struct ChildMeasurement {
    double seconds = 0;     // wall time
    double cpuSeconds = 0;  // user + system
    double peakMegabytes = 0;
    std::string output;  // its stdout
};

// Runs `arguments` in a child process; its stdout is captured, its stderr dropped.
ChildMeasurement measure(std::vector<std::string> arguments) {
    int output[2];
    if (pipe(output) != 0) throw std::runtime_error("pipe failed");
    std::vector<char*> argv;
    for (auto& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t child = fork();
    if (child < 0) throw std::runtime_error("fork failed");
    if (child == 0) {
        dup2(output[1], STDOUT_FILENO);
        std::freopen("/dev/null", "w", stderr);
        close(output[0]);
        execv(argv[0], argv.data());
        _exit(127);
    }
    close(output[1]);
    ChildMeasurement measurement;
    char buffer[4096];
    for (ssize_t size; (size = read(output[0], buffer, sizeof buffer)) > 0;)
        measurement.output.append(buffer, static_cast<std::size_t>(size));
    close(output[0]);
    int status = 0;
    rusage usage{};
    wait4(child, &status, 0, &usage);
    measurement.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(arguments[0] + " failed: " + measurement.output);
    const auto seconds = [](const timeval& time) {
        return static_cast<double>(time.tv_sec) + static_cast<double>(time.tv_usec) / 1e6;
    };
    measurement.cpuSeconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
    measurement.peakMegabytes = static_cast<double>(usage.ru_maxrss) / 1024;  // KB on Linux
    return measurement;
}

long peakResidentKilobytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// The child of our measurement: imports, then prints how much its peak resident set grew.
int importInChild(const std::filesystem::path& database, const std::filesystem::path& log) {
    const long before = peakResidentKilobytes();
    auto store = bench_mpi::ResultStore::create(database);
    const auto imported = importLog(store, log);
    std::cout << imported.runs << " " << (peakResidentKilobytes() - before) << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::string(argv[1]) == "--import") return importInChild(argv[2], argv[3]);
    const std::size_t runs = argc > 1 ? std::stoul(argv[1]) : 100000;
    if (access(statisticsScript, X_OK) != 0) {
        std::cerr << statisticsScript << " is missing (Debian package ompl-demos)\n";
        return 1;
    }
    std::string folder =
        (std::filesystem::temp_directory_path() / "perf_import_speed_XXXXXX").string();
    if (!mkdtemp(folder.data())) return 1;
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();

    std::printf("%7s %6s | %13s %14s %13s | %12s %12s %14s\n", "runs", "log MB", "ours s (cpu)",
                "script s (cpu)", "ratio (cpu)", "ours peak MB", "ours grew MB", "script peak MB");
    for (const std::size_t size : {runs, runs / 2}) {
        const auto log = std::filesystem::path(folder) / ("runs" + std::to_string(size) + ".log");
        bench_mpi::perf::writeGeneratedLog(log, size);
        const auto ourDb = std::filesystem::path(folder) / ("ours" + std::to_string(size) + ".db");
        const auto theirDb =
            std::filesystem::path(folder) / ("script" + std::to_string(size) + ".db");
        const auto ours = measure({self, "--import", ourDb.string(), log.string()});
        const auto script = measure({statisticsScript, "-d", theirDb.string(), log.string()});
        std::size_t imported = 0;
        long grewKilobytes = 0;
        std::sscanf(ours.output.c_str(), "%zu %ld", &imported, &grewKilobytes);
        if (imported != size) {
            std::cerr << "imported " << imported << " runs of " << size << "\n";
            return 1;
        }
        std::printf(
            "%7zu %6.1f | %5.2f (%5.2f) %6.2f (%5.2f) %4.1fx (%4.1fx) | %12.1f %12.1f %14.1f\n",
            size, static_cast<double>(std::filesystem::file_size(log)) / 1e6, ours.seconds,
            ours.cpuSeconds, script.seconds, script.cpuSeconds, script.seconds / ours.seconds,
            script.cpuSeconds / ours.cpuSeconds, ours.peakMegabytes,
            static_cast<double>(grewKilobytes) / 1024, script.peakMegabytes);
        std::fflush(stdout);
    }
    std::filesystem::remove_all(folder);
    return 0;
}
