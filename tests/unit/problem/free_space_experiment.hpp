#pragma once
// Test-only: a kinodynamic problem with nothing in the way, for the problem tests.

#include <string>

#include "bench_mpi/config.hpp"
#include "test_support.hpp"

namespace bench_mpi::test {

// An OBJ file of one closed box.
inline std::string boxObj(double x0, double y0, double z0, double x1, double y1, double z1) {
    static const int faces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                     {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                     {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    std::string obj;
    for (int i = 0; i < 8; ++i)
        obj += "v " + std::to_string(i & 1 ? x1 : x0) + " " + std::to_string(i & 2 ? y1 : y0) +
               " " + std::to_string(i & 4 ? z1 : z0) + "\n";
    for (const auto& f : faces)
        obj += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " +
               std::to_string(f[2] + 1) + "\n";
    return obj;
}

// A unit cube robot (its reference point at its centre) and no world, bounds [-10, 10] on
// every axis, start (-5, 0, 0) and goal (5, 0, 0), both unrotated.
inline ExperimentSpec freeSpaceExperiment(const test::ScratchDir& dir, ControlSystem system) {
    const std::string cube = boxObj(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5);
    ExperimentSpec experiment;
    ProblemSpec& problem = experiment.problem;
    problem.name = "free";
    problem.control = system;
    problem.kind = system == ControlSystem::Blimp || system == ControlSystem::Quadrotor
                       ? ProblemKind::SE3
                       : ProblemKind::SE2;
    problem.robot = MeshFile{dir.write("cube.obj", cube), "cube.obj", {"free.cfg", 2}};
    problem.start.x = -5;
    problem.goal.x = 5;
    const std::size_t axes = problem.kind == ProblemKind::SE2 ? 2 : 3;
    problem.volume = Box{std::vector<double>(axes, -10), std::vector<double>(axes, 10), {}};
    if (problem.kind == ProblemKind::SE3) problem.start.axisZ = problem.goal.axisZ = 1;
    return experiment;
}

}  // namespace bench_mpi::test
