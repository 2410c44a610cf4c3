// VAMP's checker (docs/robots.md#vamp). Built without VAMP, asking for it is an error that says
// how to get it; built with VAMP, its checks and FCL's agree on the starts and goals of
// MotionBenchMaker's Panda problems (skipped when the folder is absent), and a group that is
// none of VAMP's robots is an error at the key's line.

#include <gtest/gtest.h>

#include "bench_mpi/robot.hpp"
#include "panda_problems.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

RobotSceneSpec vampSpec(const std::filesystem::path& urdf, const std::filesystem::path& srdf) {
    RobotSceneSpec spec;
    spec.urdf = {urdf, urdf.filename().string(), {"vamp.cfg", 1}};
    spec.srdf = {srdf, srdf.filename().string(), {"vamp.cfg", 2}};
    spec.collisionBackend = RobotCollisionBackend::Vamp;
    spec.collisionBackendAt = {"vamp.cfg", 5};
    return spec;
}

TEST(VampChecker, AJobAsksForItWhereTheRobotIsNoneOfVampsOrVampIsAbsent) {
    const std::filesystem::path probe = test::sourceDir() / "tests/data/robots/probe";
    RobotSceneSpec spec = vampSpec(probe / "probe.urdf", probe / "probe.srdf");
    spec.scene = {probe / "cases/scene0002.yaml", "scene0002.yaml", {"vamp.cfg", 3}};
    spec.request = {probe / "cases/request0002.yaml", "request0002.yaml", {"vamp.cfg", 4}};
    RobotModels models;
    try {
        const RobotProblem problem(spec, models);
        FAIL() << "the probe robot planned with VAMP";
    } catch (const JobError& e) {
        EXPECT_EQ(e.where().str(), "vamp.cfg:5");
        const std::string expected = VampCollisionChecker::available()
                                         ? "is none of VAMP's robots, whose groups are panda ("
                                         : "cluster/build-ompl.sh SRC PREFIX --with-vamp";
        EXPECT_NE(e.message().find(expected), std::string::npos) << e.message();
    }
}

TEST(VampChecker, AgreesWithFclOnThePandaProblemsStartsAndGoals) {
    if (!VampCollisionChecker::available()) GTEST_SKIP() << "built without VAMP";
    BENCH_MPI_REQUIRE_MBM_PANDA(panda);
    RobotModels models;
    RobotSceneSpec spec = vampSpec(panda / "panda.urdf", panda / "panda.srdf");
    std::size_t states = 0, disagreements = 0;
    test::forEachPandaProblem(
        panda, spec, models, [&](const std::string& name, const RobotProblem& problem) {
            ASSERT_NE(problem.vampChecker(), nullptr);
            const std::vector<double> start = problem.startValues();
            const std::vector<double>& goal = problem.goals().front().target;
            for (const auto& [what, values] : {std::pair{"start", &start}, {"goal", &goal}}) {
                RobotConfiguration configuration = problem.start();
                problem.setGroupValues(values->data(), configuration);
                const bool fcl = !problem.checker().inCollision(configuration);
                const bool vamp = problem.vampChecker()->isValid(values->data());
                disagreements += fcl != vamp;
                EXPECT_EQ(vamp, fcl)
                    << name << " " << what << ": fcl says " << (fcl ? "valid" : "invalid");
                ++states;
            }
        });
    EXPECT_EQ(states, 800u);
    EXPECT_EQ(disagreements, 0u);
}

}  // namespace
}  // namespace bench_mpi
