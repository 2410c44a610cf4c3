// Mesh loading: OMPL.app's vertex lists and robot reference points (docs/geometry.md), the common
// file formats, and the errors a user sees.

#include <gtest/gtest.h>

#include "bench_mpi/geometry.hpp"
#include "mesh_samples.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

using test::kCubeObj;
using test::kSquarePly;
using test::kTetrahedronStl;
using test::ScratchDir;

TEST(MeshTest, LoadsObjCube) {
    ScratchDir dir;
    const Mesh cube = Mesh::load(dir.write("cube.obj", kCubeObj));
    EXPECT_EQ(cube.triangleCount(), 12u);
    EXPECT_EQ(cube.triangleCorners().size(), 36u);
    const Eigen::AlignedBox3f box = cube.bounds();
    EXPECT_TRUE(box.min().isApprox(Eigen::Vector3f(0, 0, 0)));
    EXPECT_TRUE(box.max().isApprox(Eigen::Vector3f(1, 1, 1)));
    EXPECT_EQ(cube.file(), dir.path() / "cube.obj");
}

TEST(MeshTest, LoadsAsciiStlTetrahedron) {
    ScratchDir dir;
    const Mesh tetrahedron = Mesh::load(dir.write("tetrahedron.stl", kTetrahedronStl));
    EXPECT_EQ(tetrahedron.triangleCount(), 4u);
    EXPECT_TRUE(tetrahedron.bounds().max().isApprox(Eigen::Vector3f(1, 1, 1)));
}

TEST(MeshTest, LoadsPlyAndTriangulatesQuads) {
    ScratchDir dir;
    const Mesh square = Mesh::load(dir.write("square.ply", kSquarePly));
    EXPECT_EQ(square.triangleCount(), 3u);
    EXPECT_TRUE(square.bounds().max().isApprox(Eigen::Vector3f(2, 3, 0)));
}

TEST(MeshTest, VertexMeanIsTheMeanOfTheVertexList) {
    ScratchDir dir;
    const Mesh cube = Mesh::load(dir.write("cube.obj", kCubeObj));
    EXPECT_TRUE(cube.vertexMean().isApprox(Eigen::Vector3f(0.5f, 0.5f, 0.5f)));
}

TEST(MeshTest, MissingFileIsAMeshError) {
    ScratchDir dir;
    try {
        Mesh::load(dir.path() / "nowhere.dae");
        FAIL() << "no error";
    } catch (const MeshError& error) {
        EXPECT_EQ(error.file(), dir.path() / "nowhere.dae");
        EXPECT_EQ(error.problem(), "file not found");
        EXPECT_NE(std::string(error.what()).find("nowhere.dae"), std::string::npos);
    }
}

TEST(MeshTest, GarbageFileIsAMeshError) {
    ScratchDir dir;
    const auto file = dir.write("garbage.dae", "this is not a COLLADA document\n\x01\x02\x03");
    try {
        Mesh::load(file);
        FAIL() << "no error";
    } catch (const MeshError& error) {
        EXPECT_EQ(error.file(), file);
        EXPECT_FALSE(error.problem().empty());
    }
}

TEST(MeshTest, FileWithoutTrianglesIsAMeshError) {
    ScratchDir dir;
    // Only a line: assimp reads it, but there is nothing to collide with.
    const auto file = dir.write("line.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
    try {
        Mesh::load(file);
        FAIL() << "no error";
    } catch (const MeshError& error) {
        EXPECT_EQ(error.problem(), "the file holds no triangles");
    }
}

// Spec 8.3: Easy_robot.dae keeps its line mesh and its duplicated corners.
TEST(MeshTest, EasyRobotMatchesOmplApp) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const Mesh robot = Mesh::load(problems / "3D/Easy_robot.dae");
    EXPECT_EQ(robot.vertices().size(), 112u);
    EXPECT_EQ(robot.triangleCount(), 56u);
    const Eigen::Vector3f mean = robot.vertexMean();
    EXPECT_NEAR(mean.x(), 270.404297, 1e-4);
    EXPECT_NEAR(mean.y(), 160.65625, 1e-4);
    EXPECT_NEAR(mean.z(), -297.823425, 1e-4);
    // Summing in double would give z = -297.823662: the float sum is what OMPL.app uses.
    EXPECT_GT(std::abs(mean.z() - -297.823662f), 1e-4);
    const Eigen::AlignedBox3f box = robot.bounds();
    EXPECT_NEAR(box.min().x(), 251.123291, 1e-4);
    EXPECT_NEAR(box.max().z(), -274.156769, 1e-4);
}

