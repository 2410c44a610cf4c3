// The worker's side of the sandbox: the helper process it starts, and what happens when that
// helper stops answering.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "bench_mpi/config.hpp"
#include "bench_mpi/sandbox.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

// A job of one experiment on the project's small 2D maze, with the given planners.
JobSource mazeJob(const test::ScratchDir& dir, const std::string& planners) {
    const auto meshes = test::sourceDir() / "jobs" / "meshes";
    const std::string text =
        "[problem]\nname = maze\nrobot = " + (meshes / "block2d_robot.ply").string() +
        "\nworld = " + (meshes / "maze2d_world.obj").string() +
        "\nstart.x = -15\nstart.y = -15\nstart.theta = 0\n"
        "goal.x = 15\ngoal.y = 15\ngoal.theta = 1.5708\n"
        "[benchmark]\ntime_limit = 0.5\nmem_limit = 500\nrun_count = 1\n"
        "seed = 7\n[planner]\n" +
        planners;
    const auto file = dir.write("maze.cfg", text);
    return JobSource{file.string(), text, {BENCH_MPI_FAULT_PLUGIN}};
}

TEST(SandboxHelper, AWedgedHelperIsReplacedAndItsRunIsAHardTimeoutThatSaysWhy) {
    test::ScratchDir dir;
    const JobSource source = mazeJob(dir, "stopshelper =\nrrtconnect =\n");
    const Job job = parseJob(source.text, source.file);
    const auto& planners = job.experiments.at(0).planners;
    const auto indexOf = [&planners](const std::string& name) {
        for (std::uint32_t i = 0; i < planners.size(); ++i)
            if (planners[i].shortName == name) return i;
        throw std::runtime_error("no planner " + name);
    };
    Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
    const auto start = std::chrono::steady_clock::now();
    const RunRecord wedged = sandbox.run(Task{0, 0, indexOf("stopshelper"), 0, 11}, 2.0);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GE(seconds, 2.0);
    EXPECT_LT(seconds, 4.0);
    EXPECT_EQ(wedged.taskId, 0u);
    EXPECT_EQ(wedged.properties.at("termination ENUM"),
              std::to_string(static_cast<int>(Termination::HardTimeout)));
    EXPECT_EQ(wedged.properties.at("status ENUM"), "4");
    EXPECT_EQ(wedged.properties.at("solved BOOLEAN"), "0");
    EXPECT_EQ(wedged.properties.at("run seed INTEGER"), "11");
    EXPECT_NE(wedged.consoleTail.find("did not answer within 2"), std::string::npos)
        << wedged.consoleTail;
    // The new helper runs the next task as any helper would.
    const RunRecord next = sandbox.run(Task{1, 0, indexOf("rrtconnect"), 0, 12}, 30.0);
    EXPECT_EQ(next.properties.at("termination ENUM"),
              std::to_string(static_cast<int>(Termination::Completed)));
    EXPECT_EQ(next.properties.at("solved BOOLEAN"), "1");
}

}  // namespace
}  // namespace bench_mpi
