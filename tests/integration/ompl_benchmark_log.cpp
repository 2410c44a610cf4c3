// ompl_benchmark_log OUT.log [--experiment-properties]
//
// Writes a real OMPL 1.5.2 log with OMPL's own Benchmark class, for the tests of the log
// importer: an SE(2) point robot that must get around a disc, RRTConnect, RRT* (with progress
// properties) and PRM, three runs of 0.1 s each. With --experiment-properties the experiment
// also gets parameters (addExperimentParameter), named as the importer must mangle them.

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <iostream>
#include <memory>
#include <string>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char** argv) {
    const bool experimentProperties =
        argc == 3 && std::string(argv[2]) == "--experiment-properties";
    if (argc != 2 && !experimentProperties) {
        std::cerr << "usage: ompl_benchmark_log OUT.log [--experiment-properties]\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-1);
    bounds.setHigh(1);
    space->setBounds(bounds);
    og::SimpleSetup setup(space);
    constexpr double discRadius = 0.3;
    setup.setStateValidityChecker([](const ob::State* state) {
        const auto* pose = state->as<ob::SE2StateSpace::StateType>();
        return pose->getX() * pose->getX() + pose->getY() * pose->getY() > discRadius * discRadius;
    });
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(-0.8, 0);
    start->setYaw(0);
    goal->setXY(0.8, 0.05);
    goal->setYaw(1);
    setup.setStartAndGoalStates(start, goal);

    ompl::tools::Benchmark benchmark(setup, "disc_se2");
    if (experimentProperties) {
        benchmark.addExperimentParameter("num obstacles", "INTEGER", "1");   // numobstacles
        benchmark.addExperimentParameter("obstacle-radius", "REAL", "0.3");  // obstacle_radius
        benchmark.addExperimentParameter("world", "STRING", "disc");
    }
    const auto& si = setup.getSpaceInformation();
    benchmark.addPlanner(std::make_shared<og::RRTConnect>(si));
    benchmark.addPlanner(std::make_shared<og::RRTstar>(si));
    benchmark.addPlanner(std::make_shared<og::PRM>(si));

    ompl::tools::Benchmark::Request request;
    request.maxTime = 0.1;
    request.maxMem = 1000;
    request.runCount = 3;
    request.timeBetweenUpdates = 0.02;
    request.displayProgress = false;
    request.saveConsoleOutput = false;
    benchmark.benchmark(request);
    return benchmark.saveResultsToFile(argv[1]) ? 0 : 1;
}
