// Collision and clearance queries between a shifted robot and a fixed world (docs/geometry.md).

#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "bench_mpi/geometry.hpp"
#include "mesh_samples.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

using test::boxObj;
using test::ScratchDir;

Eigen::Isometry3d at(double x, double y, double z) {
    return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

struct Scratch {
    ScratchDir dir;
    Mesh load(const std::string& name, const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
        return Mesh::load(dir.write(name, boxObj(low, high)));
    }
};

TEST(CollisionSceneTest, TwoUnitCubesThreeApartHaveClearanceTwo) {
    Scratch scratch;
    const Mesh robot = scratch.load("robot.obj", {0, 0, 0}, {1, 1, 1});
    const Mesh world = scratch.load("world.obj", {3, 0, 0}, {4, 1, 1});
    const CollisionScene scene(robot, Eigen::Vector3f::Zero(), &world);
    EXPECT_TRUE(scene.hasWorld());
    EXPECT_FALSE(scene.inCollision(at(0, 0, 0)));
    EXPECT_NEAR(scene.clearance(at(0, 0, 0)), 2.0, 1e-12);
    // Moved 1.5 towards the world: overlapping, distance 0.
    EXPECT_TRUE(scene.inCollision(at(2.5, 0, 0)));
    EXPECT_EQ(scene.clearance(at(2.5, 0, 0)), 0.0);
    // Beyond it on the other side.
    EXPECT_FALSE(scene.inCollision(at(6, 0, 0)));
    EXPECT_NEAR(scene.clearance(at(6, 0, 0)), 2.0, 1e-12);
}

// Each format's robot against a cube at x in [3, 4]: the gap is 3 minus the robot's largest x.
TEST(CollisionSceneTest, EachFormatCollidesAndMeasures) {
    Scratch scratch;
    const Mesh world = scratch.load("world.obj", {3, 0, 0}, {4, 1, 1});
    const struct {
        const char* file;
        const char* text;
        double gap;
    } robots[] = {{"cube.obj", test::kCubeObj, 2},
                  {"tetrahedron.stl", test::kTetrahedronStl, 2},
                  {"square.ply", test::kSquarePly, 1}};
    for (const auto& robot : robots) {
        SCOPED_TRACE(robot.file);
        const CollisionScene scene(Mesh::load(scratch.dir.write(robot.file, robot.text)),
                                   Eigen::Vector3f::Zero(), &world);
        EXPECT_FALSE(scene.inCollision(at(0, 0, 0)));
        EXPECT_NEAR(scene.clearance(at(0, 0, 0)), robot.gap, 1e-12);
        EXPECT_TRUE(scene.inCollision(at(robot.gap + 0.5, 0, 0)));
        EXPECT_EQ(scene.clearance(at(robot.gap + 0.5, 0, 0)), 0.0);
    }
}

TEST(CollisionSceneTest, ShiftMovesTheRobotsReferencePoint) {
    Scratch scratch;
    const Mesh robot = scratch.load("robot.obj", {10, 10, 0}, {11, 11, 1});
    const Mesh world = scratch.load("world.obj", {3, -0.5, 0}, {4, 0.5, 1});
    // With the robot's centre as shift, the pose puts the centre at the pose's position.
    const CollisionScene scene(robot, robot.vertexMean(), &world);
    EXPECT_NEAR(scene.clearance(at(0, 0, 0.5)), 2.5, 1e-6);
    EXPECT_TRUE(scene.inCollision(at(3.5, 0, 0.5)));
    // A quarter turn about the reference point keeps the cube where it is.
    const Eigen::Isometry3d turned =
        at(0, 0, 0.5) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
    EXPECT_NEAR(scene.clearance(turned), 2.5, 1e-6);
}

TEST(CollisionSceneTest, RobotInsideAClosedBoxIsNotInCollision) {
    Scratch scratch;
    const Mesh robot = scratch.load("robot.obj", {0, 0, 0}, {1, 1, 1});
    const Mesh world = scratch.load("world.obj", {-5, -5, -5}, {5, 5, 5});
    const CollisionScene scene(robot, Eigen::Vector3f(0.5f, 0.5f, 0.5f), &world);
    EXPECT_FALSE(scene.inCollision(at(0, 0, 0)));
    EXPECT_NEAR(scene.clearance(at(0, 0, 0)), 4.5, 1e-12);
    // Crossing the box's surface at x = 5.
    EXPECT_TRUE(scene.inCollision(at(4.8, 0, 0)));
    EXPECT_EQ(scene.clearance(at(4.8, 0, 0)), 0.0);
}

TEST(CollisionSceneTest, NoWorldMeansNoCollisionAndInfiniteClearance) {
    Scratch scratch;
    const Mesh robot = scratch.load("robot.obj", {0, 0, 0}, {1, 1, 1});
    const CollisionScene scene(robot, Eigen::Vector3f::Zero(), nullptr);
    EXPECT_FALSE(scene.hasWorld());
    EXPECT_FALSE(scene.inCollision(at(0, 0, 0)));
    EXPECT_TRUE(std::isinf(scene.clearance(at(0, 0, 0))));
}

TEST(CollisionSceneTest, MovedSceneStillAnswers) {
    Scratch scratch;
    const Mesh robot = scratch.load("robot.obj", {0, 0, 0}, {1, 1, 1});
    const Mesh world = scratch.load("world.obj", {3, 0, 0}, {4, 1, 1});
    CollisionScene first(robot, Eigen::Vector3f::Zero(), &world);
    CollisionScene second = std::move(first);
    EXPECT_NEAR(second.clearance(at(0, 0, 0)), 2.0, 1e-12);
}

// Several threads querying one scene get the answers one thread gets (CForest and APS do this).
TEST(CollisionSceneTest, ConcurrentQueriesAgree) {
    Scratch scratch;
    const Mesh robot = scratch.load("robot.obj", {0, 0, 0}, {1, 1, 1});
    const Mesh world = scratch.load("world.obj", {3, 0, 0}, {4, 1, 1});
    const CollisionScene scene(robot, Eigen::Vector3f::Zero(), &world);
    constexpr int kQueries = 2000;
    const auto pose = [](int i) { return at(-2 + 8.0 * i / kQueries, 0, 0); };
    std::vector<double> expected(kQueries);
    for (int i = 0; i < kQueries; ++i) expected[i] = scene.clearance(pose(i));
    std::vector<int> mismatches(4, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < kQueries; ++i)
                if (scene.clearance(pose(i)) != expected[i] ||
                    scene.inCollision(pose(i)) != (expected[i] == 0.0))
                    ++mismatches[t];
        });
    for (auto& thread : threads) thread.join();
    for (int t = 0; t < 4; ++t) EXPECT_EQ(mismatches[t], 0);
}

}  // namespace
}  // namespace bench_mpi
