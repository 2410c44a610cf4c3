// State validity checks per second on OMPL.app problems: uniform random states within the
// bounds, one thread. The states are drawn before the clock starts, so only the checks
// (bounds test + FCL collision query) are timed.
//
//   perf_validity_checks [--checks N] [job.cfg ...]
//
// Without job files it measures OMPL.app's `cubicles` and `bugtrap` (3D), taken from
// BENCH_MPI_OMPLAPP_PROBLEMS or the folder configured at build time.

#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bench_mpi/config.hpp"
#include "bench_mpi/problem.hpp"

namespace {

struct Measurement {
    std::size_t robotTriangles = 0, worldTriangles = 0;
    double validFraction = 0;
    double seconds = 0;
};

Measurement measure(const bench_mpi::ExperimentSpec& experiment, std::size_t checks) {
    const bench_mpi::ProblemSpec& spec = experiment.problem;
    Measurement m;
    m.robotTriangles = bench_mpi::Mesh::load(spec.robot.path).triangleCount();
    if (spec.world) m.worldTriangles = bench_mpi::Mesh::load(spec.world->path).triangleCount();

    bench_mpi::Problem problem(experiment);
    problem.prepare(spec.context);
    const ompl::base::SpaceInformationPtr& si = problem.spaceInformation();
    const ompl::base::StateSamplerPtr sampler = si->allocStateSampler();
    std::vector<ompl::base::State*> states(checks);
    for (auto& state : states) {
        state = si->allocState();
        sampler->sampleUniform(state);
    }
    std::size_t valid = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const auto* state : states) valid += si->isValid(state) ? 1 : 0;
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    for (auto* state : states) si->freeState(state);
    m.validFraction = static_cast<double>(valid) / static_cast<double>(checks);
    m.seconds = elapsed.count();
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t checks = 20000;
    std::vector<std::filesystem::path> jobs;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--checks" && i + 1 < argc)
            checks = std::stoul(argv[++i]);
        else
            jobs.emplace_back(arg);
    }
    if (jobs.empty()) {
        const char* env = std::getenv("BENCH_MPI_OMPLAPP_PROBLEMS");
        const std::filesystem::path problems = env ? env : BENCH_MPI_OMPLAPP_PROBLEMS_DEFAULT;
        jobs = {problems / "3D/cubicles.cfg", problems / "3D/bugtrap.cfg"};
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);  // the same states on every run

    std::cout << "state validity checks, uniform states in bounds, 1 thread, " << checks
              << " checks each\n\n"
              << std::left << std::setw(24) << "problem" << std::right << std::setw(12)
              << "robot tris" << std::setw(12) << "world tris" << std::setw(9) << "valid"
              << std::setw(14) << "checks/s" << std::setw(11) << "us/check" << '\n';
    try {
        for (const auto& file : jobs)
            for (const auto& experiment : bench_mpi::parseJobFile(file).experiments) {
                const Measurement m = measure(experiment, checks);
                std::cout << std::left << std::setw(24) << experiment.problem.name << std::right
                          << std::setw(12) << m.robotTriangles << std::setw(12) << m.worldTriangles
                          << std::setw(8) << std::fixed << std::setprecision(1)
                          << 100 * m.validFraction << '%' << std::setw(14) << std::setprecision(0)
                          << static_cast<double>(checks) / m.seconds << std::setw(11)
                          << std::setprecision(2) << 1e6 * m.seconds / static_cast<double>(checks)
                          << '\n';
            }
    } catch (const std::exception& error) {
        std::cerr << error.what() << '\n';
        return 1;
    }
}
