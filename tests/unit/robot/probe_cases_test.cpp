// The probe robot's cases and broken inputs (tests/data/robots/README.md): every expected answer
// worked out by hand and confirmed by a sampled-distance oracle, none by bench_mpi.

#include <gtest/gtest.h>

#include <cstdio>

#include "bench_mpi/robot.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

std::filesystem::path probeDir() { return test::sourceDir() / "tests/data/robots/probe"; }

JobFile fileAt(const std::filesystem::path& path, int cfgLine) {
    return JobFile{path, path.filename().string(), {"probe.cfg", cfgLine}};
}

RobotSceneSpec probeSpec(const std::string& scene, const std::string& request,
                         const std::string& urdf = "probe.urdf",
                         const std::string& srdf = "probe.srdf") {
    RobotSceneSpec spec;
    spec.urdf = fileAt(probeDir() / urdf, 2);
    spec.srdf = fileAt(probeDir() / srdf, 3);
    spec.scene = fileAt(probeDir() / scene, 4);
    spec.request = fileAt(probeDir() / request, 5);
    return spec;
}

std::string caseFile(const char* kind, int number) {
    char name[32];
    std::snprintf(name, sizeof name, "cases/%s%04d.yaml", kind, number);
    return name;
}

// "valid", or why not, with a pair's links in a fixed order (pairs have no order).
std::string verdict(const std::optional<std::string>& why) {
    if (!why) return "valid";
    const std::string separator = " × ";
    const std::size_t at = why->find(separator);
    if (at == std::string::npos) return *why;
    const std::string a = why->substr(0, at), b = why->substr(at + separator.size());
    return a < b ? a + separator + b : b + separator + a;
}

TEST(ProbeCases, EachStartAndGoalIsWhatTheTableSays) {
    const char* const expected[] = {"probe_box × turner",
                                    "valid",
                                    "probe_box × tip",
                                    "valid",
                                    "valid",
                                    "valid",
                                    "left_pad × turner",
                                    "valid",
                                    "left_pad × turner",
                                    "tip × turner",
                                    "mimic_box × right_pad",
                                    "valid",
                                    "probe_box × tip",
                                    "probe_box × turner",
                                    "valid",
                                    "valid",
                                    "",
                                    "probe_box × turner",
                                    "ball × turner",
                                    "valid"};
    RobotModels models;
    for (int number = 1; number <= 20; ++number) {
        SCOPED_TRACE("case " + std::to_string(number));
        const RobotProblem problem(
            probeSpec(caseFile("scene", number), caseFile("request", number)), models);
        const std::string start = verdict(problem.whyInvalid(problem.start()));
        if (number == 17)
            EXPECT_NE(start.find("slider_joint = 0.50002 is outside its limits [0, 0.5]"),
                      std::string::npos)
                << start;
        else
            EXPECT_EQ(start, expected[number - 1]);
        // The goal is `back` (s 0, t pi) with tolerances 0.001 (none in case 18): the middle of
        // its box, with the pads as the start has them.
        const RobotProblem::GoalBox& box = problem.goals().at(0);
        EXPECT_EQ(box.isPoint(), number == 18);
        std::vector<double> middle(box.low.size());
        for (std::size_t v = 0; v < middle.size(); ++v) middle[v] = (box.low[v] + box.high[v]) / 2;
        RobotConfiguration goal = problem.start();
        problem.setGroupValues(middle.data(), goal);
        EXPECT_EQ(verdict(problem.whyInvalid(goal)), number == 10 ? "tip × turner" : "valid");
    }
}

TEST(ProbeCases, TheCheckedPairs) {
    RobotModels models;
    const RobotProblem problem(probeSpec(caseFile("scene", 2), caseFile("request", 2)), models);
    // left_pad/right_pad x turner/tip; tip x turner is one rigid body.
    EXPECT_EQ(problem.checker().linkPairs().checked, 4u);
    EXPECT_EQ(problem.group().variables.size(), 2u);
}

