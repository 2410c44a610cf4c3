// How far past its time limit a run ends: bench_mpi's runPlanner against OMPL 1.5.2's own
// ompl::tools::Benchmark, side by side, on a problem no planner can solve (so every run
// lasts until the limit). Prints the mean and maximum overshoot per planner and limit.
//
//   perf_time_limit_overshoot [runs per cell, default 5]

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/problem.hpp"
#include "bench_mpi/run.hpp"
#include "easy_problems.hpp"

namespace {

struct Overshoot {
    double mean = 0, max = 0;
};

Overshoot summarize(const std::vector<double>& times, double limit) {
    Overshoot o;
    for (double t : times) {
        o.mean += (t - limit) / times.size();
        o.max = std::max(o.max, t - limit);
    }
    return o;
}

std::vector<double> benchMpiTimes(bench_mpi::Problem& problem, const bench_mpi::PlannerSpec& spec,
                                  double limit, int runs) {
    const auto registry = bench_mpi::PlannerRegistry::builtin();
    std::vector<double> times;
    for (int i = 0; i < runs; ++i) {
        bench_mpi::RunRequest request;
        request.limits = bench_mpi::test::easyRunLimits(limit);
        request.seed = static_cast<std::uint32_t>(i + 1);
        const auto run = bench_mpi::runPlanner(problem, registry, spec, request);
        times.push_back(std::stod(run.properties.at("time REAL")));
    }
    return times;
}

std::vector<double> omplBenchmarkTimes(bench_mpi::Problem& problem,
                                       const bench_mpi::PlannerSpec& spec, double limit, int runs) {
    const auto registry = bench_mpi::PlannerRegistry::builtin();
    ompl::geometric::SimpleSetup setup(problem.spaceInformation());
    problem.prepare(spec.context);
    setup.setStartAndGoalStates(problem.startState(), problem.goalState(),
                                problem.spec().problem.threshold);
    ompl::tools::Benchmark benchmark(setup, "overshoot");
    benchmark.addPlanner(bench_mpi::makePlanner(registry, spec, problem.spaceInformation()));
    ompl::tools::Benchmark::Request request(limit, 4096.0, static_cast<unsigned>(runs), 0.5, false,
                                            false, false);
    benchmark.benchmark(request);
    std::vector<double> times;
    for (const auto& run : benchmark.getRecordedExperimentData().planners[0].runs)
        times.push_back(std::stod(run.at("time REAL")));
    return times;
}

}  // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::atoi(argv[1]) : 5;
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const bench_mpi::test::ScratchDir dir;
    std::printf(
        "Time-limit overshoot (run time minus limit), %d runs per cell, unsolvable SE2 "
        "problem\n\n",
        runs);
    std::printf("%-12s %8s | %-24s | %-24s\n", "planner", "limit s", "bench_mpi mean / max ms",
                "OMPL Benchmark mean / max ms");
    for (const std::string planner : {"rrt", "rrtconnect", "kpiece", "prm", "rrtstar", "est"}) {
        const auto experiment = bench_mpi::test::unsolvableSE2Experiment(dir, planner);
        bench_mpi::Problem problem(experiment);
        for (double limit : {0.01, 0.1, 1.0}) {
            const auto ours =
                summarize(benchMpiTimes(problem, experiment.planners[0], limit, runs), limit);
            const auto ompl =
                summarize(omplBenchmarkTimes(problem, experiment.planners[0], limit, runs), limit);
            std::printf("%-12s %8.2f | %10.2f / %-11.2f | %10.2f / %-11.2f\n", planner.c_str(),
                        limit, ours.mean * 1e3, ours.max * 1e3, ompl.mean * 1e3, ompl.max * 1e3);
        }
    }
    return 0;
}
