// MotionBenchMaker's Panda problems (skipped when the folder is absent): every start and goal of
// the 400 is valid under docs/robots.md's rules, as MotionBenchMaker generated them.

#include <gtest/gtest.h>

#include "bench_mpi/robot.hpp"
#include "panda_problems.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

TEST(PandaSet, EveryStartAndGoalOfTheFourScenariosIsValid) {
    BENCH_MPI_REQUIRE_MBM_PANDA(panda);
    RobotModels models;  // one robot for all 400: its meshes are read once
    RobotSceneSpec spec;
    spec.urdf = {panda / "panda.urdf", "panda.urdf", {"panda.cfg", 1}};
    spec.srdf = {panda / "panda.srdf", "panda.srdf", {"panda.cfg", 2}};
    std::size_t problems = 0;
    test::forEachPandaProblem(
        panda, spec, models, [&](const std::string& name, const RobotProblem& problem) {
            ++problems;
            EXPECT_FALSE(problem.whyInvalid(problem.start()))
                << name << ": " << *problem.whyInvalid(problem.start());
            ASSERT_EQ(problem.goals().size(), 1u);
            ASSERT_TRUE(problem.goals().front().isPoint()) << "the requests hold no tolerances";
            RobotConfiguration goal = problem.start();
            problem.setGroupValues(problem.goals().front().low.data(), goal);
            EXPECT_FALSE(problem.whyInvalid(goal)) << name << ": " << *problem.whyInvalid(goal);
            EXPECT_EQ(problem.group().name, "panda_arm");
            EXPECT_EQ(problem.group().variables.size(), 7u);
        });
    EXPECT_EQ(problems, 400u);
}

}  // namespace
}  // namespace bench_mpi
