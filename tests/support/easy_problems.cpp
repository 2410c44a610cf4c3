#include "easy_problems.hpp"

#include <sstream>

namespace bench_mpi::test {
namespace {

struct Box {
    double x0, y0, z0, x1, y1, z1;
};

// An OBJ file of closed boxes.
std::string boxesObj(const std::vector<Box>& boxes) {
    static const int faces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                     {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                     {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    std::ostringstream obj;
    for (std::size_t n = 0; n < boxes.size(); ++n) {
        const Box& b = boxes[n];
        for (int i = 0; i < 8; ++i)
            obj << "v " << (i & 1 ? b.x1 : b.x0) << " " << (i & 2 ? b.y1 : b.y0) << " "
                << (i & 4 ? b.z1 : b.z0) << "\n";
        for (const auto& f : faces)
            obj << "f " << 8 * n + f[0] + 1 << " " << 8 * n + f[1] + 1 << " " << 8 * n + f[2] + 1
                << "\n";
    }
    return obj.str();
}

ExperimentSpec se2Experiment(const ScratchDir& dir, const std::string& planner,
                             const std::vector<Box>& obstacles) {
    ExperimentSpec experiment;
    ProblemSpec& problem = experiment.problem;
    problem.name = "easy";
    problem.kind = ProblemKind::SE2;
    problem.robot.path = dir.write("robot.obj", boxesObj({{-0.5, -0.5, 0, 0.5, 0.5, 1}}));
    problem.robot.asWritten = "robot.obj";
    problem.world = MeshFile{dir.write("world.obj", boxesObj(obstacles)), "world.obj", {}};
    problem.start.x = -5;
    problem.goal.x = 5;
    problem.threshold = 1.0;  // SST steps randomly near the goal; 1e-6 it rarely meets
    problem.volume = bench_mpi::Box{{-10, -10}, {10, 10}, {}};
    problem.objective = ObjectiveKind::PathLength;
    problem.objectiveThreshold = 1e9;
    experiment.benchmark.timeLimit = 5;
    experiment.benchmark.memLimit = 1000;
    experiment.benchmark.runCount = 1;
    PlannerSpec spec;
    spec.shortName = planner;
    spec.where = {"easy.cfg", 1};
    experiment.planners.push_back(spec);
    return experiment;
}

}  // namespace

ExperimentSpec easyControlExperiment(const ScratchDir& dir, const std::string& planner,
                                     ControlSystem system) {
    const bool spatial = system == ControlSystem::Blimp || system == ControlSystem::Quadrotor;
    ExperimentSpec experiment = se2Experiment(dir, planner, {{-1, 3, -10, 1, 5, 10}});
    ProblemSpec& problem = experiment.problem;
    problem.name = "easy_control";
    problem.control = system;
    problem.objective = ObjectiveKind::None;
    problem.objectiveThreshold.reset();
    if (spatial) {
        problem.kind = ProblemKind::SE3;
        for (Pose* pose : {&problem.start, &problem.goal}) pose->axisZ = 1;  // angle 0
        problem.volume = bench_mpi::Box{{-10, -10, -10}, {10, 10, 10}, {}};
    }
    return experiment;
}

ExperimentSpec easySE2Experiment(const ScratchDir& dir, const std::string& planner) {
    return se2Experiment(dir, planner, {{-1, 3, 0, 1, 5, 2}});
}

ExperimentSpec unsolvableSE2Experiment(const ScratchDir& dir, const std::string& planner) {
    // Four walls around the goal (5, 0), which stays collision free inside them.
    return se2Experiment(dir, planner,
                         {{3, -2, 0, 7, -1.5, 2},
                          {3, 1.5, 0, 7, 2, 2},
                          {3, -1.5, 0, 3.5, 1.5, 2},
                          {6.5, -1.5, 0, 7, 1.5, 2}});
}

RunLimits easyRunLimits(double timeLimit) {
    const ScratchDir dir;
    BenchmarkSpec benchmark = easySE2Experiment(dir).benchmark;
    benchmark.timeLimit = timeLimit;
    return runLimits(benchmark);
}

}  // namespace bench_mpi::test
