// Problem::prepare: contexts applied as OMPL.app's planner-switch event applies them, but each
// on top of the problem's defaults, and strictly checked.

#include <gtest/gtest.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>

#include "bench_mpi/problem.hpp"
#include "omplapp_experiment.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

namespace ob = ompl::base;
using test::omplappExperiment;

Setting setting(const std::string& key, const std::string& value, int line = 7) {
    return {key, value, {"job.cfg", line}};
}

std::vector<double> cellSizes(const Problem& problem) {
    return problem.spaceInformation()->getStateSpace()->getDefaultProjection()->getCellSizes();
}

// Runs prepare() and returns the JobError it throws.
JobError prepareError(Problem& problem, const std::vector<Setting>& context) {
    try {
        problem.prepare(context);
    } catch (const JobError& error) {
        return error;
    }
    ADD_FAILURE() << "no error";
    return JobError({}, "");
}

class PrepareTest : public testing::Test {
  protected:
    void SetUp() override {
        auto problems = test::omplappProblems();
        if (!problems) GTEST_SKIP() << "OMPL.app problems folder not available";
        maze_ = std::make_unique<Problem>(omplappExperiment(*problems / "2D/Maze_planar.cfg"));
    }
    Problem& maze() { return *maze_; }
    const ob::StateSpacePtr& space() { return maze_->spaceInformation()->getStateSpace(); }

  private:
    std::unique_ptr<Problem> maze_;
};

TEST_F(PrepareTest, SegmentFractionAppliesToOneCallOnly) {
    maze().prepare({setting("longest_valid_segment_fraction", "0.05")});
    EXPECT_DOUBLE_EQ(space()->getLongestValidSegmentFraction(), 0.05);
    EXPECT_NEAR(space()->getLongestValidSegmentLength(), 0.05 * 157.1342882, 1e-6);
    maze().prepare({});
    EXPECT_DOUBLE_EQ(space()->getLongestValidSegmentFraction(), 0.01);
    EXPECT_NEAR(space()->getLongestValidSegmentLength(), 1.571342882, 1e-8);
}

TEST_F(PrepareTest, SegmentCountFactorIsRestored) {
    maze().prepare({setting("valid_segment_count_factor", "3")});
    EXPECT_EQ(space()->getValidSegmentCountFactor(), 3u);
    maze().prepare({});
    EXPECT_EQ(space()->getValidSegmentCountFactor(), 1u);
}

TEST_F(PrepareTest, CellSizeFactorDoesNotCompound) {
    maze().prepare({});
    const std::vector<double> defaults = cellSizes(maze());
    ASSERT_EQ(defaults.size(), 2u);
    EXPECT_DOUBLE_EQ(defaults[0], 5.5);  // the bounds' extent / 20
    for (int call = 0; call < 2; ++call) {
        maze().prepare({setting("projection.cellsize_factor", "4")});
        EXPECT_DOUBLE_EQ(cellSizes(maze())[0], 22.0) << "call " << call;
        EXPECT_DOUBLE_EQ(cellSizes(maze())[1], 22.0) << "call " << call;
    }
    maze().prepare({});
    EXPECT_EQ(cellSizes(maze()), defaults);
}

TEST_F(PrepareTest, SingleCellSizeIsSetAndRestored) {
    maze().prepare({setting("projection.cellsize.1", "2.5")});
    EXPECT_DOUBLE_EQ(cellSizes(maze())[0], 5.5);
    EXPECT_DOUBLE_EQ(cellSizes(maze())[1], 2.5);
    maze().prepare({});
    EXPECT_DOUBLE_EQ(cellSizes(maze())[1], 5.5);
}

TEST_F(PrepareTest, UnknownKeyListsTheDeclaredOnes) {
    const JobError error = prepareError(maze(), {setting("longest_valid_segment", "0.1", 12)});
    EXPECT_EQ(error.where().file, "job.cfg");
    EXPECT_EQ(error.where().line, 12);
    const std::string& message = error.message();
    EXPECT_NE(message.find("'longest_valid_segment'"), std::string::npos) << message;
    for (const char* key :
         {"longest_valid_segment_fraction", "valid_segment_count_factor",
          "projection.cellsize_factor", "projection.cellsize.0", "sampler", "objective.threshold"})
        EXPECT_NE(message.find(key), std::string::npos) << key << " missing in: " << message;
}

TEST_F(PrepareTest, BadValuesAreJobErrors) {
    for (const auto& [key, value] : {std::pair{"longest_valid_segment_fraction", "2"},
                                     {"longest_valid_segment_fraction", "abc"},
                                     {"valid_segment_count_factor", "0"},
                                     {"valid_segment_count_factor", "many"},
                                     {"projection.cellsize_factor", "x"}}) {
        const JobError error = prepareError(maze(), {setting(key, value, 9)});
        EXPECT_EQ(error.where().line, 9) << key << " = " << value;
        EXPECT_NE(error.message().find(key), std::string::npos) << error.message();
    }
    // A failed call leaves the defaults, not half of the context.
    prepareError(maze(), {setting("longest_valid_segment_fraction", "0.2"),
                          setting("valid_segment_count_factor", "0")});
    EXPECT_DOUBLE_EQ(space()->getLongestValidSegmentFraction(), 0.01);
}

