#include "generated_log.hpp"

#include <cstdlib>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_mpi/records.hpp"

namespace bench_mpi::perf {
namespace {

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

}  // namespace

void writeGeneratedLog(const std::filesystem::path& file, std::size_t runs,
                       const std::string& experiment, unsigned seed) {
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
    out << "OMPL version \nExperiment " << experiment
        << "\n0 experiment properties\nRunning on node017\n"
           "Starting at 2024-01-31 14:05:09\n<<<|\nProperties of the state space 'SE2'\n"
           "  - dimension: 3\n|>>>\n<<<|\nArchitecture: x86_64\n|>>>\n"
           "11020422980286146 is the random seed\n0.3 seconds per run\n1000 MB per run\n"
        << runs / planners.size() << " runs per planner\n"
        << "2400.5 seconds spent to collect the data\n1 enum type\nstatus";
    for (const auto& status : bench_mpi::plannerStatusNames()) out << '|' << status;
    out << '\n' << planners.size() << " planners\n";
    std::mt19937_64 random(seed);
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

GeneratedLogWork::GeneratedLogWork(int argc, char** argv, const std::string& name) {
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--keep" && i + 1 < argc) {
            folder = argv[++i];
            keep_ = true;
        } else {
            runs = std::stoul(argv[i]);
        }
    }
    if (!keep_) {
        std::string temporary =
            (std::filesystem::temp_directory_path() / (name + "_XXXXXX")).string();
        if (!mkdtemp(temporary.data())) throw std::runtime_error("cannot make " + temporary);
        folder = temporary;
    }
    std::filesystem::create_directories(folder);
}

GeneratedLogWork::~GeneratedLogWork() {
    if (!keep_) std::filesystem::remove_all(folder);
}

}  // namespace bench_mpi::perf
