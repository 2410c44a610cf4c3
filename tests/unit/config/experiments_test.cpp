// Several experiments in one job: the shared part, overrides, job-level keys, names.

#include <gtest/gtest.h>

#include "job_text.hpp"

namespace bench_mpi::test {
namespace {

const std::string kAt = "/jobs/study/job.cfg:";

std::vector<std::string> described(const std::vector<Setting>& settings) {
    std::vector<std::string> text;
    for (const Setting& s : settings)
        text.push_back(s.key + "=" + s.value + "@" + std::to_string(s.where.line));
    return text;
}

using Lines = std::vector<std::string>;

const std::string kTwoExperiments =
    "[problem]\n"                              // 1
    "robot = robot.dae\n"                      // 2
    "world = world.dae\n"                      // 3
    "start.x = 1\n"                            // 4
    "start.y = 2\n"                            // 5
    "start.theta = 0\n"                        // 6
    "goal.x = 3\n"                             // 7
    "goal.y = 4\n"                             // 8
    "goal.theta = 0\n"                         // 9
    "longest_valid_segment_fraction = 0.01\n"  // 10
    "sampler = uniform\n"                      // 11
    "[benchmark]\n"                            // 12
    "time_limit = 5\n"                         // 13
    "mem_limit = 100\n"                        // 14
    "run_count = 10\n"                         // 15
    "seed = 7\n"                               // 16
    "output = out\n"                           // 17
    "[planner]\n"                              // 18
    "rrt =\n"                                  // 19
    "problem.sampler = gaussian\n"             // 20
    "prm =\n"                                  // 21
    "[experiment]\n"                           // 22
    "[problem]\n"                              // 23
    "name = first\n"                           // 24
    "sampler = max_clearance\n"                // 25
    "[Experiment]\n"                           // 26
    "[problem]\n"                              // 27
    "name = second\n"                          // 28
    "start.x = 9\n"                            // 29
    "longest_valid_segment_fraction = 0.5\n"   // 30
    "[benchmark]\n"                            // 31
    "run_count = 20\n"                         // 32
    "[planner]\n"                              // 33
    "est =\n"                                  // 34
    "est.range = 3\n";                         // 35

TEST(Experiments, APlainCfgIsOneExperiment) {
    const Job job = parse(kValidJob);
    ASSERT_EQ(job.experiments.size(), 1u);
    EXPECT_EQ(job.experiments[0].where.line, 1);
    EXPECT_EQ(job.experiments[0].where.file, "/jobs/study/job.cfg");
}

TEST(Experiments, EachExperimentSectionStartsOne) {
    const Job job = parse(kTwoExperiments);
    ASSERT_EQ(job.experiments.size(), 2u);
    EXPECT_EQ(job.experiments[0].where.line, 22);
    EXPECT_EQ(job.experiments[1].where.line, 26);
    EXPECT_EQ(job.experiments[0].problem.name, "first");
    EXPECT_EQ(job.experiments[1].problem.name, "second");
}

TEST(Experiments, InheritTheSharedProblemKeyByKey) {
    const Job job = parse(kTwoExperiments);
    const ProblemSpec& first = job.experiments.at(0).problem;
    const ProblemSpec& second = job.experiments.at(1).problem;
    EXPECT_EQ(first.robot.path, std::filesystem::path("/jobs/study/robot.dae"));
    EXPECT_EQ(second.robot.path, std::filesystem::path("/jobs/study/robot.dae"));
    EXPECT_EQ(second.robot.where.line, 2);
    EXPECT_EQ(first.start.x, 1);
    EXPECT_EQ(second.start.x, 9);
    EXPECT_EQ(second.start.where.line, 29);
    EXPECT_EQ(described(first.context),
              (Lines{"longest_valid_segment_fraction=0.01@10", "sampler=max_clearance@25"}));
    EXPECT_EQ(described(second.context),
              (Lines{"longest_valid_segment_fraction=0.5@30", "sampler=uniform@11"}));
}

TEST(Experiments, InheritTheSharedBenchmarkKeyByKey) {
    const Job job = parse(kTwoExperiments);
    EXPECT_EQ(job.experiments.at(0).benchmark.runCount, 10u);
    EXPECT_EQ(job.experiments.at(1).benchmark.runCount, 20u);
    EXPECT_EQ(job.experiments.at(1).benchmark.timeLimit, 5);
    EXPECT_EQ(job.seed, 7u);
    EXPECT_EQ(job.outputDir, std::filesystem::path("/jobs/study/out"));
}

TEST(Experiments, UseTheSharedPlannersAgainstTheirOwnContext) {
    const auto planners = parse(kTwoExperiments).experiments.at(0).planners;
    ASSERT_EQ(planners.size(), 2u);
    EXPECT_EQ(planners[0].shortName, "prm");
    EXPECT_EQ(described(planners[0].context),
              (Lines{"longest_valid_segment_fraction=0.01@10", "sampler=max_clearance@25"}));
    EXPECT_EQ(planners[1].shortName, "rrt");
    EXPECT_EQ(described(planners[1].context),
              (Lines{"longest_valid_segment_fraction=0.01@10", "sampler=gaussian@20"}));
}

TEST(Experiments, ReplaceTheSharedPlannersWithTheirOwn) {
    const auto planners = parse(kTwoExperiments).experiments.at(1).planners;
    ASSERT_EQ(planners.size(), 1u);
    EXPECT_EQ(planners[0].shortName, "est");
    EXPECT_EQ(planners[0].where.line, 34);
    EXPECT_EQ(described(planners[0].params), (Lines{"range=3@35"}));
    EXPECT_EQ(described(planners[0].context),
              (Lines{"longest_valid_segment_fraction=0.5@30", "sampler=uniform@11"}));
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[planner]\n"),
              kAt +
                  "15: no planners: add at least one planner instance under [planner], e.g. "
                  "'rrtconnect ='");
}

TEST(Experiments, RejectRepeatedKeysWithinTheirOwnSections) {
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[problem]\nstart.x = 1\nstart.x = 2\n"),
              kAt +
                  "18: start.x is already set at line 17 in [problem]; each key may be given "
                  "only once");
}

