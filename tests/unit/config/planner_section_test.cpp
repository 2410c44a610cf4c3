// [planner]: instances, parameters, per-instance context, OMPL.app's order.

#include <gtest/gtest.h>

#include "job_text.hpp"

namespace bench_mpi::test {
namespace {

const std::string kAt = "/jobs/study/job.cfg:";

// "key=value@line" for each setting, to compare whole lists at once.
std::vector<std::string> described(const std::vector<Setting>& settings) {
    std::vector<std::string> text;
    for (const Setting& s : settings)
        text.push_back(s.key + "=" + s.value + "@" + std::to_string(s.where.line));
    return text;
}

using Lines = std::vector<std::string>;

TEST(Planners, EachInstanceLineCreatesAnInstance) {
    const auto planners = parsePlanners("rrt =\nrrt=\n");
    ASSERT_EQ(planners.size(), 2u);
    EXPECT_EQ(planners[0].shortName, "rrt");
    EXPECT_EQ(planners[0].where.line, 14);
    EXPECT_EQ(planners[1].where.line, 15);
    EXPECT_FALSE(planners[0].name);
    EXPECT_TRUE(planners[0].params.empty());
    EXPECT_TRUE(planners[0].context.empty());
}

TEST(Planners, AParamSetsTheNewestInstanceOrCreatesTheFirst) {
    const auto planners =
        parsePlanners("rrt.range = 50\nrrt.goal_bias = 0.1\nrrt =\nrrt.range = 100\n");
    ASSERT_EQ(planners.size(), 2u);
    EXPECT_EQ(planners[0].where.line, 14);  // created by its first parameter
    EXPECT_EQ(described(planners[0].params), (Lines{"range=50@14", "goal_bias=0.1@15"}));
    EXPECT_EQ(planners[1].where.line, 16);
    EXPECT_EQ(described(planners[1].params), (Lines{"range=100@17"}));
}

TEST(Planners, SplitsAtTheFirstDot) {
    const auto planners = parsePlanners("kpiece.projection.cellsize = 2\n");
    EXPECT_EQ(planners.at(0).shortName, "kpiece");
    EXPECT_EQ(described(planners.at(0).params), (Lines{"projection.cellsize=2@14"}));
}

TEST(Planners, LowerCasesKeysButNotValues) {
    const Job job = parse(kProblem + kBenchmark +
                          "[Planner]\nRRTConnect=\nRRTConnect.Range = 5\n"
                          "RRTConnect.Name = MyRRT\nProblem.Sampler = Gaussian\n");
    const PlannerSpec& planner = job.experiments.at(0).planners.at(0);
    EXPECT_EQ(planner.shortName, "rrtconnect");
    EXPECT_EQ(described(planner.params), (Lines{"range=5@15"}));
    ASSERT_TRUE(planner.name);
    EXPECT_EQ(planner.name->value, "MyRRT");
    EXPECT_EQ(described(planner.context), (Lines{"sampler=Gaussian@17"}));
}

TEST(Planners, NameIsKeptApartFromParams) {
    const auto planners = parsePlanners("rrtstar =\nrrtstar.name = RRT* prune\n");
    ASSERT_TRUE(planners.at(0).name);
    EXPECT_EQ(planners.at(0).name->value, "RRT* prune");
    EXPECT_EQ(planners.at(0).name->where.line, 15);
    EXPECT_TRUE(planners.at(0).params.empty());
    EXPECT_EQ(parseError(plannerJob("rrt =\nrrt.name =\n")),
              kAt + "15: rrt.name is empty; give the name the log should show");
    EXPECT_EQ(parseError(plannerJob("rrt.name = A\nrrt.name = B\n")),
              kAt +
                  "15: name is already set at line 14 for this rrt instance (line 14); each key "
                  "may be given only once");
}

TEST(Planners, NameHoldsNoSlashOrControlCharacter) {
    const std::string because =
        "' contains a '/' or a control character; the name becomes part of path file names";
    EXPECT_EQ(parseError(plannerJob("rrt =\nrrt.name = a/b\n")),
              kAt + "15: rrt.name = 'a/b" + because);
    EXPECT_EQ(parseError(plannerJob("rrt =\nrrt.name = a\tb\n")),
              kAt + "15: rrt.name = 'a\\x09b" + because);
    EXPECT_EQ(parseError(plannerJob(std::string("rrt =\nrrt.name = a") + '\0' + "\n")),
              kAt + "15: rrt.name = 'a\\x00" + because);
}

TEST(Planners, RejectARepeatedParamOnOneInstance) {
    EXPECT_EQ(parseError(plannerJob("rrt =\nrrt.range = 1\nprm =\nrrt.range = 2\n")),
              kAt +
                  "17: range is already set at line 15 for this rrt instance (line 14); each key "
                  "may be given only once");
    // On another instance the same parameter is fine.
    EXPECT_EQ(parsePlanners("rrt.range = 1\nrrt =\nrrt.range = 2\n").size(), 2u);
}

TEST(Planners, InstanceLinesTakeNoValue) {
    EXPECT_EQ(parseError(plannerJob("rrt = 1\n")),
              kAt +
                  "14: rrt = '1': an instance line takes no value; write 'rrt =' and set "
                  "parameters as 'rrt.param = value'");
}

TEST(Planners, RejectKeysWithoutPlannerOrParam) {
    EXPECT_EQ(parseError(plannerJob(".range = 1\n")),
              kAt + "14: '.range' is neither 'planner =' nor 'planner.param = value'");
    EXPECT_EQ(parseError(plannerJob("rrt. = 1\n")),
              kAt + "14: 'rrt.' is neither 'planner =' nor 'planner.param = value'");
    EXPECT_EQ(parseError(plannerJob("rrt =\nproblem. = 1\n")), kAt + "15: 'problem.' names no key");
}

TEST(Planners, LeaveShortNamesToTheRegistry) {
    const auto planners = parsePlanners("aps =\nnosuchplanner.x = 1\n");
    EXPECT_EQ(planners.at(0).shortName, "aps");
    EXPECT_EQ(planners.at(1).shortName, "nosuchplanner");
}

TEST(Planners, AreSortedByShortNameThenFileOrder) {
    const auto planners = parsePlanners("rrt =\nRRTConnect =\nprm =\nrrt =\naps =\nprm.x = 1\n");
    std::vector<std::string> order;
    for (const PlannerSpec& p : planners)
        order.push_back(p.shortName + "@" + std::to_string(p.where.line));
    EXPECT_EQ(order, (Lines{"aps@18", "prm@16", "rrt@14", "rrt@17", "rrtconnect@15"}));
}

TEST(Planners, NeedAtLeastOneInstance) {
    EXPECT_EQ(parseError(plannerJob("")),
              kAt +
                  "13: no planners: add at least one planner instance under [planner], e.g. "
                  "'rrtconnect ='");
    EXPECT_EQ(parseError(kProblem + kBenchmark),
              "/jobs/study/job.cfg: no planners: add at least one planner instance under "
              "[planner], e.g. 'rrtconnect ='");
}

TEST(PlannerContext, AttachesToTheLastPlannersNewestInstance) {
    const auto planners = parsePlanners(
        "rrt =\nprm =\nrrt.range = 1\nproblem.sampler = gaussian\nprm =\nproblem.sampler = "
        "bridge_test\n");
    ASSERT_EQ(planners.size(), 3u);  // prm#0, prm#1, rrt#0
    EXPECT_TRUE(planners[0].context.empty());
    EXPECT_EQ(described(planners[1].context), (Lines{"sampler=bridge_test@19"}));
    EXPECT_EQ(described(planners[2].context), (Lines{"sampler=gaussian@17"}));
}

TEST(PlannerContext, IsHeldBeforeTheFirstPlannerForTheNextInstance) {
    const auto planners = parsePlanners(
        "problem.sampler = obstacle_based\nproblem.nr_attempts = 3\nest.range = 2\nest =\n");
    ASSERT_EQ(planners.size(), 2u);
    EXPECT_EQ(described(planners[0].context),
              (Lines{"sampler=obstacle_based@14", "nr_attempts=3@15"}));
    EXPECT_TRUE(planners[1].context.empty());
    EXPECT_EQ(parseError(plannerJob("problem.sampler = a\nproblem.Sampler = b\nrrt =\n")),
              kAt +
                  "15: sampler is already set at line 14 before the first planner; each key may "
                  "be given only once");
}

TEST(PlannerContext, PutsTheInstanceOnTopOfTheGlobalContext) {
    const auto planners = parse(problemJob("sampler = uniform\nlongest_valid_segment_fraction = "
                                           "0.01\nprojection.cellsize_factor = 2\n") +
                                "[planner]\nkpiece =\nproblem.valid_segment_count_factor = 3\n"
                                "problem.longest_valid_segment_fraction = 0.2\n")
                              .experiments.at(0)
                              .planners;
    EXPECT_EQ(described(planners.at(0).context),
              (Lines{"sampler=uniform@2", "longest_valid_segment_fraction=0.2@21",
                     "projection.cellsize_factor=2@4", "valid_segment_count_factor=3@20"}));
    EXPECT_EQ(parseError(plannerJob("rrt =\nproblem.x = 1\nproblem.x = 2\n")),
              kAt +
                  "16: x is already set at line 15 for this rrt instance (line 14); each key "
                  "may be given only once");
}

TEST(PlannerContext, RejectsDeclaredProblemKeys) {
    EXPECT_EQ(parseError(plannerJob("rrt =\nproblem.robot = other.dae\n")),
              kAt + "15: problem.robot: robot cannot be set per planner; give it in [problem]");
}

TEST(PlannerObjective, SetsTheExperimentsObjective) {
    const Job job = parse(plannerJob("prm =\nproblem.objective = max_min_clearance\n"));
    const ExperimentSpec& experiment = job.experiments.at(0);
    EXPECT_EQ(experiment.problem.objective, ObjectiveKind::MaxMinClearance);
    EXPECT_EQ(experiment.problem.objectiveAt.line, 15);
    EXPECT_TRUE(experiment.planners.at(0).context.empty());
}

TEST(PlannerObjective, CannotReplaceTheProblemsObjective) {
    EXPECT_EQ(
        parseError(problemJob("objective = length\n") + "[planner]\nproblem.objective = length\n"),
        kAt +
            "17: problem.objective: the objective is already set at line 2; there is one "
            "objective per experiment, not one per planner");
    EXPECT_EQ(parseError(plannerJob("problem.objective = length\nrrt =\nproblem.objective = "
                                    "length\n")),
              kAt +
                  "16: problem.objective: the objective is already set at line 14; there is one "
                  "objective per experiment, not one per planner");
    EXPECT_EQ(parseError(plannerJob("problem.objective = speed\n")),
              kAt +
                  "14: problem.objective = 'speed' is not an objective; use length, "
                  "max_min_clearance or mechanical_work (OMPL.app matches the start of the "
                  "value)");
}

TEST(PlannerObjective, ThresholdPerInstanceNeedsAnObjective) {
    const auto planners =
        parsePlanners("prm =\nproblem.objective.threshold = 5\nproblem.objective = length\n");
    EXPECT_EQ(described(planners.at(0).context), (Lines{"objective.threshold=5@15"}));
    EXPECT_EQ(parseError(plannerJob("prm =\nproblem.objective.threshold = 5\n")),
              kAt +
                  "15: objective.threshold has no effect without objective; set objective to "
                  "length, max_min_clearance or mechanical_work");
    EXPECT_EQ(parseError(plannerJob("prm =\nproblem.objective.threshold = low\n")),
              kAt + "15: problem.objective.threshold = 'low' is not a number");
}

TEST(Planners, ContinueAcrossPlannerSections) {
    const auto planners = parse(kProblem + kBenchmark +
                                "[planner]\nrrt =\n[problem]\nname = x\n"
                                "[planner]\nproblem.sampler = gaussian\n")
                              .experiments.at(0)
                              .planners;
    ASSERT_EQ(planners.size(), 1u);
    EXPECT_EQ(described(planners[0].context), (Lines{"sampler=gaussian@18"}));
}

}  // namespace
}  // namespace bench_mpi::test
