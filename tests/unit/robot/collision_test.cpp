// Collision semantics on hand-made cases (tiny_robot.hpp): contact at a millimetre, the matrix's
// and the SRDF's allowed pairs, one rigid body, the cylinder's [height, radius], and each kind of
// joint moving its link into an obstacle.

#include <gtest/gtest.h>

#include <cmath>

#include "tiny_robot.hpp"

namespace bench_mpi {
namespace {

using test::tinyObject;
using test::tinyScene;

struct Tiny {
    test::TinyRobot files;
    RobotModels models;
    RobotProblem problem;

    explicit Tiny(const std::string& scene) : files(scene), problem(files.spec, models) {}

    RobotConfiguration at(double shoulder, double slide, double spin) const {
        RobotConfiguration configuration = problem.start();
        const double values[] = {shoulder, slide, spin};
        problem.setGroupValues(values, configuration);
        return configuration;
    }
    std::optional<std::string> contact(double shoulder = 0, double slide = 0,
                                       double spin = 0) const {
        return problem.checker().contact(at(shoulder, slide, spin));
    }
};

// The arm's top face is at z = 0.55: a box of side 0.1 centred 0.05 above it touches it.
TEST(TinyCollisions, ABoxOneMillimetreIntoALinkCollidesOneMillimetreAwayDoesNot) {
    const Tiny into(tinyScene(tinyObject("lid", "box", "0.1, 0.1, 0.1", "0.5, 0, 0.599")));
    ASSERT_TRUE(into.contact());
    EXPECT_EQ(*into.contact(), "arm × lid");
    const Tiny away(tinyScene(tinyObject("lid", "box", "0.1, 0.1, 0.1", "0.5, 0, 0.601")));
    EXPECT_FALSE(away.contact());
    EXPECT_GT(away.problem.checker().clearance(away.at(0, 0, 0)), 0.0009);
    EXPECT_LT(away.problem.checker().clearance(away.at(0, 0, 0)), 0.0011);
}

TEST(TinyCollisions, APairTheMatrixAllowsIsNotChecked) {
    const std::string lid = tinyObject("lid", "box", "0.1, 0.1, 0.1", "0.5, 0, 0.599");
    const Tiny allowed(tinyScene(lid,
                                 "  entry_names: [arm, lid]\n"
                                 "  entry_values:\n    - [false, true]\n    - [true, false]\n"));
    EXPECT_FALSE(allowed.contact());
    EXPECT_EQ(allowed.problem.checker().objectPairs().allowed, 1u);
    const Tiny checked(tinyScene(lid,
                                 "  entry_names: [arm, lid]\n"
                                 "  entry_values:\n    - [false, false]\n    - [false, false]\n"));
    EXPECT_EQ(checked.contact().value_or(""), "arm × lid");
    // A default entry allows an object against every link.
    const Tiny byDefault(tinyScene(lid,
                                   "  default_entry_names: [lid]\n"
                                   "  default_entry_values: [true]\n"));
    EXPECT_FALSE(byDefault.contact());
}

// Link pairs: the SRDF's disabled pairs and one rigid body (wheel and cap, joined by a fixed
// joint, overlapping) are not checked, unless the matrix names the pair as checked.
TEST(TinyCollisions, LinkPairsOfTheSrdfAndOfOneRigidBodyAreNotChecked) {
    const std::string far = tinyObject("far", "box", "0.1, 0.1, 0.1", "3, 3, 3");
    const Tiny plain(tinyScene(far));
    EXPECT_FALSE(plain.contact());
    // 6 links with shapes: 15 pairs, 7 disabled by the SRDF, wheel x cap one body.
    EXPECT_EQ(plain.problem.checker().linkPairs().checked, 7u);
    EXPECT_EQ(plain.problem.checker().linkPairs().allowed, 8u);
    const Tiny named(tinyScene(far,
                               "  entry_names: [wheel, cap]\n"
                               "  entry_values:\n    - [false, false]\n    - [false, false]\n"));
    EXPECT_EQ(named.contact().value_or(""), "wheel × cap");
}

// A cylinder's dimensions are [height, radius]: standing along z beside the arm (whose side is
// at y = 0.05), a radius of 0.06 centred at y = 0.1 reaches into it, a radius of 0.04 does not.
TEST(TinyCollisions, ACylindersHeightAndRadiusAreNotSwapped) {
    const Tiny wide(tinyScene(tinyObject("post", "cylinder", "0.04, 0.06", "0.5, 0.1, 0.5")));
    EXPECT_EQ(wide.contact().value_or(""), "arm × post");
    const Tiny thin(tinyScene(tinyObject("post", "cylinder", "0.06, 0.04", "0.5, 0.1, 0.5")));
    EXPECT_FALSE(thin.contact());
    // The URDF's cylinder (radius 0.05, length 0.02 along z) is the wheel, at x = 1.1: a box
    // 0.025 to 0.045 above its centre misses it lying flat and touches it stood up.
    const Tiny above(tinyScene(tinyObject("lid", "box", "0.02, 0.02, 0.02", "1.1, 0, 0.535")));
    EXPECT_FALSE(above.contact(0, 0, 0));
    EXPECT_EQ(above.contact(0, 0, M_PI / 2).value_or(""), "wheel × lid");
}

TEST(TinyCollisions, EachKindOfJointMovesItsLink) {
    // Prismatic: the slider (sphere 0.05 at x = 1 + slide) reaches a ball beside its way.
    const Tiny ball(tinyScene(tinyObject("ball", "sphere", "0.05", "1.3, 0.09, 0.5")));
    EXPECT_FALSE(ball.contact(0, 0, 0));
    EXPECT_EQ(ball.contact(0, 0.3, 0).value_or(""), "slider × ball");
    // Revolute: the arm swept a quarter turn meets a post at (0, 0.5).
    const Tiny post(tinyScene(tinyObject("post", "box", "0.1, 0.1, 0.1", "0, 0.5, 0.5")));
    EXPECT_FALSE(post.contact(0, 0, 0));
    EXPECT_EQ(post.contact(M_PI / 2, 0, 0).value_or(""), "arm × post");
    // Continuous: a full turn more is the same pose.
    const Tiny above(tinyScene(tinyObject("lid", "box", "0.02, 0.02, 0.02", "1.1, 0, 0.535")));
    EXPECT_EQ(above.contact(0, 0, M_PI / 2 + 2 * M_PI).value_or(""), "wheel × lid");
    // Mimic: the finger (box 0.04 at x = 0.2, 0.1 above the arm) turns back by the shoulder's
    // angle, to a world yaw of 0.1. A pin beside its corner (0.028 from its centre, at yaw 0.1 +
    // pi/4) touches it so turned; turned any other way the box reaches less far that way.
    const Eigen::Vector3d finger(0.2 * std::cos(0.7), 0.2 * std::sin(0.7), 0.6);
    const double corner = 0.1 + M_PI / 4;
    const Eigen::Vector3d beside =
        finger + Eigen::Vector3d(std::cos(corner), std::sin(corner), 0) * 0.0323;
    const Tiny pin(tinyScene(
        tinyObject("pin", "sphere", "0.005",
                   std::to_string(beside.x()) + ", " + std::to_string(beside.y()) + ", 0.6")));
    EXPECT_EQ(pin.contact(0.7, 0, 0).value_or(""), "finger × pin");
}

}  // namespace
}  // namespace bench_mpi
