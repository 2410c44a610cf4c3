// Forward kinematics against poses worked out by hand (tiny_robot.hpp), one joint of each kind.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "tiny_robot.hpp"

namespace bench_mpi {
namespace {

Eigen::Matrix3d rotationZ(double angle) {
    return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
Eigen::Matrix3d rotationY(double angle) {
    return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

class TinyKinematics : public ::testing::Test {
  protected:
    test::TinyRobot files;
    std::shared_ptr<const RobotModel> robot = RobotModel::load(files.spec.urdf, files.spec.srdf);

    std::size_t link(const char* name) const { return *robot->linkNamed(name); }
    std::size_t joint(const char* name) const { return *robot->jointNamed(name); }

    std::vector<Eigen::Isometry3d> posesAt(double shoulder, double slide, double spin) const {
        RobotConfiguration configuration = robot->zeroConfiguration();
        configuration.values[joint("shoulder")] = shoulder;
        configuration.values[joint("slide")] = slide;
        configuration.values[joint("spin")] = spin;
        std::vector<Eigen::Isometry3d> poses;
        robot->linkPoses(configuration, poses);
        return poses;
    }
};

TEST_F(TinyKinematics, LinksAndJointsInTreeOrderWithTheirKinds) {
    std::vector<std::string> links, joints;
    for (const RobotLink& l : robot->links()) links.push_back(l.name);
    for (const RobotJoint& j : robot->joints()) joints.push_back(j.name);
    // Siblings by joint name, as urdfdom and MoveIt order them: follow before slide.
    EXPECT_EQ(links, (std::vector<std::string>{"base", "arm", "finger", "slider", "wheel", "cap"}));
    EXPECT_EQ(joints, (std::vector<std::string>{"shoulder", "follow", "slide", "spin", "fix"}));
    EXPECT_EQ(robot->joints()[joint("spin")].type, JointType::Continuous);
    EXPECT_EQ(robot->joints()[joint("slide")].type, JointType::Prismatic);
    EXPECT_EQ(robot->joints()[joint("fix")].type, JointType::Fixed);
    ASSERT_TRUE(robot->joints()[joint("follow")].mimic);
    EXPECT_EQ(robot->joints()[joint("follow")].mimic->leader, joint("shoulder"));
    // A group's variables leave the mimic joint out.
    EXPECT_EQ(robot->group("whole")->variables,
              (std::vector<std::size_t>{joint("shoulder"), joint("slide"), joint("spin")}));
    EXPECT_EQ(robot->group("turn")->variables, (std::vector<std::size_t>{joint("shoulder")}));
    EXPECT_EQ(robot->group("nope"), nullptr);
    // The SRDF's pair of a link the URDF lacks is left out, the others kept.
    EXPECT_EQ(robot->srdfDisabledPairs(), 7u);
    EXPECT_TRUE(robot->rigidlyJoined(link("wheel"), link("cap")));
    EXPECT_FALSE(robot->rigidlyJoined(link("slider"), link("wheel")));
}

TEST_F(TinyKinematics, PosesWorkedOutByHand) {
    const double q1 = 0.7, s = 0.3, q3 = -1.1;
    const std::vector<Eigen::Isometry3d> poses = posesAt(q1, s, q3);
    const auto expectPose = [&](const char* name, const Eigen::Vector3d& position,
                                const Eigen::Matrix3d& rotation) {
        const Eigen::Isometry3d& pose = poses[link(name)];
        EXPECT_LT((pose.translation() - position).norm(), 1e-12) << name;
        EXPECT_LT((pose.linear() - rotation).norm(), 1e-12) << name;
    };
    expectPose("base", Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    // Revolute: turned about z at the joint's origin.
    expectPose("arm", {0, 0, 0.5}, rotationZ(q1));
    // Prismatic: slid along the arm's x, from the joint's origin 1 m out.
    expectPose("slider", {std::cos(q1) * (1 + s), std::sin(q1) * (1 + s), 0.5}, rotationZ(q1));
    // Continuous: turned about y, 0.1 further out.
    const Eigen::Vector3d wheel{std::cos(q1) * (1.1 + s), std::sin(q1) * (1.1 + s), 0.5};
    expectPose("wheel", wheel, rotationZ(q1) * rotationY(q3));
    // Fixed with rpy: yaw pi/2 after the wheel's turn.
    expectPose("cap", wheel, rotationZ(q1) * rotationY(q3) * rotationZ(M_PI / 2));
    // Mimic: -shoulder + 0.1, so the finger's yaw in the world stays 0.1.
    expectPose("finger", {0.2 * std::cos(q1), 0.2 * std::sin(q1), 0.6}, rotationZ(0.1));
}

TEST_F(TinyKinematics, ContinuousJointsTurnFullCircles) {
    const auto once = posesAt(0.2, 0.1, 0.5);
    const auto twice = posesAt(0.2, 0.1, 0.5 + 4 * M_PI);
    EXPECT_LT((once[link("wheel")].matrix() - twice[link("wheel")].matrix()).norm(), 1e-9);
}

TEST_F(TinyKinematics, TheRootTakesTheVirtualJointsTransform) {
    RobotConfiguration configuration = robot->zeroConfiguration();
    configuration.root.translation() = Eigen::Vector3d(1, 2, 3);
    std::vector<Eigen::Isometry3d> poses;
    robot->linkPoses(configuration, poses);
    EXPECT_LT((poses[link("arm")].translation() - Eigen::Vector3d(1, 2, 3.5)).norm(), 1e-12);
}

// The Panda's flange (panda_link8) at the SRDF's `ready` state, from its Denavit-Hartenberg
// parameters (Franka's datasheet, modified DH) multiplied out independently of the URDF.
TEST(PandaKinematics, FlangeAtReadyMatchesTheDhParameters) {
    BENCH_MPI_REQUIRE_MBM_PANDA(panda);
    const JobFile urdf{panda / "panda.urdf", "panda.urdf", {"panda.cfg", 1}};
    const JobFile srdf{panda / "panda.srdf", "panda.srdf", {"panda.cfg", 2}};
    const std::shared_ptr<const RobotModel> robot = RobotModel::load(urdf, srdf);
    RobotConfiguration configuration = robot->zeroConfiguration();
    const std::vector<double> ready{0, -0.785, 0, -2.356, 0, 1.571, 0.785};
    for (std::size_t i = 0; i < ready.size(); ++i)
        configuration.values[*robot->jointNamed("panda_joint" + std::to_string(i + 1))] = ready[i];
    std::vector<Eigen::Isometry3d> poses;
    robot->linkPoses(configuration, poses);

    // Modified DH (Craig): T = RotX(alpha) TransX(a) RotZ(theta) TransZ(d), per joint.
    const double a[] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0};
    const double d[] = {0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107};
    const double alpha[] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2, 0};
    Eigen::Isometry3d dh = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 8; ++i) {
        const double theta = i < 7 ? ready[i] : 0;
        dh = dh * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()) *
             Eigen::Translation3d(a[i], 0, 0) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
             Eigen::Translation3d(0, 0, d[i]);
    }
    const Eigen::Isometry3d& flange = poses[*robot->linkNamed("panda_link8")];
    EXPECT_LT((flange.translation() - dh.translation()).norm(), 1e-6);
    EXPECT_LT((flange.linear() - dh.linear()).norm(), 1e-6);
}

// Every link's world pose at random states, against tests/support/urdf_fk_oracle.py (numpy and
// xml.etree, no code shared with bench_mpi): the project's arm (prismatic, continuous and mimic
// joints, a split fixed link) and, when present, the Panda.
void expectOracleAgrees(const std::filesystem::path& urdfPath,
                        const std::filesystem::path& srdfPath, unsigned seed) {
    const JobFile urdf{urdfPath, urdfPath.filename().string(), {"oracle.cfg", 1}};
    const JobFile srdf{srdfPath, srdfPath.filename().string(), {"oracle.cfg", 2}};
    const std::shared_ptr<const RobotModel> robot = RobotModel::load(urdf, srdf);
    std::mt19937 random(seed);
    std::vector<RobotConfiguration> states;
    std::string json = "[";
    for (int s = 0; s < 5; ++s) {
        RobotConfiguration state = robot->zeroConfiguration();
        std::string values;
        for (std::size_t j = 0; j < robot->joints().size(); ++j) {
            const RobotJoint& joint = robot->joints()[j];
            if (!joint.hasValue() || joint.mimic) continue;
            // Continuous joints beyond a full turn; the others within their limits.
            std::uniform_real_distribution<double> pick(joint.isBounded() ? joint.lower : -7,
                                                        joint.isBounded() ? joint.upper : 7);
            state.values[j] = pick(random);
            char text[64];
            std::snprintf(text, sizeof text, "%.17g", state.values[j]);
            values += (values.empty() ? "\"" : ", \"") + joint.name + "\": " + text;
        }
        json += (s ? ", {" : "{") + values + "}";
        states.push_back(state);
    }
    json += "]";
    const std::string command = "/usr/bin/python3 '" +
                                (test::sourceDir() / "tests/support/urdf_fk_oracle.py").string() +
                                "' '" + urdfPath.string() + "' '" + json + "'";
    FILE* oracle = popen(command.c_str(), "r");
    ASSERT_NE(oracle, nullptr);
    std::string output;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, oracle)) output.append(buffer, n);
    ASSERT_EQ(pclose(oracle), 0) << command;

    std::istringstream lines(output);
    int state = -1;
    std::size_t compared = 0;
    std::vector<Eigen::Isometry3d> poses;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string kind, name;
        words >> kind >> name;
        if (kind == "state") {
            state = std::stoi(name);
            robot->linkPoses(states.at(static_cast<std::size_t>(state)), poses);
        }
        if (kind != "link") continue;
        double v[12];
        for (double& value : v) words >> value;
        const Eigen::Isometry3d& pose = poses.at(*robot->linkNamed(name));
        Eigen::Matrix3d rotation;
        rotation << v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11];
        EXPECT_LT((pose.translation() - Eigen::Vector3d(v[0], v[1], v[2])).norm(), 1e-9)
            << "state " << state << " " << name;
        EXPECT_LT((pose.linear() - rotation).norm(), 1e-9) << "state " << state << " " << name;
        ++compared;
    }
    EXPECT_EQ(compared, 5 * robot->links().size());
}

TEST(OracleKinematics, TheArmAgreesWithTheNumpyOracle) {
    const std::filesystem::path arm = test::sourceDir() / "jobs/robots/bench_arm";
    expectOracleAgrees(arm / "bench_arm.urdf", arm / "bench_arm.srdf", 7);
}

TEST(OracleKinematics, ThePandaAgreesWithTheNumpyOracle) {
    BENCH_MPI_REQUIRE_MBM_PANDA(panda);
    expectOracleAgrees(panda / "panda.urdf", panda / "panda.srdf", 11);
}

}  // namespace
}  // namespace bench_mpi
