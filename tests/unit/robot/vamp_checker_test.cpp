// VAMP's checker (docs/robots.md#vamp). Built without VAMP, asking for it is an error that says
// how to get it; built with VAMP, it accepts the starts and goals of MotionBenchMaker's Panda
// problems that FCL accepts but one (skipped when the folder is absent), sees every shape of a
// scene whatever their order, and a group that is none of VAMP's robots is an error at the
// key's line.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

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

// Every start and goal is valid on the meshes. VAMP's spheres are larger than the meshes in
// places, so VAMP may refuse a few of them, never many: table_pick 0041's goal is the one.
TEST(VampChecker, AcceptsNearlyAllThePandaProblemsStartsAndGoals) {
    if (!VampCollisionChecker::available()) GTEST_SKIP() << "built without VAMP";
    BENCH_MPI_REQUIRE_MBM_PANDA(panda);
    RobotModels models;
    RobotSceneSpec spec = vampSpec(panda / "panda.urdf", panda / "panda.srdf");
    std::size_t states = 0;
    std::vector<std::string> refused;
    test::forEachPandaProblem(
        panda, spec, models, [&](const std::string& name, const RobotProblem& problem) {
            ASSERT_NE(problem.vampChecker(), nullptr);
            const std::vector<double> start = problem.startValues();
            const std::vector<double>& goal = problem.goals().front().target;
            for (const auto& [what, values] : {std::pair{"start", &start}, {"goal", &goal}}) {
                RobotConfiguration configuration = problem.start();
                problem.setGroupValues(values->data(), configuration);
                ASSERT_FALSE(problem.checker().inCollision(configuration)) << name << " " << what;
                if (!problem.vampChecker()->isValid(values->data()))
                    refused.push_back(name + " " + what);
                ++states;
            }
        });
    EXPECT_EQ(states, 800u);
    EXPECT_EQ(refused, std::vector<std::string>{"table_pick_panda 0041 goal"});
}

// VAMP's checks stop at the first shape beyond a sphere's reach, so they see a scene's shapes
// only once sorted nearest first: here a far box is listed before one the arm's start passes
// through.
TEST(VampChecker, SeesAShapeListedAfterAFartherOne) {
    if (!VampCollisionChecker::available()) GTEST_SKIP() << "built without VAMP";
    BENCH_MPI_REQUIRE_MBM_PANDA(panda);
    const std::filesystem::path folder = panda / "problems/box_panda";
    std::ifstream original(folder / "scene0001.yaml");
    std::stringstream text;
    text << original.rdbuf();
    const std::string robotPart = text.str().substr(0, text.str().find("\nworld:") + 1);
    const auto box = [](const std::string& id, const std::string& position) {
        return "    - id: " + id +
               "\n      primitives:\n        - type: box\n          dimensions: [0.2, 0.2, 0.2]\n"
               "      primitive_poses:\n        - position: " +
               position + "\n          orientation: [0, 0, 0, 1]\n";
    };
    const test::ScratchDir dir;
    const std::filesystem::path scene =
        dir.write("scene.yaml", robotPart + "world:\n  collision_objects:\n" +
                                    box("far", "[4, 0, 0]") + box("near", "[0, 0, 0.45]"));
    RobotSceneSpec spec = vampSpec(panda / "panda.urdf", panda / "panda.srdf");
    spec.scene = {scene, "scene.yaml", {"vamp.cfg", 3}};
    spec.request = {folder / "request0001.yaml", "request0001.yaml", {"vamp.cfg", 4}};
    RobotModels models;
    const RobotProblem problem(spec, models);
    ASSERT_TRUE(problem.checker().inCollision(problem.start())) << "the near box misses the arm";
    EXPECT_FALSE(problem.vampChecker()->isValid(problem.startValues().data()));
    const std::vector<double> start = problem.startValues();
    EXPECT_FALSE(problem.vampChecker()->motionValid(start.data(), start.data()));
}

}  // namespace
}  // namespace bench_mpi