// Each broken file, at the line the README gives (or at the cfg line of a missing file).
TEST(ProbeCases, BrokenInputsAreErrorsAtTheirFileAndLine) {
    struct Broken {
        RobotSceneSpec spec;
        std::string where, message;
    };
    const std::string scene = caseFile("scene", 2), request = caseFile("request", 2);
    const std::vector<Broken> cases = {
        {probeSpec(scene, request, "no_such.urdf"), "probe.cfg:2", "cannot read the URDF"},
        {probeSpec(scene, request, "probe.urdf", "no_such.srdf"), "probe.cfg:3",
         "cannot read the SRDF"},
        {probeSpec("no_such.yaml", request), "probe.cfg:4", "cannot read the planning scene"},
        {probeSpec(scene, "no_such.yaml"), "probe.cfg:5", "cannot read the motion plan request"},
        {probeSpec(scene, request, "bad_missing_mesh.urdf"), "bad_missing_mesh.urdf:28",
         "does not resolve"},
        {probeSpec(scene, request, "bad_package.urdf"), "bad_package.urdf:28", "does not resolve"},
        {probeSpec(scene, request, "bad_xml.urdf"), "bad_xml.urdf:12", "malformed XML"},
        {probeSpec(scene, request, "probe.urdf", "bad_xml.srdf"), "bad_xml.srdf:7",
         "malformed XML"},
        {probeSpec(scene, request, "probe.urdf", "bad_chain.srdf"), "bad_chain.srdf:5",
         "has no link no_such_link"},
        {probeSpec(scene, request, "probe.urdf", "bad_state_joint.srdf"), "bad_state_joint.srdf:13",
         "has no joint elbow_joint"},
        {probeSpec(scene, "bad/unknown_group.request.yaml"), "unknown_group.request.yaml:1",
         "defines no group arm"},
        {probeSpec(scene, "bad/unknown_joint_state.request.yaml"),
         "unknown_joint_state.request.yaml:4", "has no joint elbow_joint"},
        {probeSpec("bad/unknown_joint_state.scene.yaml", request),
         "unknown_joint_state.scene.yaml:5", "has no joint elbow_joint"},
        {probeSpec(scene, "bad/unknown_joint_goal.request.yaml"),
         "unknown_joint_goal.request.yaml:25", "has no joint elbow_joint"},
        {probeSpec(scene, "bad/goal_outside_limits.request.yaml"),
         "goal_outside_limits.request.yaml:15", "is outside its limits [0, 0.5]"},
        {probeSpec("bad/unknown_primitive.scene.yaml", request), "unknown_primitive.scene.yaml:31",
         "unknown primitive type 'torus'"},
        {probeSpec("bad/box_two_dimensions.scene.yaml", request),
         "box_two_dimensions.scene.yaml:32", "a box has 3 dimensions"},
        {probeSpec("bad/cylinder_one_dimension.scene.yaml", request),
         "cylinder_one_dimension.scene.yaml:32", "a cylinder has 2 dimensions"},
        {probeSpec("bad/poses_fewer_than_primitives.scene.yaml", request),
         "poses_fewer_than_primitives.scene.yaml:29", "has 2 primitives and 1 primitive_poses"},
        {probeSpec("bad/malformed.scene.yaml", request), "malformed.scene.yaml:15",
         "malformed YAML"},
        {probeSpec(scene, "bad/malformed.request.yaml"), "malformed.request.yaml:5",
         "malformed YAML"},
    };
    for (const Broken& broken : cases) {
        RobotModels models;
        try {
            const RobotProblem problem(broken.spec, models);
            ADD_FAILURE() << broken.where << ": no error";
        } catch (const JobError& e) {
            const std::string error = e.what();
            EXPECT_EQ(error.substr(0, broken.where.size() + 2), broken.where + ": ") << error;
            EXPECT_NE(error.find(broken.message), std::string::npos) << error;
        }
    }
}

// The state of a request that names a joint its URDF dropped passes when the job ignores it.
TEST(ProbeCases, IgnoredJointsAreLeftOutOfStates) {
    RobotSceneSpec spec = probeSpec(caseFile("scene", 2), "bad/unknown_joint_state.request.yaml");
    spec.ignoredJoints = {"elbow_joint"};
    RobotModels models;
    const RobotProblem problem(spec, models);
    EXPECT_EQ(problem.request().start.ignoredJoints, std::vector<std::string>{"elbow_joint"});
    spec.ignoredJoints = {"turn_joint"};
    spec.ignoredJointsAt = {"probe.cfg", 9};
    try {
        const RobotProblem named(spec, models);
        ADD_FAILURE() << "a joint of the robot ignored";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()).substr(0, 11), "probe.cfg:9") << e.what();
    }
}

}  // namespace
}  // namespace bench_mpi