TEST_F(PrepareTest, SamplerIsSelectedWithItsParameters) {
    const ob::SpaceInformationPtr& si = maze().spaceInformation();
    EXPECT_EQ(si->allocValidStateSampler()->getName(), "uniform");
    maze().prepare({setting("sampler", "gaussian"), setting("standard_deviation", "0.25"),
                    setting("nr_attempts", "17")});
    const ob::ValidStateSamplerPtr gaussian = si->allocValidStateSampler();
    EXPECT_EQ(gaussian->getName(), "gaussian");
    EXPECT_DOUBLE_EQ(dynamic_cast<ob::GaussianValidStateSampler&>(*gaussian).getStdDev(), 0.25);
    EXPECT_EQ(gaussian->getNrAttempts(), 17u);

    maze().prepare({setting("sampler", "max_clearance"), setting("nr_improve_attempts", "3")});
    const ob::ValidStateSamplerPtr clearance = si->allocValidStateSampler();
    EXPECT_EQ(clearance->getName(), "max_clearance");
    EXPECT_EQ(
        dynamic_cast<ob::MaximizeClearanceValidStateSampler&>(*clearance).getNrImproveAttempts(),
        3u);

    for (const char* name : {"uniform", "obstacle_based", "bridge_test"}) {
        maze().prepare({setting("sampler", name)});
        EXPECT_EQ(si->allocValidStateSampler()->getName(), name);
    }
    maze().prepare({});
    EXPECT_EQ(si->allocValidStateSampler()->getName(), "uniform");
}

TEST_F(PrepareTest, UnknownSamplerListsTheValidOnes) {
    const JobError error = prepareError(maze(), {setting("sampler", "halton", 4)});
    EXPECT_EQ(error.where().line, 4);
    EXPECT_EQ(error.message(),
              "unknown sampler 'halton'; valid: uniform, gaussian, obstacle_based, max_clearance, "
              "bridge_test");
}

TEST_F(PrepareTest, SamplerParametersAreCheckedAgainstTheChosenSampler) {
    // The Gaussian sampler has no nr_improve_attempts.
    const JobError wrongSampler = prepareError(
        maze(), {setting("sampler", "gaussian"), setting("nr_improve_attempts", "3", 5)});
    EXPECT_EQ(wrongSampler.where().line, 5);
    EXPECT_NE(wrongSampler.message().find("standard_deviation"), std::string::npos)
        << wrongSampler.message();
    // Without `sampler` there is no sampler to take it.
    EXPECT_EQ(prepareError(maze(), {setting("standard_deviation", "1", 6)}).where().line, 6);
    const JobError badValue = prepareError(
        maze(), {setting("sampler", "gaussian"), setting("standard_deviation", "wide", 8)});
    EXPECT_EQ(badValue.where().line, 8);
}

TEST_F(PrepareTest, ProblemDefinitionHoldsStartGoalAndThreshold) {
    const ob::ProblemDefinitionPtr pdef = maze().prepare({});
    ASSERT_EQ(pdef->getStartStateCount(), 1u);
    EXPECT_EQ(
        ob::ScopedState<>(pdef->getSpaceInformation()->getStateSpace(), pdef->getStartState(0)),
        maze().startState());
    const auto* goal = pdef->getGoal()->as<ob::GoalState>();
    EXPECT_EQ(ob::ScopedState<>(space(), goal->getState()), maze().goalState());
    EXPECT_DOUBLE_EQ(goal->getThreshold(), 1e-6);
    EXPECT_FALSE(pdef->hasOptimizationObjective());
    EXPECT_NE(maze().prepare({}), pdef);
}

TEST_F(PrepareTest, ObjectiveThresholdNeedsAnObjective) {
    const JobError error = prepareError(maze(), {setting("objective.threshold", "3", 11)});
    EXPECT_EQ(error.where().line, 11);
    EXPECT_NE(error.message().find("objective"), std::string::npos);
}

TEST(PrepareObjectiveTest, ObjectiveThresholdIsPerCall) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    Problem barriers(omplappExperiment(problems / "2D/Barriers.cfg"));  // length, threshold 0
    const ob::ProblemDefinitionPtr first =
        barriers.prepare({setting("objective.threshold", "250")});
    const ob::ProblemDefinitionPtr second = barriers.prepare({});
    ASSERT_TRUE(first->hasOptimizationObjective());
    ASSERT_TRUE(second->hasOptimizationObjective());
    EXPECT_NE(first->getOptimizationObjective(), second->getOptimizationObjective());
    EXPECT_EQ(first->getOptimizationObjective()->getCostThreshold().value(), 250.0);
    EXPECT_EQ(second->getOptimizationObjective()->getCostThreshold().value(), 0.0);
    EXPECT_NE(first->getOptimizationObjective()->getDescription().find("Path Length"),
              std::string::npos);
    const JobError error = prepareError(barriers, {setting("objective.threshold", "short", 3)});
    EXPECT_EQ(error.where().line, 3);
}

TEST(PrepareObjectiveTest, EachObjectiveKind) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    ExperimentSpec maze = omplappExperiment(problems / "2D/Maze_planar.cfg");
    const std::pair<ObjectiveKind, const char*> kinds[] = {
        {ObjectiveKind::PathLength, "Path Length"},
        {ObjectiveKind::MaxMinClearance, "Maximizing Minimum Clearance"},
        {ObjectiveKind::MechanicalWork, "Mechanical Work"}};
    for (const auto& [kind, description] : kinds) {
        maze.problem.objective = kind;
        maze.problem.objectiveThreshold = 12.5;
        Problem problem(maze);
        const auto objective = problem.prepare({})->getOptimizationObjective();
        ASSERT_NE(objective, nullptr);
        EXPECT_EQ(objective->getDescription(), description);
        EXPECT_EQ(objective->getCostThreshold().value(), 12.5);
    }
}

}  // namespace
}  // namespace bench_mpi
