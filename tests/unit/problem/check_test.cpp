// checkPath on OMPL.app's shipped solution paths (docs/path-files.md) and on broken or malformed
// files.

#include <fstream>
#include <iostream>
#include <sstream>

#include <gtest/gtest.h>

#include "bench_mpi/problem.hpp"
#include "omplapp_experiment.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

using test::omplappExperiment;

std::vector<std::string> linesOf(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& line : lines) text += line + "\n";
    return text;
}

class ShippedPathTest : public testing::TestWithParam<const char*> {};

// Every state and motion of the shipped paths is valid under OMPL.app's conventions; a wrong
// robot reference point or frame breaks some of them (docs/geometry.md).
TEST_P(ShippedPathTest, IsValid) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const std::filesystem::path cfg = problems / (std::string(GetParam()) + ".cfg");
    Problem problem(omplappExperiment(cfg));
    const PathCheck check =
        checkPath(problem, std::filesystem::path(cfg).replace_extension(".path"));
    EXPECT_EQ(check.invalidStates(), 0u);
    EXPECT_EQ(check.invalidMotions(), 0u);
    EXPECT_EQ(check.motions.size() + 1, check.states.size());
    EXPECT_GT(check.minClearance, 0);
    std::cout << GetParam() << ": " << check.states.size() << " states, " << check.motions.size()
              << " motions, " << check.invalidStates() << " invalid states, "
              << check.invalidMotions() << " invalid motions, min clearance " << check.minClearance
              << ", goal distance " << check.goalDistance << "\n";
}

INSTANTIATE_TEST_SUITE_P(OmplApp, ShippedPathTest,
                         testing::Values("2D/Barriers", "2D/BugTrap_planar", "2D/Maze_planar",
                                         "2D/RandomPolygons_planar", "2D/UniqueSolutionMaze",
                                         "3D/Easy", "3D/Twistycool", "3D/Twistycooler",
                                         "3D/cubicles"),
                         [](const auto& info) {
                             std::string name = std::filesystem::path(info.param).filename();
                             return name;
                         });

// Spec 10.3's minimum clearances and goal distances.
TEST(CheckPathTest, MatchesOmplAppNumbers) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    struct Expected {
        const char* name;
        double minClearance;  // to the printed digits
        double tolerance;
    };
    for (const Expected& expected : {Expected{"2D/UniqueSolutionMaze", 0.0013, 0.00005},
                                     {"2D/Maze_planar", 0.018, 0.0005},
                                     {"2D/Barriers", 0.025, 0.0005},
                                     {"3D/Twistycool", 0.60, 0.005},
                                     {"3D/Easy", 10.8, 0.05}}) {
        SCOPED_TRACE(expected.name);
        const std::filesystem::path cfg = problems / (std::string(expected.name) + ".cfg");
        Problem problem(omplappExperiment(cfg));
        const PathCheck check =
            checkPath(problem, std::filesystem::path(cfg).replace_extension(".path"));
        EXPECT_NEAR(check.minClearance, expected.minClearance, expected.tolerance);
    }
}

TEST(CheckPathTest, BarriersEndsAtPlusPiWhichIsWrapped) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem problem(omplappExperiment(problems / "2D/Barriers.cfg"));
    const PathCheck check = checkPath(problem, problems / "2D/Barriers.path");
    EXPECT_TRUE(check.states.back().inBounds);
    EXPECT_NEAR(check.goalDistance, 0, 1e-9);  // +pi and the cfg's -pi are one orientation
}

TEST(CheckPathTest, StateMovedIntoAWallIsReported) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    test::ScratchDir dir;
    std::vector<std::string> lines = linesOf(problems / "2D/Maze_planar.path");
    ASSERT_GT(lines.size(), 20u);
    lines[11] = "10 -0.15 0";  // in a wall; file line 12
    const auto file = dir.write("broken.path", joined(lines));
    Problem problem(omplappExperiment(problems / "2D/Maze_planar.cfg"));
    const PathCheck check = checkPath(problem, file);
    ASSERT_EQ(check.states.size(), lines.size());
    EXPECT_EQ(check.invalidStates(), 1u);
    EXPECT_EQ(check.states[11].what, "path line 12");
    EXPECT_FALSE(check.states[11].collisionFree);
    EXPECT_TRUE(check.states[11].inBounds);
    EXPECT_EQ(check.states[11].clearance, 0);
    EXPECT_EQ(check.minClearance, 0);
    EXPECT_EQ(check.invalidMotions(), 2u);
    EXPECT_FALSE(check.motions[10].valid);
    EXPECT_EQ(check.motions[10].fromLine, 11);
    EXPECT_EQ(check.motions[10].toLine, 12);
    EXPECT_FALSE(check.motions[11].valid);
    EXPECT_EQ(check.motions[11].fromLine, 12);
    EXPECT_EQ(check.motions[11].toLine, 13);
}

