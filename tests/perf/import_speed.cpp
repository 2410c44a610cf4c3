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
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "bench_mpi/records.hpp"
#include "bench_mpi/results.hpp"

namespace {

const char* const statisticsScript = "/usr/bin/ompl_benchmark_statistics";

struct Planner {
    std::string name;
    std::vector<std::string> commonProperties;
    std::vector<std::string> progressProperties;  // sorted, "time REAL" included; empty: none
};

const std::vector<std::string> runProperties = {"approx goal distance REAL",
                                                "approximate solution BOOLEAN",
                                                "best cost REAL",
                                                "correct solution BOOLEAN",
                                                "correct solution strict BOOLEAN",
                                                "graph motions INTEGER",
                                                "graph states INTEGER",
                                                "iterations INTEGER",
                                                "memory REAL",
                                                "simplification time REAL",
                                                "simplified correct solution BOOLEAN",
                                                "simplified correct solution strict BOOLEAN",
                                                "simplified solution clearance REAL",
                                                "simplified solution length REAL",
                                                "simplified solution segments INTEGER",
                                                "simplified solution smoothness REAL",
                                                "solution clearance REAL",
                                                "solution difference REAL",
                                                "solution length REAL",
                                                "solution segments INTEGER",
                                                "solution smoothness REAL",
                                                "solved BOOLEAN",
                                                "status ENUM",
                                                "time REAL",
                                                "valid segment fraction REAL"};

// The values of one run, in runProperties order, as OMPL formats them; a third of the runs are
// unsolved, with the fields OMPL leaves empty.
void writeRun(std::ostream& out, std::mt19937_64& random) {
    std::uniform_real_distribution<double> unit(0, 1);
    using bench_mpi::formatReal;
    const bool solved = unit(random) < 0.67;
    const int states = static_cast<int>(100 + 20000 * unit(random));
    const auto length = formatReal(2 + 10 * unit(random));
    auto solvedOnly = [&](const std::string& value) { return solved ? value : std::string(); };
    const std::vector<std::string> values = {
        solved ? "0" : "inf",
        solved ? "0" : "",
        solved ? std::to_string(2 + 10 * unit(random)) : "inf",
        solvedOnly("1"),
        solvedOnly("1"),
        std::to_string(states - 1),
        std::to_string(states),
        std::to_string(states * 3),
        formatReal(9 + 20 * unit(random)),
        solvedOnly(formatReal(1e-4 * unit(random))),
        solvedOnly("1"),
        solvedOnly("1"),
        solvedOnly(formatReal(0.1 * unit(random))),
        solvedOnly(length),
        solvedOnly(std::to_string(1 + static_cast<int>(8 * unit(random)))),
        solvedOnly(formatReal(10 * unit(random))),
        solvedOnly(formatReal(0.1 * unit(random))),
        solved ? "0" : formatReal(unit(random)),
        solvedOnly(length),
        solvedOnly(std::to_string(2 + static_cast<int>(20 * unit(random)))),
        solvedOnly(formatReal(30 * unit(random))),
        solved ? "1" : "0",
        solved ? "6" : "4",
        formatReal(solved ? 0.3 * unit(random) : 0.300412),
        formatReal(unit(random))};
    for (const auto& value : values) out << value << "; ";
    out << '\n';
}

// Ten samples, as Benchmark takes them every 0.03 s: each value followed by ',', each sample
// by ';'.
void writeProgress(std::ostream& out, const Planner& planner, std::mt19937_64& random) {
    std::uniform_real_distribution<double> unit(0, 1);
    double cost = 20 + 5 * unit(random);
    for (int sample = 0; sample < 10; ++sample) {
        cost *= 0.9 + 0.1 * unit(random);
        for (const auto& property : planner.progressProperties) {
            if (property == "time REAL")
                out << bench_mpi::formatReal(0.03 * (sample + 1) + 1e-4 * unit(random));
            else if (property == "best cost REAL")
                out << (sample == 0 ? std::string("inf") : std::to_string(cost));
            else
                out << (sample + 1) * 1000 + static_cast<int>(100 * unit(random));
            out << ',';
        }
        out << ';';
    }
    out << '\n';
}

void writeLog(const std::filesystem::path& file, std::size_t runs) {
    const std::vector<Planner> planners = {
        {"geometric_RRTConnect", {"intermediate_states = 0", "range = 0.879845"}, {}},
        {"geometric_RRTstar",
         {"delay_collision_checking = 1", "goal_bias = 0.05", "range = 0.879845"},
         {"best cost REAL", "iterations INTEGER", "time REAL"}},
        {"geometric_PRM",
         {"max_nearest_neighbors = 10"},
         {"best cost REAL", "edge count INTEGER", "iterations INTEGER", "milestone count INTEGER",
          "time REAL"}},
        {"geometric_KPIECE1", {"border_fraction = 0.9", "range = 0.879845"}, {}}};
    std::ofstream out(file);
    out << "OMPL version \nExperiment maze_se2\n0 experiment properties\nRunning on node017\n"
           "Starting at 2024-01-31 14:05:09\n<<<|\nProperties of the state space 'SE2'\n"
           "  - dimension: 3\n|>>>\n<<<|\nArchitecture: x86_64\n|>>>\n"
           "11020422980286146 is the random seed\n0.3 seconds per run\n1000 MB per run\n"
        << runs / planners.size() << " runs per planner\n"
        << "2400.5 seconds spent to collect the data\n1 enum type\nstatus";
    for (const auto& status : bench_mpi::plannerStatusNames()) out << '|' << status;
    out << '\n' << planners.size() << " planners\n";
    std::mt19937_64 random(42);
    for (std::size_t p = 0; p < planners.size(); ++p) {
        const auto& planner = planners[p];
        const std::size_t count = runs / planners.size() + (p < runs % planners.size() ? 1 : 0);
        out << planner.name << '\n' << planner.commonProperties.size() << " common properties\n";
        for (const auto& line : planner.commonProperties) out << line << '\n';
        out << runProperties.size() << " properties for each run\n";
        for (const auto& name : runProperties) out << name << '\n';
        out << count << " runs\n";
        for (std::size_t run = 0; run < count; ++run) writeRun(out, random);
        if (!planner.progressProperties.empty()) {
            out << planner.progressProperties.size() << " progress properties for each run\n";
            for (const auto& name : planner.progressProperties) out << name << '\n';
            out << count << " runs\n";
            for (std::size_t run = 0; run < count; ++run) writeProgress(out, planner, random);
        }
        out << ".\n";
    }
}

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
    const auto imported = store.importLog(log);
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
        writeLog(log, size);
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