TEST(Experiments, ReportAMissingKeyAtTheExperimentLine) {
    const std::string job = kProblem + "[benchmark]\ntime_limit = 1\nmem_limit = 1\n" + kPlanner +
                            "[experiment]\n[problem]\nname = a\n";
    EXPECT_EQ(parseError(job), kAt +
                                   "14: missing run_count in [benchmark] (time_limit, mem_limit "
                                   "and run_count are required)");
}

TEST(Experiments, ReportAWrongSharedKeyWhereItIsWritten) {
    EXPECT_EQ(parseError(problemJob("start.x = abc\n") + "[experiment]\n"),
              kAt + "2: start.x = 'abc' is not a number");
}

TEST(Experiments, AreValidatedOnTheirMergedKeys) {
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[problem]\nname = a\n" +
                         "[experiment]\n[problem]\nname = b\nstart.z = 1\n"),
              kAt +
                  "18: missing start.axis.x, start.axis.y, start.axis.z, goal.z, goal.axis.x, "
                  "goal.axis.y, goal.axis.z: start.z (line 21) makes this an SE3 problem, which "
                  "needs x, y, z, axis.x, axis.y, axis.z and theta for both start and goal");
}

TEST(Experiments, TakeTheObjectiveFromTheSharedPlannersOnlyWithoutTheirOwn) {
    const std::string job = plannerJob("rrt =\nproblem.objective = length\n") +
                            "[experiment]\n[problem]\nname = a\n"
                            "[experiment]\n[problem]\nname = b\nobjective = max_min_clearance\n";
    EXPECT_EQ(parseError(job), kAt +
                                   "15: problem.objective: the objective is already set at line "
                                   "22; there is one objective per experiment, not one per "
                                   "planner");
    const Job first = parse(job.substr(0, job.rfind("[experiment]")));
    EXPECT_EQ(first.experiments.at(0).problem.objective, ObjectiveKind::PathLength);
}

