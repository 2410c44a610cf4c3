// The worker's side of the sandbox: the helper process it starts, and what happens when that
// helper stops answering.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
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

// The index of the planner called `name` in the job's only experiment.
std::uint32_t plannerIndex(const JobSource& source, const std::string& name) {
    const Job job = parseJob(source.text, source.file);
    const auto& planners = job.experiments.at(0).planners;
    for (std::uint32_t i = 0; i < planners.size(); ++i)
        if (planners[i].shortName == name) return i;
    throw std::runtime_error("no planner " + name);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(SandboxHelper, AHelperThatStallsOnceIsReplacedAndTheRunStartsAgainOnTheNewOne) {
    test::ScratchDir dir;
    const JobSource source = mazeJob(dir, "stopshelperonce =\n");
    const auto marker = dir.path() / "stopped-once";
    setenv("BENCH_MPI_FAULT_MARKER", marker.c_str(), 1);  // the helper inherits it
    Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
    unsetenv("BENCH_MPI_FAULT_MARKER");
    const auto start = std::chrono::steady_clock::now();
    const RunRecord record =
        sandbox.run(Task{0, 0, plannerIndex(source, "stopshelperonce"), 0, 11}, 2.0);
    const double seconds = secondsSince(start);
    ASSERT_TRUE(std::filesystem::exists(marker)) << "the first attempt did not stop its helper";
    EXPECT_GE(seconds, 2.0 + 0.5);  // the stalled attempt, then a run of time_limit 0.5 s
    EXPECT_LT(seconds, 5.0);
    EXPECT_EQ(record.taskId, 0u);
    EXPECT_EQ(record.properties.at("termination ENUM"),
              std::to_string(static_cast<int>(Termination::Completed)));
    EXPECT_EQ(record.properties.at("status ENUM"), "4");  // the planner's own timeout
    EXPECT_EQ(record.properties.at("run seed INTEGER"), "11");
    EXPECT_EQ(
        record.consoleTail.rfind("bench_mpi: the sandbox helper did not answer within 2 s", 0), 0u)
        << record.consoleTail;
    EXPECT_NE(record.consoleTail.find("started again"), std::string::npos) << record.consoleTail;
}

TEST(SandboxHelper, ARunWhoseHelperStallsTwiceIsAHardTimeoutThatSaysWhy) {
    test::ScratchDir dir;
    const JobSource source = mazeJob(dir, "stopshelper =\nrrtconnect =\n");
    Sandbox sandbox(BENCH_MPI_EXECUTABLE, source);
    const auto start = std::chrono::steady_clock::now();
    const RunRecord wedged =
        sandbox.run(Task{0, 0, plannerIndex(source, "stopshelper"), 0, 11}, 2.0);
    const double seconds = secondsSince(start);
    EXPECT_GE(seconds, 4.0);
    EXPECT_LT(seconds, 7.0);
    EXPECT_EQ(wedged.taskId, 0u);
    EXPECT_EQ(wedged.properties.at("termination ENUM"),
              std::to_string(static_cast<int>(Termination::HardTimeout)));
    EXPECT_EQ(wedged.properties.at("status ENUM"), "4");
    EXPECT_EQ(wedged.properties.at("solved BOOLEAN"), "0");
    EXPECT_EQ(wedged.properties.at("run seed INTEGER"), "11");
    EXPECT_NE(wedged.consoleTail.find("did not answer within 2 s"), std::string::npos)
        << wedged.consoleTail;
    EXPECT_NE(wedged.consoleTail.find("twice"), std::string::npos) << wedged.consoleTail;
    // The new helper runs the next task as any helper would.
    const RunRecord next = sandbox.run(Task{1, 0, plannerIndex(source, "rrtconnect"), 0, 12}, 30.0);
    EXPECT_EQ(next.properties.at("termination ENUM"),
              std::to_string(static_cast<int>(Termination::Completed)));
    EXPECT_EQ(next.properties.at("solved BOOLEAN"), "1");
}

}  // namespace
}  // namespace bench_mpi
