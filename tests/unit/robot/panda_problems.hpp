// The 400 problems of MotionBenchMaker's four shared Panda scenarios, for the robot tests that
// go over all of them (they skip when the folder is absent).

#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include "bench_mpi/robot.hpp"

namespace bench_mpi::test {

// Calls visit(name, problem) for each problem ("box_panda 0001"), loaded with spec's robot.
template <class Visit>
void forEachPandaProblem(const std::filesystem::path& panda, RobotSceneSpec spec,
                         RobotModels& models, Visit visit) {
    for (const char* scenario :
         {"box_panda", "table_pick_panda", "table_under_pick_panda", "bookshelf_small_panda"}) {
        for (int number = 1; number <= 100; ++number) {
            char digits[16];
            std::snprintf(digits, sizeof digits, "%04d", number);
            const std::filesystem::path folder = panda / "problems" / scenario;
            spec.scene = {folder / ("scene" + std::string(digits) + ".yaml"), "scene", {}};
            spec.request = {folder / ("request" + std::string(digits) + ".yaml"), "request", {}};
            const RobotProblem problem(spec, models);
            visit(std::string(scenario) + " " + digits, problem);
        }
    }
}

}  // namespace bench_mpi::test