TEST(JobLevelKeys, BelongInTheSharedPart) {
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[benchmark]\nseed = 3\n"),
              kAt +
                  "17: seed applies to the whole job: give it in the [benchmark] before the "
                  "first [experiment]");
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[benchmark]\noutput = x\n"),
              kAt +
                  "17: output applies to the whole job: give it in the [benchmark] before the "
                  "first [experiment]");
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[benchmark]\nplugin = libmine.so\n"),
              kAt +
                  "17: plugin applies to the whole job: give it in the [benchmark] before the "
                  "first [experiment]");
}

TEST(JobLevelKeys, PluginsOfTheSharedPartServeEveryExperiment) {
    const Job job = parse(kValidJob +
                          "[benchmark]\nplugin = a.so\n[experiment]\n[problem]\n"
                          "name = one\n[experiment]\n[problem]\nname = two\n"
                          "[benchmark]\nrun_count = 4\n");
    ASSERT_EQ(job.plugins.size(), 1u);
    EXPECT_EQ(job.plugins[0].path, std::filesystem::path("/jobs/study/a.so"));
    ASSERT_EQ(job.experiments.size(), 2u);
    EXPECT_EQ(job.experiments[1].benchmark.runCount, 4u);
}

TEST(ExperimentSection, HoldsNoKeys) {
    EXPECT_EQ(parseError(kValidJob + "[experiment]\nname = x\n"),
              kAt +
                  "16: [experiment] holds no keys; put 'name' under [problem], [benchmark] or "
                  "[planner] after it");
}

TEST(ExperimentNames, AreRequiredWithSeveralExperiments) {
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[experiment]\n[problem]\nname = b\n"),
              kAt +
                  "15: missing name in [problem]: a job with several experiments needs a "
                  "unique name for each");
    const Job single = parse(kValidJob + "[experiment]\n");
    ASSERT_EQ(single.experiments.size(), 1u);
    EXPECT_EQ(single.experiments[0].problem.name, "NO_NAME");
    EXPECT_EQ(single.experiments[0].where.line, 15);
}

TEST(ExperimentNames, MustBeUnique) {
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[problem]\nname = a\n"
                                     "[experiment]\n[problem]\nname = a\n"),
              kAt +
                  "20: name = 'a' is already the name of the experiment at line 15; experiment "
                  "names must be unique within a job");
    EXPECT_EQ(parseError(problemJob("name = same\n") + "[experiment]\n[experiment]\n"),
              kAt +
                  "2: name = 'same' is already the name of the experiment at line 16; "
                  "experiment names must be unique within a job");
}

// Names are the experiments' log files (<job>.<name>.log), compared as file names are here:
// byte for byte.
TEST(ExperimentNames, ThatDifferOnlyInCaseAreDifferent) {
    const Job job = parse(kValidJob +
                          "[experiment]\n[problem]\nname = Maze\n"
                          "[experiment]\n[problem]\nname = maze\n");
    ASSERT_EQ(job.experiments.size(), 2u);
    EXPECT_EQ(job.experiments[0].problem.name, "Maze");
    EXPECT_EQ(job.experiments[1].problem.name, "maze");
}

TEST(ExperimentNames, AreCheckedInEachExperiment) {
    EXPECT_EQ(parseError(kValidJob + "[experiment]\n[problem]\nname = a\n"
                                     "[experiment]\n[problem]\nname = ../b\n"),
              kAt +
                  "20: name = '../b' contains '/': experiment names become file names, so they "
                  "may hold only letters, digits, '_', '-', '.', '+' and '=', and start with a "
                  "letter, digit or '_' (not a hidden file or an option)");
}

TEST(Warnings, AreGivenOncePerLine) {
    const Job job = parse(problemJob("solution_length = 3\n") +
                          "[experiment]\n[problem]\nname = a\n[experiment]\n[problem]\nname = b\n");
    EXPECT_EQ(job.warnings,
              (Lines{kAt + "2: solution_length is ignored (OMPL.app ignores it too)"}));
}

}  // namespace
}  // namespace bench_mpi::test