TEST(CheckPathTest, StateOutOfBoundsIsReported) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    test::ScratchDir dir;
    std::vector<std::string> lines = linesOf(problems / "2D/Maze_planar.path");
    lines.back() = "60 0 0";
    const auto file = dir.write("outside.path", joined(lines));
    Problem problem(omplappExperiment(problems / "2D/Maze_planar.cfg"));
    const PathCheck check = checkPath(problem, file);
    EXPECT_EQ(check.invalidStates(), 1u);
    EXPECT_FALSE(check.states.back().inBounds);
    EXPECT_TRUE(check.states.back().collisionFree);
    EXPECT_FALSE(check.motions.back().valid);
}

TEST(CheckPathTest, ContextResolutionApplies) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    test::ScratchDir dir;
    // Two valid states on either side of a wall: only a fine enough resolution sees the wall.
    const auto file = dir.write("jump.path", "0.01 -0.15 0\n41.01 -0.15 0\n");
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    Problem fine(maze);
    EXPECT_FALSE(checkPath(fine, file).motions[0].valid);
    maze.problem.context.push_back({"longest_valid_segment_fraction", "0.9", {"job.cfg", 3}});
    Problem coarse(maze);
    const PathCheck check = checkPath(coarse, file);
    EXPECT_EQ(check.invalidStates(), 0u);
    EXPECT_TRUE(check.motions[0].valid);
}

TEST(CheckPathTest, AcceptsPrintAsMatrixStyle) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    test::ScratchDir dir;
    // Trailing spaces, a final empty line, CRLF and blank lines in between are fine.
    const auto file =
        dir.write("matrix.path", "270 160 -200 0 0 0 1 \r\n\n  \n270 160 -400 0 0 0 2 \n\n");
    Problem problem(omplappExperiment(problems / "3D/Easy.cfg"));
    const PathCheck check = checkPath(problem, file);
    ASSERT_EQ(check.states.size(), 2u);
    EXPECT_EQ(check.states[1].what, "path line 4");
    EXPECT_EQ(check.invalidStates(), 0u);  // the second quaternion is renormalised
    EXPECT_EQ(check.motions[0].fromLine, 1);
    EXPECT_EQ(check.motions[0].toLine, 4);
    EXPECT_NEAR(check.goalDistance, 0, 1e-12);
}

JobError checkPathError(Problem& problem, const std::filesystem::path& file) {
    try {
        checkPath(problem, file);
    } catch (const JobError& error) {
        return error;
    }
    ADD_FAILURE() << "no error";
    return JobError({}, "");
}

TEST(CheckPathTest, MalformedFilesAreJobErrorsAtTheLine) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    test::ScratchDir dir;
    Problem maze(omplappExperiment(problems / "2D/Maze_planar.cfg"));
    Problem easy(omplappExperiment(problems / "3D/Easy.cfg"));
    const auto expectError = [&](Problem& problem, const std::string& text, int line,
                                 const std::string& part) {
        SCOPED_TRACE(text);
        const auto file = dir.write("bad.path", text);
        const JobError error = checkPathError(problem, file);
        EXPECT_EQ(error.where().file, file.string());
        EXPECT_EQ(error.where().line, line);
        EXPECT_NE(error.message().find(part), std::string::npos) << error.message();
    };
    expectError(maze, "0 0 0\n1 2\n", 2, "2 numbers, expected 3");
    expectError(maze, "0 0 0\n\n1 two 0\n", 3, "'two' is not a finite number");
    expectError(maze, "0 0 nan\n", 1, "'nan'");
    expectError(maze, "270 160 -200 0 0 0 1\n", 1, "SE3 state, but the problem is SE2");
    expectError(easy, "0 0 0\n", 1, "SE2 state, but the problem is SE3");
    expectError(easy, "270 160 -200 0 0 0 0\n", 1, "quaternion is zero");
    expectError(maze, "\n  \n", 0, "no states");
    const JobError missing = checkPathError(maze, dir.path() / "none.path");
    EXPECT_EQ(missing.where().line, 0);
}

}  // namespace
}  // namespace bench_mpi
