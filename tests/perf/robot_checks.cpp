// The Panda in MotionBenchMaker's scenes (docs/robots.md): what loading costs (the robot once,
// then each problem's scene and request), state-validity checks per second on one thread split
// into forward kinematics and collision checking, and RRTConnect's planning times.
//
//   perf_robot_checks [--checks N] [--problems N] [--planned N] [--time-limit S] [FOLDER]
//
// FOLDER is the Panda's (panda.urdf, panda.srdf, problems/); by default BENCH_MPI_MBM_PANDA or
// the folder configured at build time. Checks: N uniform states of the planning group (drawn
// before the clock starts) in each of the first --problems box_panda scenes. Planning: RRTConnect
// once on each of the first --planned problems of each of the four scenarios, in this process
// (no sandbox), with the time limit given.

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/problem.hpp"
#include "bench_mpi/run.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// The calling thread's CPU time: on a loaded machine, what one core's share took.
double threadSeconds() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

bench_mpi::ExperimentSpec pandaExperiment(const std::filesystem::path& folder,
                                          const std::string& scenario, int number,
                                          double timeLimit) {
    char digits[16];
    std::snprintf(digits, sizeof digits, "%04d", number);
    bench_mpi::ExperimentSpec experiment;
    experiment.problem.name = scenario + "_problem=" + digits;
    bench_mpi::RobotSceneSpec robot;
    robot.urdf = {folder / "panda.urdf", "panda.urdf", {}};
    robot.srdf = {folder / "panda.srdf", "panda.srdf", {}};
    const std::filesystem::path problems = folder / "problems" / scenario;
    robot.scene = {problems / ("scene" + std::string(digits) + ".yaml"), "scene", {}};
    robot.request = {problems / ("request" + std::string(digits) + ".yaml"), "request", {}};
    experiment.problem.robotScene = robot;
    experiment.benchmark.timeLimit = timeLimit;
    experiment.benchmark.memLimit = 4096;
    experiment.benchmark.measurementLimit = 10;
    experiment.benchmark.runCount = 1;
    bench_mpi::PlannerSpec planner;
    planner.shortName = "rrtconnect";
    experiment.planners.push_back(planner);
    return experiment;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t checks = 20000;
    int checkedProblems = 5, plannedProblems = 5;
    double timeLimit = 10;
    std::filesystem::path folder;
    if (const char* dir = std::getenv("BENCH_MPI_MBM_PANDA")) folder = dir;
    if (folder.empty()) folder = BENCH_MPI_MBM_PANDA_DEFAULT;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--checks" && i + 1 < argc)
            checks = std::stoul(argv[++i]);
        else if (arg == "--problems" && i + 1 < argc)
            checkedProblems = std::stoi(argv[++i]);
        else if (arg == "--planned" && i + 1 < argc)
            plannedProblems = std::stoi(argv[++i]);
        else if (arg == "--time-limit" && i + 1 < argc)
            timeLimit = std::stod(argv[++i]);
        else
            folder = arg;
    }
    if (!std::filesystem::is_regular_file(folder / "panda.urdf")) {
        std::cerr << "perf_robot_checks: no panda.urdf in " << folder << "\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::cout << std::fixed << std::setprecision(1);

    // Loading: the robot (URDF, SRDF, 10 collision meshes) once, then each problem.
    bench_mpi::RobotModels robots;
    auto start = Clock::now();
    robots.load({folder / "panda.urdf", "panda.urdf", {}},
                {folder / "panda.srdf", "panda.srdf", {}});
    const double robotSeconds = secondsSince(start);
    start = Clock::now();
    constexpr int kLoaded = 20;
    for (int n = 1; n <= kLoaded; ++n)
        bench_mpi::Problem(pandaExperiment(folder, "box_panda", n, 1), robots);
    std::cout << "loading: the robot (URDF, SRDF, meshes) " << robotSeconds * 1e3
              << " ms once; then a problem (scene, request, OMPL space) "
              << secondsSince(start) / kLoaded * 1e3 << " ms each (mean of " << kLoaded
              << " box_panda problems)\n";

    // Checks: forward kinematics alone, then the whole check.
    std::cout << "validity checks, one thread, " << checks
              << " uniform states per problem (times in the thread's CPU time):\n";
    std::vector<double> rates;
    for (int n = 1; n <= checkedProblems; ++n) {
        bench_mpi::Problem problem(pandaExperiment(folder, "box_panda", n, 1), robots);
        const ompl::base::SpaceInformationPtr& si = problem.spaceInformation();
        const ompl::base::StateSamplerPtr sampler = si->allocStateSampler();
        std::vector<ompl::base::State*> states(checks);
        for (auto& state : states) {
            state = si->allocState();
            sampler->sampleUniform(state);
        }
        const bench_mpi::RobotModel& model = problem.robot().robot();
        std::vector<bench_mpi::RobotConfiguration> configurations;
        for (const auto* state : states) configurations.push_back(problem.robotAt(state));
        std::vector<Eigen::Isometry3d> poses;
        double cpu = threadSeconds();
        for (const auto& configuration : configurations) model.linkPoses(configuration, poses);
        const double fk = (threadSeconds() - cpu) / checks;
        std::size_t valid = 0;
        start = Clock::now();
        cpu = threadSeconds();
        for (const auto* state : states) valid += si->isValid(state) ? 1 : 0;
        const double whole = (threadSeconds() - cpu) / checks;
        const double wall = secondsSince(start) / checks;
        const std::size_t measured = std::min<std::size_t>(checks, 200);
        cpu = threadSeconds();
        for (std::size_t i = 0; i < measured; ++i)
            si->getStateValidityChecker()->clearance(states[i]);
        const double clearance = (threadSeconds() - cpu) / measured;
        for (auto* state : states) si->freeState(state);
        rates.push_back(1 / whole);
        std::cout << "  box_panda " << n << ": " << 1 / whole << " checks per CPU second ("
                  << whole * 1e6 << " us: forward kinematics " << fk * 1e6 << " us, collision "
                  << (whole - fk) * 1e6 << " us; " << 1 / wall << " per wall second), "
                  << 100.0 * valid / checks << "% valid; clearance " << clearance * 1e3 << " ms; "
                  << problem.robot().checker().linkPairs().checked << " link pairs and "
                  << problem.robot().checker().objectPairs().checked
                  << " link-object pairs checked\n";
    }
    std::cout << "  median " << median(rates) << " checks per CPU second\n";

    // Planning: RRTConnect, as a job's run measures it.
    const bench_mpi::PlannerRegistry registry = bench_mpi::PlannerRegistry::builtin();
    std::cout << "RRTConnect, time limit " << timeLimit << " s, the first " << plannedProblems
              << " problems of each scenario:\n";
    for (const char* scenario :
         {"box_panda", "table_pick_panda", "table_under_pick_panda", "bookshelf_small_panda"}) {
        std::vector<double> times;
        int solved = 0;
        for (int n = 1; n <= plannedProblems; ++n) {
            const bench_mpi::ExperimentSpec experiment =
                pandaExperiment(folder, scenario, n, timeLimit);
            bench_mpi::Problem problem(experiment, robots);
            bench_mpi::RunRequest request;
            request.limits = bench_mpi::runLimits(experiment.benchmark);
            request.seed = static_cast<std::uint32_t>(n);
            const bench_mpi::RunRecord run =
                bench_mpi::runPlanner(problem, registry, experiment.planners.front(), request);
            times.push_back(std::stod(run.properties.at("time REAL")));
            solved += run.properties.at("solved BOOLEAN") == "1";
        }
        std::cout << std::setprecision(3) << "  " << scenario << ": " << solved << "/"
                  << plannedProblems << " solved, median time " << median(times) << " s\n"
                  << std::setprecision(1);
    }
    return 0;
}