// Spec 8.3: the environment's vertex box is exactly Easy.cfg's volume.
TEST(MeshTest, EasyEnvironmentBoxIsTheCfgVolume) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const Mesh world = Mesh::load(problems / "3D/Easy_env.dae");
    EXPECT_EQ(world.vertices().size(), 390u);
    EXPECT_EQ(world.triangleCount(), 176u);
    const Eigen::AlignedBox3f box = world.bounds();
    EXPECT_NEAR(box.min().x(), 14.4604492188, 1e-9);
    EXPECT_NEAR(box.min().y(), -24.25, 1e-9);
    EXPECT_NEAR(box.min().z(), -504.855102539, 1e-9);
    EXPECT_NEAR(box.max().x(), 457.960449219, 1e-9);
    EXPECT_NEAR(box.max().y(), 321.25, 1e-9);
    EXPECT_NEAR(box.max().z(), -72.8550872803, 1e-9);
}

TEST(MeshTest, MazeCarMatchesOmplApp) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const Mesh robot = Mesh::load(problems / "2D/car2_planar_robot.dae");
    EXPECT_EQ(robot.vertices().size(), 80u);
    EXPECT_EQ(robot.triangleCount(), 40u);
    const Eigen::Vector3f mean = robot.vertexMean();
    EXPECT_NEAR(mean.x(), 0.0100001572, 1e-9);
    EXPECT_NEAR(mean.y(), -0.150000006, 1e-9);
    EXPECT_NEAR(mean.z(), 3.93701148, 1e-6);
    const Mesh world = Mesh::load(problems / "2D/Maze_planar_env.dae");
    EXPECT_EQ(world.vertices().size(), 3028u);
    EXPECT_EQ(world.triangleCount(), 1892u);
}

// Spec 8.2's table, for the robots shipped in the shared folder (full 3D means; the 2D
// problems then drop z).
TEST(MeshTest, RobotCentresMatchOmplApp) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    struct Centre {
        const char* file;
        double x, y, z;
        bool planar;  // the table gives only x and y
    };
    const Centre centres[] = {
        {"2D/car1_planar_robot.dae", 0.0249997806, 0, 3.93701124, false},
        {"2D/car2_planar_robot.dae", 0.0100001572, -0.150000006, 3.93701148, false},
        {"2D/Barriers_easy_robot.dae", 35.202652, -169.415878, 0, true},
        {"2D/UniqueSolutionMaze_robot.dae", -43.9540634, -42.7485886, 0, true},
        {"2D/hook_planar_robot.dae", -0.908448637, -0.240470693, 0, true},
        {"2D/StraightC_planar_robot.dae", 0.0943866298, -0.36100179, 0, true},
        {"3D/Easy_robot.dae", 270.404297, 160.65625, -297.823425, false},
        {"3D/Twistycool_robot.dae", 270.404297, 160.65625, -297.823425, false},
        {"3D/Twistycooler_robot.dae", 257.813141, 170.729172, -287.989807, false},
        {"3D/bugtrap_robot.dae", 17.1813622, 0.894111812, -4.61829996, false},
        {"3D/cubicles_robot.dae", -4.95801163, -40.6201134, 70.5650101, false},
        {"3D/blimp.dae", 16.1248684, -22.0440884, 22.9061832, false},
        {"3D/quadrotor.dae", 0.362085074, -0.0992225185, 15.7054634, false},
    };
    for (const Centre& expected : centres) {
        SCOPED_TRACE(expected.file);
        const Eigen::Vector3f mean = Mesh::load(problems / expected.file).vertexMean();
        // The table prints 9 significant digits of single-precision values.
        const auto tolerance = [](double v) { return std::max(1e-6, std::abs(v) * 1e-7); };
        EXPECT_NEAR(mean.x(), expected.x, tolerance(expected.x));
        EXPECT_NEAR(mean.y(), expected.y, tolerance(expected.y));
        if (!expected.planar) {
            EXPECT_NEAR(mean.z(), expected.z, tolerance(expected.z));
        }
    }
}

}  // namespace
}  // namespace bench_mpi
