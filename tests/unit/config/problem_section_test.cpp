// [problem]: kinds, poses, meshes, bounds, objective, state space, context keys.

#include <gtest/gtest.h>

#include "job_text.hpp"

namespace bench_mpi::test {
namespace {

const std::string kAt = "/jobs/study/job.cfg:";

TEST(ProblemKind, IsSE2WithPlanarPosesOnly) {
    const ProblemSpec problem = parseProblem("");
    EXPECT_EQ(problem.kind, ProblemKind::SE2);
    EXPECT_EQ(problem.start.x, 1);
    EXPECT_EQ(problem.start.y, 2);
    EXPECT_EQ(problem.start.theta, 0);
    EXPECT_EQ(problem.goal.x, 3);
    EXPECT_EQ(problem.goal.y, 4);
    EXPECT_EQ(problem.goal.theta, 0.5);
    EXPECT_EQ(problem.start.where.line, 3);
    EXPECT_EQ(problem.goal.where.line, 6);
    EXPECT_EQ(problem.stateSpace, StateSpaceKind::SE2);
}

TEST(ProblemKind, IsSE3WithAllSpatialKeys) {
    const ProblemSpec problem = parseProblem(kSE3Pose);
    EXPECT_EQ(problem.kind, ProblemKind::SE3);
    EXPECT_EQ(problem.start.z, 3);
    EXPECT_EQ(problem.start.theta, 0.5);
    EXPECT_EQ(problem.start.axisZ, 1);
    EXPECT_EQ(problem.goal.x, 4);
    EXPECT_EQ(problem.goal.z, 6);
    EXPECT_EQ(problem.goal.theta, 1.5);
    EXPECT_EQ(problem.goal.axisX, 1);
    EXPECT_EQ(problem.goal.axisZ, 0);
    EXPECT_EQ(problem.start.where.line, 2);
    EXPECT_EQ(problem.goal.where.line, 9);
}

TEST(ProblemKind, NamesTheMissingSE2Keys) {
    EXPECT_EQ(parseError(problemJob("", {"start.theta", "goal.y"})),
              kAt +
                  "1: missing start.theta, goal.y: an SE2 problem needs x, y and theta for both "
                  "start and goal (an SE3 one also z, axis.x, axis.y and axis.z)");
}

TEST(ProblemKind, NamesTheMissingSE3KeysOnceAZOrAxisKeyIsGiven) {
    EXPECT_EQ(parseError(problemJob("goal.axis.y = 1\nstart.z = 3\n")),
              kAt +
                  "1: missing start.axis.x, start.axis.y, start.axis.z, goal.z, goal.axis.x, "
                  "goal.axis.z: goal.axis.y (line 2) makes this an SE3 problem, which needs x, "
                  "y, z, axis.x, axis.y, axis.z and theta for both start and goal");
}

TEST(ProblemKind, ReportsMissingKeysAtTheWholeFileWithoutAProblemSection) {
    EXPECT_EQ(parseError(kBenchmark + kPlanner),
              "/jobs/study/job.cfg: missing robot: give the robot's mesh file");
}

TEST(Pose, RejectsAZeroRotationAxis) {
    std::string pose = kSE3Pose;
    pose.replace(pose.find("goal.axis.x = 1"), 15, "goal.axis.x = 0");
    EXPECT_EQ(parseError(problemJob(pose)),
              kAt + "13: goal.axis is (0, 0, 0); the rotation axis must not be the zero vector");
}

TEST(Numbers, AcceptWholeFiniteDecimalNumbers) {
    const ProblemSpec problem =
        parseProblem("start.x = +2.5\nstart.y = -1e-3\ngoal.x = 12\ngoal.y = .5\n");
    EXPECT_EQ(problem.start.x, 2.5);
    EXPECT_EQ(problem.start.y, -1e-3);
    EXPECT_EQ(problem.goal.x, 12);
    EXPECT_EQ(problem.goal.y, 0.5);
}

TEST(Numbers, RejectAnythingElse) {
    for (const std::string value :
         {"abc", "1x", "1,5", "nan", "inf", "-inf", "1e999", "0x10", "++1", "+-1", "1 2", ""}) {
        EXPECT_EQ(parseError(problemJob("start.x = " + value + "\n")),
                  kAt + "2: start.x = '" + value + "' is not a number")
            << value;
    }
}

TEST(Meshes, ResolveRelativePathsAgainstTheJobFolder) {
    const ProblemSpec problem =
        parseProblem("robot = meshes/../3D/robot.dae\nworld = /data/env.dae\n");
    EXPECT_EQ(problem.robot.path, std::filesystem::path("/jobs/study/3D/robot.dae"));
    EXPECT_EQ(problem.robot.asWritten, "meshes/../3D/robot.dae");
    EXPECT_EQ(problem.robot.where.line, 2);
    ASSERT_TRUE(problem.world);
    EXPECT_EQ(problem.world->path, std::filesystem::path("/data/env.dae"));
    EXPECT_EQ(problem.world->asWritten, "/data/env.dae");
    EXPECT_EQ(problem.world->where.line, 3);
}

TEST(Meshes, ResolveAgainstTheCurrentFolderForABareJobName) {
    const Job job = parseJob(kValidJob, "job.cfg");
    EXPECT_EQ(job.experiments.at(0).problem.robot.path, std::filesystem::path("robot.dae"));
    EXPECT_EQ(job.experiments.at(0).problem.robot.where.file, "job.cfg");
}

TEST(Meshes, WorldIsOptionalAndRobotRequired) {
    EXPECT_FALSE(parseProblem("").world);
    EXPECT_EQ(parseError(problemJob("", {"robot"})),
              kAt + "1: missing robot: give the robot's mesh file");
    EXPECT_EQ(parseError(problemJob("world =\n")),
              kAt +
                  "2: world is empty; give a path (a relative one is taken from the job file's "
                  "folder)");
}

TEST(Threshold, DefaultsToOneMillionthAndMustNotBeNegative) {
    EXPECT_EQ(parseProblem("").threshold, 1e-6);
    EXPECT_EQ(parseProblem("threshold = 0\n").threshold, 0);
    EXPECT_EQ(parseProblem("threshold = 1e-15\n").threshold, 1e-15);
    EXPECT_EQ(parseError(problemJob("threshold = -0.1\n")),
              kAt + "2: threshold = '-0.1' must be 0 or more");
}

const std::string kPlanarVolume =
    "volume.max.x = 10\nvolume.min.x = -10\nvolume.min.y = -5\nvolume.max.y = 5\n";

TEST(Volume, IsAbsentWithoutVolumeKeys) { EXPECT_FALSE(parseProblem("").volume); }

TEST(Volume, HasTwoAxesForSE2) {
    const auto volume = parseProblem(kPlanarVolume).volume;
    ASSERT_TRUE(volume);
    EXPECT_EQ(volume->low, (std::vector<double>{-10, -5}));
    EXPECT_EQ(volume->high, (std::vector<double>{10, 5}));
    EXPECT_EQ(volume->where.line, 2);
}

TEST(Volume, HasThreeAxesForSE3) {
    const auto volume =
        parseProblem(kSE3Pose + kPlanarVolume + "volume.min.z=0\nvolume.max.z=1\n").volume;
    ASSERT_TRUE(volume);
    EXPECT_EQ(volume->low, (std::vector<double>{-10, -5, 0}));
    EXPECT_EQ(volume->high, (std::vector<double>{10, 5, 1}));
    EXPECT_EQ(volume->where.line, 16);
}

TEST(Volume, NeedsEveryBoundOfTheKind) {
    EXPECT_EQ(parseError(problemJob("volume.min.y = -5\nvolume.max.x = 10\n")),
              kAt +
                  "2: the volume is incomplete: missing volume.min.x, volume.max.y (give "
                  "volume.min and volume.max for each of x, y)");
    EXPECT_EQ(parseError(problemJob(kSE3Pose + kPlanarVolume)),
              kAt +
                  "16: the volume is incomplete: missing volume.min.z, volume.max.z (give "
                  "volume.min and volume.max for each of x, y, z)");
}

TEST(Volume, RejectsAZBoundInAnSE2Problem) {
    EXPECT_EQ(parseError(problemJob(kPlanarVolume + "volume.max.z = 3\n")),
              kAt + "6: volume.max.z: the volume of an SE2 problem has x and y bounds only");
}

TEST(Volume, NeedsEachMinBelowItsMax) {
    EXPECT_EQ(
        parseError(problemJob(kPlanarVolume + "volume.min.z = 1\nvolume.max.z = 1\n" + kSE3Pose)),
        kAt + "6: volume.min.z = '1' must be less than volume.max.z = '1' (line 7)");
    EXPECT_EQ(parseError(problemJob("volume.min.x = 3\nvolume.max.x = abc\nvolume.min.y = "
                                    "0\nvolume.max.y = 1\n")),
              kAt + "3: volume.max.x = 'abc' is not a number");
}

TEST(Objective, IsNoneByDefault) {
    const ProblemSpec problem = parseProblem("");
    EXPECT_EQ(problem.objective, ObjectiveKind::None);
    EXPECT_FALSE(problem.objectiveThreshold);
}

TEST(Objective, MatchesByPrefixAsOmplAppDoes) {
    const std::vector<std::pair<std::string, ObjectiveKind>> cases = {
        {"length", ObjectiveKind::PathLength},
        {"length_weighted", ObjectiveKind::PathLength},
        {"max_min_clearance", ObjectiveKind::MaxMinClearance},
        {"mechanical_work", ObjectiveKind::MechanicalWork},
        {"mechanical_work2", ObjectiveKind::MechanicalWork}};
    for (const auto& [value, kind] : cases) {
        const ProblemSpec problem = parseProblem("objective = " + value + "\n");
        EXPECT_EQ(problem.objective, kind) << value;
        EXPECT_EQ(problem.objectiveAt.line, 2) << value;
    }
}

TEST(Objective, RejectsOtherValuesListingTheValidOnes) {
    for (const std::string value : {"Length", "clearance", "path_length", ""}) {
        EXPECT_EQ(parseError(problemJob("objective = " + value + "\n")),
                  kAt + "2: objective = '" + value +
                      "' is not an objective; use length, max_min_clearance or mechanical_work "
                      "(OMPL.app matches the start of the value)");
    }
}

TEST(Objective, ThresholdIsANumberThatNeedsAnObjective) {
    EXPECT_EQ(parseProblem("objective = length\nobjective.threshold = 0\n").objectiveThreshold,
              0.0);
    EXPECT_EQ(parseError(problemJob("objective = length\nobjective.threshold = low\n")),
              kAt + "3: objective.threshold = 'low' is not a number");
    EXPECT_EQ(parseError(problemJob("objective.threshold = 2\n")),
              kAt +
                  "2: objective.threshold has no effect without objective; set objective to "
                  "length, max_min_clearance or mechanical_work");
}

TEST(StateSpace, SelectsACarLikeSpace) {
    EXPECT_EQ(parseProblem("statespace = dubins\n").stateSpace, StateSpaceKind::Dubins);
    EXPECT_EQ(parseProblem("statespace = dubinssymmetric\n").stateSpace,
              StateSpaceKind::DubinsSymmetric);
    EXPECT_EQ(parseProblem("statespace = reedsshepp\n").stateSpace, StateSpaceKind::ReedsShepp);
}

TEST(StateSpace, RejectsOtherValues) {
    EXPECT_EQ(parseError(problemJob("statespace = dubin\n")),
              kAt +
                  "2: statespace = 'dubin' is not a state space; use dubins, dubinssymmetric or "
                  "reedsshepp (or leave it out for plain SE2)");
}

TEST(StateSpace, AppliesToSE2Only) {
    EXPECT_EQ(parseError(problemJob("statespace = dubins\n" + kSE3Pose)),
              kAt + "2: statespace = 'dubins': statespace applies to SE2 problems only");
}

TEST(TurningRadius, DefaultsToOneAndNeedsAStateSpace) {
    EXPECT_EQ(parseProblem("statespace = dubins\n").turningRadius, 1);
    EXPECT_EQ(parseProblem("statespace = reedsshepp\nturningradius = 2.5\n").turningRadius, 2.5);
    EXPECT_EQ(parseError(problemJob("turningradius = 2\n")),
              kAt +
                  "2: turningradius has no effect without statespace (dubins, dubinssymmetric "
                  "or reedsshepp)");
    EXPECT_EQ(parseError(problemJob("statespace = dubins\nturningradius = 0\n")),
              kAt + "3: turningradius = '0' must be greater than 0");
}

TEST(Control, SelectsAKinodynamicSystemThatFitsTheProblem) {
    EXPECT_EQ(parseProblem("").control, ControlSystem::None);
    EXPECT_EQ(parseProblem("control = kinematic_car\n").control, ControlSystem::KinematicCar);
    EXPECT_EQ(parseProblem("control = dynamic_car\n").control, ControlSystem::DynamicCar);
    EXPECT_EQ(parseProblem("control = blimp\n" + kSE3Pose).control, ControlSystem::Blimp);
    EXPECT_EQ(parseProblem("control = quadrotor\n" + kSE3Pose).control, ControlSystem::Quadrotor);
}

TEST(Control, RejectsUnknownSystemsListingThoseOfTheProblemKind) {
    EXPECT_EQ(parseError(problemJob("control = hovercraft\n")),
              kAt +
                  "2: control = 'hovercraft' is not a system for an SE2 problem; use "
                  "kinematic_car, dynamic_car (or leave it out for geometric planning)");
    EXPECT_EQ(parseError(problemJob("control =\n" + kSE3Pose)),
              kAt +
                  "2: control = '' is not a system for an SE3 problem; use blimp, quadrotor (or "
                  "leave it out for geometric planning)");
}

TEST(Control, RejectsASystemOfTheOtherKind) {
    EXPECT_EQ(parseError(problemJob("control = blimp\n")),
              kAt +
                  "2: control = 'blimp' moves in SE3 problems, but this is an SE2 problem; use "
                  "kinematic_car, dynamic_car");
    EXPECT_EQ(parseError(problemJob("control = kinematic_car\n" + kSE3Pose)),
              kAt +
                  "2: control = 'kinematic_car' moves in SE2 problems, but this is an SE3 "
                  "problem; use blimp, quadrotor");
}

TEST(Control, RejectsAStateSpace) {
    EXPECT_EQ(parseError(problemJob("control = kinematic_car\nstatespace = dubins\n")),
              kAt +
                  "3: statespace = 'dubins' does not apply to a control problem (control = "
                  "'kinematic_car', line 2): the system defines its own state space");
}

TEST(SolutionLength, IsAcceptedWithAWarning) {
    const Job job = parse(problemJob("solution_length = 42\n"));
    EXPECT_EQ(job.warnings, std::vector<std::string>{
                                kAt + "2: solution_length is ignored (OMPL.app ignores it too)"});
    EXPECT_TRUE(job.experiments.at(0).problem.context.empty());
}

TEST(Name, DefaultsToOmplsNoName) { EXPECT_EQ(parseProblem("").name, "NO_NAME"); }

TEST(Name, MayHoldLettersDigitsAndFileNameSafePunctuation) {
    for (const std::string name :
         {"Maze_2D-v1", "cubicles.se3", "RRT+PRM", "_draft", "9x9", "a..b", "maze_width=2"})
        EXPECT_EQ(parseProblem("name = " + name + "\n").name, name);
    EXPECT_EQ(parseProblem("name = " + std::string(kMaxExperimentNameLength, 'n') + "\n").name,
              std::string(kMaxExperimentNameLength, 'n'));
}

const std::string kNameRule =
    ": experiment names become file names, so they may hold only letters, digits, '_', '-', "
    "'.', '+' and '=', and start with a letter, digit or '_' (not a hidden file or an option)";

TEST(Name, RejectsWhatAFileNameCannotHold) {
    const std::pair<std::string, std::string> cases[] = {
        {"my maze", "a space"},
        {"a/b", "'/'"},
        {"../up", "'/'"},
        {"maze\tv2", "byte 0x09"},
        {"caf\xc3\xa9", "byte 0xc3"},
        {"a*b", "'*'"},
        {"back\\slash", "'\\'"},
        {"x:y", "':'"},
    };
    for (const auto& [name, what] : cases) {
        EXPECT_EQ(parseError(problemJob("name = " + name + "\n")),
                  kAt + "2: name = '" + (name == "maze\tv2" ? "maze\\x09v2" : name) +
                      "' contains " + what + kNameRule)
            << name;
    }
}

TEST(Name, RejectsNulAndControlCharactersQuotingThemAsEscapes) {
    EXPECT_EQ(parseError(problemJob(std::string("name = a") + '\0' + "b\n")),
              kAt + "2: name = 'a\\x00b' contains byte 0x00" + kNameRule);
    EXPECT_EQ(parseError(problemJob("name = a\x1b[31m\n")),
              kAt + "2: name = 'a\\x1b[31m' contains byte 0x1b" + kNameRule);
}

TEST(Name, RejectsALeadingDotDashOrPlus) {
    for (const std::string name : {".hidden", "..", "-rf", "+1"}) {
        EXPECT_EQ(parseError(problemJob("name = " + name + "\n")),
                  kAt + "2: name = '" + name + "' starts with '" + name.front() + "'" + kNameRule)
            << name;
    }
}

TEST(Name, RejectsEmptyAndOverlongNames) {
    EXPECT_EQ(parseError(problemJob("name =\n")),
              kAt +
                  "2: name is empty; give the experiment a name, or leave the key out to get "
                  "OMPL's NO_NAME");
    EXPECT_EQ(
        parseError(problemJob("name = " + std::string(kMaxExperimentNameLength + 1, 'n') + "\n")),
        kAt +
            "2: name is 129 characters long; experiment names become file names, so "
            "they may have at most 128");
}

TEST(Context, KeepsUndeclaredKeysLowerCasedInFileOrder) {
    const ProblemSpec problem = parseProblem(
        "Sampler = Gaussian\nlongest_valid_segment_fraction = 0.01\n"
        "projection.CellSize_Factor = 4\n");
    ASSERT_EQ(problem.context.size(), 3u);
    EXPECT_EQ(problem.context[0].key, "sampler");
    EXPECT_EQ(problem.context[0].value, "Gaussian");
    EXPECT_EQ(problem.context[0].where.line, 2);
    EXPECT_EQ(problem.context[1].key, "longest_valid_segment_fraction");
    EXPECT_EQ(problem.context[1].value, "0.01");
    EXPECT_EQ(problem.context[2].key, "projection.cellsize_factor");
    EXPECT_EQ(problem.context[2].where.line, 4);
}

TEST(Context, RejectsMiscasedDeclaredKeys) {
    EXPECT_EQ(parseError(problemJob("Name = maze\n")),
              kAt + "2: Name: keys are case-sensitive: did you mean 'name'?");
    EXPECT_EQ(parseError(problemJob("Start.X = 1\n")),
              kAt + "2: Start.X: keys are case-sensitive: did you mean 'start.x'?");
}

TEST(RepeatedKeys, AreErrorsNamingTheEarlierLine) {
    EXPECT_EQ(parseError(problemJob("start.x = 1\nstart.y = 2\nstart.x = 1\n")),
              kAt +
                  "4: start.x is already set at line 2 in [problem]; each key may be given "
                  "only once");
    // Context keys are lower-cased first, so these are the same key.
    EXPECT_EQ(parseError(problemJob("sampler = uniform\nSAMPLER = gaussian\n")),
              kAt +
                  "3: sampler is already set at line 2 in [problem]; each key may be given "
                  "only once");
}

}  // namespace
}  // namespace bench_mpi::test
