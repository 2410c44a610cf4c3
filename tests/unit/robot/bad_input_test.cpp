// Every bad input of a robot problem is a JobError at the file and line of what is wrong.

#include <gtest/gtest.h>

#include <regex>

#include "tiny_robot.hpp"

namespace bench_mpi {
namespace {

using test::tinyObject;
using test::tinyScene;

// The problem's files, with one of them replaced or changed.
struct Case {
    test::TinyRobot files;

    Case() = default;
    Case(const std::string& scene, const std::string& request = test::kTinyRequest)
        : files(scene, request) {}

    // The JobError building the problem throws: "where: message".
    std::string error() const {
        RobotModels models;
        try {
            RobotProblem problem(files.spec, models);
        } catch (const JobError& e) {
            return e.what();
        }
        return "no error";
    }
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The 1-based line of `text` in the file's text.
int lineOf(const std::string& file, const std::string& text) {
    const std::size_t at = file.find(text);
    EXPECT_NE(at, std::string::npos) << text;
    return 1 + static_cast<int>(std::count(file.begin(), file.begin() + at, '\n'));
}

#define EXPECT_ERROR(kase, where, message)                                                   \
    do {                                                                                     \
        const std::string error = (kase).error();                                            \
        EXPECT_EQ(error.substr(0, std::string(where).size() + 2), std::string(where) + ": ") \
            << error;                                                                        \
        EXPECT_NE(error.find(message), std::string::npos) << error;                          \
    } while (false)

TEST(RobotBadInput, AMissingOrUnreadableFileIsAnErrorAtItsCfgLine) {
    Case missing;
    missing.files.spec.urdf.path = missing.files.dir.path() / "nope.urdf";
    EXPECT_ERROR(missing, "tiny.cfg:2", "cannot read the URDF 'tiny.urdf'");
    Case folder;
    folder.files.spec.srdf.path = folder.files.dir.path();
    EXPECT_ERROR(folder, "tiny.cfg:3", "it is a folder");
    Case scene;
    scene.files.spec.scene.path = scene.files.dir.path() / "nope.yaml";
    EXPECT_ERROR(scene, "tiny.cfg:4", "cannot read the planning scene");
    Case request;
    request.files.spec.request.path = request.files.dir.path() / "nope.yaml";
    EXPECT_ERROR(request, "tiny.cfg:5", "cannot read the motion plan request");
}

TEST(RobotBadInput, MalformedXmlAndAUrdfUrdfdomRefusesAreErrorsAtTheirLine) {
    Case xml;
    const std::string broken = replaced(test::kTinyUrdf, "</link>", "</lnk>");
    xml.files.spec.urdf = xml.files.file("tiny.urdf", broken, 2);
    // tinyxml2 names the element left open, at its line.
    EXPECT_ERROR(xml, "tiny.urdf:" + std::to_string(lineOf(broken, "<link name=\"base\">")),
                 "malformed XML");
    Case srdf;
    srdf.files.spec.srdf = srdf.files.file("tiny.srdf", "<robot><group name='a'>\n</robot>", 3);
    EXPECT_ERROR(srdf, "tiny.srdf:1", "malformed XML");
    Case urdfdom;
    const std::string unlinked =
        replaced(test::kTinyUrdf, "<child link=\"slider\"/>", "<child link=\"nowhere\"/>");
    urdfdom.files.spec.urdf = urdfdom.files.file("tiny.urdf", unlinked, 2);
    EXPECT_ERROR(urdfdom, "tiny.urdf:" + std::to_string(lineOf(unlinked, "<joint name=\"slide\"")),
                 "urdfdom cannot read the URDF");
}

TEST(RobotBadInput, AMeshThatIsMissingOrWhosePackageDoesNotResolve) {
    const std::string meshed = replaced(test::kTinyUrdf, "<sphere radius=\"0.05\"/>",
                                        "<mesh filename=\"package://parts/slider.stl\"/>");
    Case package;
    package.files.spec.urdf = package.files.file("tiny.urdf", meshed, 2);
    const std::string line = std::to_string(lineOf(meshed, "package://parts"));
    EXPECT_ERROR(package, "tiny.urdf:" + line, "'package://parts/slider.stl' does not resolve");
    // With the package's folder beside the URDF, the file itself is missing.
    std::filesystem::create_directory(package.files.dir.path() / "parts");
    EXPECT_ERROR(package, "tiny.urdf:" + line, "does not resolve");
    package.files.dir.write("parts/slider.stl", "not an STL file\n");
    EXPECT_ERROR(package, "tiny.urdf:" + line, "cannot load mesh 'package://parts/slider.stl'");
}

TEST(RobotBadInput, AGroupTheSrdfDoesNotDefine) {
    const Case request(tinyScene(tinyObject("far", "box", "0.1, 0.1, 0.1", "3, 3, 3")),
                       replaced(test::kTinyRequest, "group_name: whole", "group_name: legs"));
    EXPECT_ERROR(request, "request0001.yaml:1", "defines no group legs; it defines whole, turn");
    Case job;
    job.files.spec.group = Setting{"group", "arms", {"tiny.cfg", 7}};
    EXPECT_ERROR(job, "tiny.cfg:7", "defines no group arms");
}

TEST(RobotBadInput, AJointTheRobotLacksInAConstraintOrTheJobsStartOrGoal) {
    const std::string request =
        replaced(test::kTinyRequest, "joint_name: slide", "joint_name: elbow");
    const Case constraint(tinyScene(tinyObject("far", "box", "0.1, 0.1, 0.1", "3, 3, 3")), request);
    EXPECT_ERROR(constraint, "request0001.yaml:" + std::to_string(lineOf(request, "elbow")),
                 "the robot tiny has no joint elbow");
    Case start;
    start.files.spec.start = JointTarget{"", {{"elbow", 0.1}}, {}, {"tiny.cfg", 8}};
    EXPECT_ERROR(start, "tiny.cfg:8", "the robot tiny has no joint elbow");
    Case goal;
    goal.files.spec.goal = JointTarget{"", {}, {0.1, 0.2}, {"tiny.cfg", 9}};
    EXPECT_ERROR(goal, "tiny.cfg:9", "2 values, but group whole has 3 variables");
    Case state;
    state.files.spec.start = JointTarget{"seated", {}, {}, {"tiny.cfg", 8}};
    EXPECT_ERROR(state, "tiny.cfg:8",
                 "group whole has no group state seated in the SRDF; it has home");
}

TEST(RobotBadInput, AGoalOutsideTheJointLimits) {
    const std::string request = replaced(test::kTinyRequest, "position: 0.2", "position: 0.7");
    const Case beyond(tinyScene(tinyObject("far", "box", "0.1, 0.1, 0.1", "3, 3, 3")), request);
    EXPECT_ERROR(beyond, "request0001.yaml:" + std::to_string(lineOf(request, "joint_name: slide")),
                 "the goal's slide = 0.7 is outside its limits [0, 0.5]");
    // Within 1e-5 of a limit is at the limit (URDFs round theirs).
    const Case rounded(tinyScene(tinyObject("far", "box", "0.1, 0.1, 0.1", "3, 3, 3")),
                       replaced(test::kTinyRequest, "position: 0.2", "position: 0.500004"));
    EXPECT_EQ(rounded.error(), "no error");
    Case job;
    job.files.spec.goal = JointTarget{"", {{"shoulder", 3.5}}, {}, {"tiny.cfg", 9}};
    EXPECT_ERROR(job, "tiny.cfg:9", "the goal's shoulder = 3.5 is outside its limits [-3, 3]");
}

TEST(RobotBadInput, AnUnknownPrimitiveOrAWrongNumberOfDimensions) {
    const std::string torus = tinyScene(tinyObject("ring", "torus", "1, 2", "0, 0, 3"));
    EXPECT_ERROR(Case(torus), "scene0001.yaml:" + std::to_string(lineOf(torus, "torus")),
                 "unknown primitive type 'torus'");
    const std::string flat = tinyScene(tinyObject("slab", "box", "1, 2", "0, 0, 3"));
    EXPECT_ERROR(Case(flat), "scene0001.yaml:" + std::to_string(lineOf(flat, "[1, 2]")),
                 "a box has 3 dimensions [x, y, z], the full side lengths, not 2");
    const std::string cylinder = tinyScene(tinyObject("can", "cylinder", "1", "0, 0, 3"));
    EXPECT_ERROR(Case(cylinder), "scene0001.yaml:" + std::to_string(lineOf(cylinder, "[1]")),
                 "a cylinder has 2 dimensions [height, radius], not 1");
}

TEST(RobotBadInput, MalformedYamlAndMatrices) {
    const std::string scene = "world:\n  collision_objects: [\n    - id: x\n";
    EXPECT_ERROR(Case(scene), "scene0001.yaml:3", "malformed YAML");
    const std::string matrix =
        tinyScene(tinyObject("far", "box", "0.1, 0.1, 0.1", "3, 3, 3"),
                  "  entry_names: [arm, far]\n  entry_values:\n    - [false, true]\n");
    EXPECT_ERROR(Case(matrix),
                 "scene0001.yaml:" + std::to_string(lineOf(matrix, "- [false, true]")),
                 "2 entry names and 1 rows");
    const std::string request =
        replaced(test::kTinyRequest, "allowed_planning_time",
                 "  - position_constraints:\n      - link_name: arm\nallowed_planning_time");
    EXPECT_ERROR(Case(tinyScene(tinyObject("far", "box", "0.1, 0.1, 0.1", "3, 3, 3")), request),
                 "request0001.yaml:" + std::to_string(lineOf(request, "- link_name")),
                 "bench_mpi plans for joint constraints only");
}

}  // namespace
}  // namespace bench_mpi
