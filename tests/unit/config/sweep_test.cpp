// sweep(): lists and ranges, planner instances and experiments they expand into, experiment
// parameters, names, the instance bound.

#include <gtest/gtest.h>

#include "job_text.hpp"

namespace bench_mpi::test {
namespace {

const std::string kAt = "/jobs/study/job.cfg:";
const std::string kForms =
    " (write a list sweep(a, b, c) or a range sweep(START .. END step STEP))";

using Lines = std::vector<std::string>;

// "key=value@line" for each swept value.
Lines described(const std::vector<SweptValue>& values) {
    Lines text;
    for (const SweptValue& v : values)
        text.push_back(v.key + "=" + v.value + "@" + std::to_string(v.where.line));
    return text;
}

// "name TYPE value@line" for each parameter.
Lines described(const std::vector<ExperimentParameter>& parameters) {
    Lines text;
    for (const ExperimentParameter& p : parameters)
        text.push_back(p.name + " " + p.type + " " + p.value + "@" + std::to_string(p.where.line));
    return text;
}

// The values an `rrt.range` sweep gives its instances.
Lines rangeValues(const std::string& sweep) {
    Lines values;
    for (const PlannerSpec& planner : parsePlanners("rrt.range = " + sweep + "\n")) {
        EXPECT_EQ(planner.params.size(), 1u);
        values.push_back(planner.params.at(0).value);
    }
    return values;
}

// The error of a planner line `rrt.range = <sweep>` (line 14).
std::string rangeError(const std::string& sweep) {
    return parseError(plannerJob("rrt.range = " + sweep + "\n"));
}

Lines experimentNames(const Job& job) {
    Lines names;
    for (const ExperimentSpec& e : job.experiments) names.push_back(e.problem.name);
    return names;
}

TEST(SweepList, GivesOneInstancePerValueInListOrder) {
    const auto planners = parsePlanners("rrt =\nrrt.range = sweep(1, 2, 4, 8)\n");
    ASSERT_EQ(planners.size(), 4u);
    for (std::size_t i = 0; i < planners.size(); ++i) {
        const std::string value = std::to_string(1 << i);
        EXPECT_EQ(planners[i].shortName, "rrt");
        EXPECT_EQ(planners[i].where.line, 14);
        ASSERT_EQ(planners[i].params.size(), 1u);
        EXPECT_EQ(planners[i].params[0].key, "range");
        EXPECT_EQ(planners[i].params[0].value, value);
        EXPECT_EQ(planners[i].params[0].where.line, 15);
        EXPECT_EQ(described(planners[i].swept), (Lines{"range=" + value + "@15"}));
        EXPECT_EQ(planners[i].declared, 0u);
    }
}

TEST(SweepList, TrimsItemsThatMayBeAnyText) {
    EXPECT_EQ(rangeValues("sweep( 1 ,2,  3.5e1 )"), (Lines{"1", "2", "3.5e1"}));
    EXPECT_EQ(rangeValues("sweep(4)"), (Lines{"4"}));
    const Job job = parse(problemJob("world = sweep(../meshes/a b.dae, ../meshes/c.dae)\n"));
    ASSERT_EQ(job.experiments.size(), 2u);
    EXPECT_EQ(job.experiments[0].problem.world->asWritten, "../meshes/a b.dae");
    EXPECT_EQ(job.experiments[1].problem.world->asWritten, "../meshes/c.dae");
    // A single path with a folder `..` is a list of one, not a range.
    EXPECT_EQ(parse(problemJob("world = sweep(../meshes/a.dae)\n")).experiments.size(), 1u);
}

TEST(SweepList, RefusesEmptyAndRepeatedItems) {
    EXPECT_EQ(rangeError("sweep(1,,2)"),
              kAt + "14: rrt.range = 'sweep(1,,2)': item 2 of the sweep is empty" + kForms);
    EXPECT_EQ(rangeError("sweep(1, 2,)"),
              kAt + "14: rrt.range = 'sweep(1, 2,)': item 3 of the sweep is empty" + kForms);
    EXPECT_EQ(rangeError("sweep(1, 2, 1)"),
              kAt + "14: rrt.range = 'sweep(1, 2, 1)': '1' is listed twice; each value once");
}

TEST(SweepRange, IncludesBothEndsWrittenWithTheirDecimals) {
    EXPECT_EQ(rangeValues("sweep(0.05 .. 0.25 step 0.05)"),
              (Lines{"0.05", "0.1", "0.15", "0.2", "0.25"}));
    EXPECT_EQ(rangeValues("sweep(0.1..0.3 step 0.1)"), (Lines{"0.1", "0.2", "0.3"}));
    EXPECT_EQ(rangeValues("sweep(1 .. 10 step 3)"), (Lines{"1", "4", "7", "10"}));
    EXPECT_EQ(rangeValues("sweep(1e-3 .. 3e-3 step 1e-3)"), (Lines{"0.001", "0.002", "0.003"}));
    EXPECT_EQ(rangeValues("sweep(2 .. 2 step 5)"), (Lines{"2"}));
    EXPECT_EQ(rangeValues("sweep(0e99999999999999999999 .. 2.5e1 step 12.5)"),
              (Lines{"0", "12.5", "25"}));
}

TEST(SweepRange, WithoutStepCountsWholeNumbersByOne) {
    EXPECT_EQ(rangeValues("sweep(1 .. 4)"), (Lines{"1", "2", "3", "4"}));
    EXPECT_EQ(rangeValues("sweep(-2 .. 0)"), (Lines{"-2", "-1", "0"}));
    EXPECT_EQ(rangeError("sweep(0.5 .. 2)"),
              kAt +
                  "14: rrt.range = 'sweep(0.5 .. 2)': a range without a step needs whole-number "
                  "ends (its step is then 1); give the step: sweep(START .. END step STEP)");
}

TEST(SweepRange, MayStepDownwards) {
    EXPECT_EQ(rangeValues("sweep(1 .. -1 step -0.5)"), (Lines{"1", "0.5", "0", "-0.5", "-1"}));
    EXPECT_EQ(rangeValues("sweep(0.3 .. -0.3 step -0.1)"),
              (Lines{"0.3", "0.2", "0.1", "0", "-0.1", "-0.2", "-0.3"}));
    EXPECT_EQ(rangeError("sweep(10 .. 1)"),
              kAt +
                  "14: rrt.range = 'sweep(10 .. 1)': the step 1 leads away from 1; give a step "
                  "with the sign of END - START");
}

TEST(SweepRange, RefusesAStepThatDoesNotReachTheEnd) {
    EXPECT_EQ(rangeError("sweep(0 .. 1 step 0.3)"),
              kAt +
                  "14: rrt.range = 'sweep(0 .. 1 step 0.3)': the step 0.3 does not reach the "
                  "end 1; the nearest values are 0.9 and 1.2");
    EXPECT_EQ(rangeError("sweep(0 .. 1 step 0)"),
              kAt + "14: rrt.range = 'sweep(0 .. 1 step 0)': the step of a range must not be 0");
    EXPECT_EQ(rangeError("sweep(0 .. 1 step -0.5)"),
              kAt +
                  "14: rrt.range = 'sweep(0 .. 1 step -0.5)': the step -0.5 leads away from 1; "
                  "give a step with the sign of END - START");
}

TEST(SweepRange, RefusesEndsAndStepsThatAreNotNumbers) {
    EXPECT_EQ(
        rangeError("sweep(a .. 2)"),
        kAt + "14: rrt.range = 'sweep(a .. 2)': the range's start 'a' is not a number" + kForms);
    EXPECT_EQ(rangeError("sweep(1 .. )"),
              kAt + "14: rrt.range = 'sweep(1 .. )': the range's end '' is not a number" + kForms);
    EXPECT_EQ(rangeError("sweep(1 .. 2 step x)"),
              kAt + "14: rrt.range = 'sweep(1 .. 2 step x)': the range's step 'x' is not a number" +
                  kForms);
    EXPECT_EQ(rangeError("sweep(1 .. 2 .. 3)"),
              kAt +
                  "14: rrt.range = 'sweep(1 .. 2 .. 3)': the range's end '2 .. 3' is not a "
                  "number" +
                  kForms);
}

TEST(Sweep, RefusesAnEmptyOrUnclosedSweep) {
    EXPECT_EQ(rangeError("sweep()"),
              kAt + "14: rrt.range = 'sweep()': the sweep is empty" + kForms);
    EXPECT_EQ(rangeError("sweep( )"),
              kAt + "14: rrt.range = 'sweep( )': the sweep is empty" + kForms);
    EXPECT_EQ(
        rangeError("sweep("),
        kAt + "14: rrt.range = 'sweep(': sweep( is not closed by a ')' ending the value" + kForms);
    EXPECT_EQ(rangeError("sweep(1, 2) x"),
              kAt +
                  "14: rrt.range = 'sweep(1, 2) x': sweep( is not closed by a ')' ending the "
                  "value" +
                  kForms);
}

TEST(Sweep, IsOnlyAWholeValue) {
    // Not a sweep: the planner judges these values as it would any other.
    EXPECT_EQ(rangeValues("x sweep(1, 2)"), (Lines{"x sweep(1, 2)"}));
    EXPECT_EQ(rangeValues("Sweep(1, 2)"), (Lines{"Sweep(1, 2)"}));
}

TEST(PlannerSweeps, CrossTheirParametersFirstOutermost) {
    const auto planners = parsePlanners(
        "rrt.range = sweep(1, 2)\nrrt.goal_bias = sweep(0.1, 0.2, 0.3)\n"
        "rrt.intermediate_states = 1\n");
    ASSERT_EQ(planners.size(), 6u);
    Lines combinations;
    for (const PlannerSpec& p : planners) {
        ASSERT_EQ(p.params.size(), 3u);
        combinations.push_back(p.params[0].value + " " + p.params[1].value + " " +
                               p.params[2].value);
        EXPECT_EQ(described(p.swept), (Lines{"range=" + p.params[0].value + "@14",
                                             "goal_bias=" + p.params[1].value + "@15"}));
    }
    EXPECT_EQ(combinations,
              (Lines{"1 0.1 1", "1 0.2 1", "1 0.3 1", "2 0.1 1", "2 0.2 1", "2 0.3 1"}));
}

TEST(PlannerSweeps, ExpandInPlaceInOmplAppsOrder) {
    const auto planners = parsePlanners(
        "rrtconnect =\nrrt =\nrrt.range = sweep(1, 2)\nest =\nrrt =\nproblem.sampler = gaussian\n");
    Lines order;
    for (const PlannerSpec& p : planners) {
        order.push_back(p.shortName + "@" + std::to_string(p.where.line) + " declared " +
                        std::to_string(p.declared) + " swept " + std::to_string(p.swept.size()));
    }
    EXPECT_EQ(order, (Lines{"est@17 declared 0 swept 0", "rrt@15 declared 1 swept 1",
                            "rrt@15 declared 1 swept 1", "rrt@18 declared 2 swept 0",
                            "rrtconnect@14 declared 3 swept 0"}));
    EXPECT_EQ(planners.at(3).context.at(0).value, "gaussian");
}

TEST(PlannerSweeps, KeepTheNameAndContextOfTheirInstance) {
    const auto planners = parsePlanners(
        "rrt =\nrrt.name = Mine\nrrt.range = sweep(1, 2)\nproblem.sampler = gaussian\n");
    ASSERT_EQ(planners.size(), 2u);
    for (const PlannerSpec& p : planners) {
        ASSERT_TRUE(p.name);
        EXPECT_EQ(p.name->value, "Mine");
        ASSERT_EQ(p.context.size(), 1u);
        EXPECT_EQ(p.context[0].key, "sampler");
    }
}

TEST(PlannerSweeps, RefuseTheNameAndProblemKeys) {
    EXPECT_EQ(parseError(plannerJob("rrt =\nrrt.name = sweep(a, b)\n")),
              kAt +
                  "15: rrt.name = 'sweep(a, b)': a planner's name cannot sweep (a swept "
                  "instance's name gets its values appended); sweep() is allowed in [problem] "
                  "keys, parameter.NAME and planner parameters");
    EXPECT_EQ(parseError(plannerJob("rrt =\nproblem.sampler = sweep(uniform, gaussian)\n")),
              kAt +
                  "15: problem.sampler = 'sweep(uniform, gaussian)': a planner's problem keys "
                  "cannot sweep; sweep sampler in [problem] instead (sweep() is allowed in "
                  "[problem] keys, parameter.NAME and planner parameters)");
    EXPECT_EQ(parseError(plannerJob("rrt =\nproblem.parameter.width = 2\n")),
              kAt +
                  "15: problem.parameter.width: experiment parameters belong to the experiment; "
                  "give parameter.width in [problem]");
    EXPECT_EQ(parseError(plannerJob("rrt =\nrrt.range = sweep(a/b, c)\n")),
              kAt +
                  "15: rrt.range = 'sweep(a/b, c)': 'a/b' contains a '/' or a control character; "
                  "a swept value becomes part of the planner's name and of path file names");
}

TEST(BenchmarkSweeps, AreAnError) {
    EXPECT_EQ(parseError(benchmarkJob("run_count = sweep(1, 2)\n")),
              kAt +
                  "10: run_count = 'sweep(1, 2)': sweep() is allowed in [problem] keys, "
                  "parameter.NAME and planner parameters, not in [benchmark]");
}

TEST(PlainJobs, HaveNoSweepsAndDeclaredIndicesAsTheirPositions) {
    const Job job =
        parse(kValidJob + "[experiment]\n[problem]\nname = a\n[planner]\nprm =\nest =\n" +
              "[experiment]\n[problem]\nname = b\n");
    ASSERT_EQ(job.experiments.size(), 2u);
    for (std::size_t e = 0; e < job.experiments.size(); ++e) {
        const ExperimentSpec& experiment = job.experiments[e];
        EXPECT_EQ(experiment.declared, e);
        EXPECT_TRUE(experiment.swept.empty());
        EXPECT_TRUE(experiment.parameters.empty());
        for (std::size_t p = 0; p < experiment.planners.size(); ++p) {
            EXPECT_EQ(experiment.planners[p].declared, p);
            EXPECT_TRUE(experiment.planners[p].swept.empty());
        }
    }
    EXPECT_EQ(experimentNames(job), (Lines{"a", "b"}));
    EXPECT_EQ(job.experiments[0].planners.size(), 2u);
}

TEST(ExperimentParameters, InferTheirTypesOrTakeTheGivenOne) {
    const Job job = parse(
        problemJob("parameter.width = 2\nparameter.ratio = 0.5\nparameter.label = narrow gap\n"
                   "parameter.Flag = true\nparameter.Flag.type = BOOLEAN\nparameter.count = 3\n"
                   "parameter.count.type = REAL\nparameter.off = 0\nparameter.off.type = BOOLEAN\n"
                   "parameter.big = 99999999999999999999\n"));
    ASSERT_EQ(job.experiments.size(), 1u);
    const ExperimentSpec& experiment = job.experiments[0];
    EXPECT_EQ(described(experiment.parameters),
              (Lines{"Flag BOOLEAN 1@5", "big REAL 99999999999999999999@11", "count REAL 3@7",
                     "label STRING narrow gap@4", "off BOOLEAN 0@9", "ratio REAL 0.5@3",
                     "width INTEGER 2@2"}));
    EXPECT_TRUE(experiment.swept.empty());
    EXPECT_EQ(experiment.problem.name, "NO_NAME");
    EXPECT_TRUE(experiment.problem.context.empty());  // parameters are not context keys
}

TEST(ExperimentParameters, OverlayFromTheSharedPart) {
    const Job job = parse("[problem]\nparameter.width = 2\nparameter.kind = a\n" +
                          completed("", kProblemKeys, {}) + kBenchmark + kPlanner +
                          "[experiment]\n[problem]\nname = one\n"
                          "[experiment]\n[problem]\nname = two\nparameter.width = 3.5\n");
    ASSERT_EQ(job.experiments.size(), 2u);
    EXPECT_EQ(described(job.experiments[0].parameters),
              (Lines{"kind STRING a@3", "width INTEGER 2@2"}));
    EXPECT_EQ(described(job.experiments[1].parameters),
              (Lines{"kind STRING a@3", "width REAL 3.5@23"}));
}

TEST(ExperimentParameters, RefuseNamesThatCannotBeColumns) {
    const std::string rule =
        "; an experiment parameter is a column of the experiments table, so its name holds "
        "only letters, digits and '_', does not start with a digit, has at most 64 characters "
        "and is neither an SQL keyword nor one of the table's own columns (id, name, totaltime, "
        "timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, seed, setup)";
    const std::pair<std::string, std::string> cases[] = {
        {"2x", "starts with a digit"},
        {"a-b", "holds a character other than a letter, a digit or '_'"},
        {"a.b", "holds a character other than a letter, a digit or '_'"},
        {"Select", "is an SQL keyword"},
        {"order", "is an SQL keyword"},
        {"SEED", "is a column the table has already"},
        {"totaltime", "is a column the table has already"},
        {std::string(65, 'p'), "is longer than 64 characters"},
    };
    for (const auto& [name, why] : cases) {
        EXPECT_EQ(parseError(problemJob("parameter." + name + " = 1\n")),
                  kAt + "2: parameter." + name + ": '" + name + "' " + why + rule);
    }
    EXPECT_EQ(parseError(problemJob("parameter.a = 1\nparameter.a.type = REAL\n"
                                    "parameter.a.type.type = STRING\n")),
              kAt +
                  "4: parameter.a.type.type: 'a.type' holds a character other than a letter, "
                  "a digit or '_'" +
                  rule);
    EXPECT_EQ(described(parse(problemJob("parameter.type = 5\n")).experiments[0].parameters),
              (Lines{"type INTEGER 5@2"}));
    EXPECT_EQ(parse(problemJob("parameter." + std::string(64, 'p') + " = 1\n"))
                  .experiments[0]
                  .parameters.size(),
              1u);
}

TEST(ExperimentParameters, RefuseBadValuesAndTypes) {
    EXPECT_EQ(parseError(problemJob("parameter.w = x\nparameter.w.type = INTEGER\n")),
              kAt + "2: parameter.w = 'x': 'x' is not a value of type INTEGER (line 3)");
    EXPECT_EQ(parseError(problemJob("parameter.w = yes\nparameter.w.type = BOOLEAN\n")),
              kAt +
                  "2: parameter.w = 'yes': 'yes' is not a value of type BOOLEAN (line 3); use 0, "
                  "1, true or false");
    EXPECT_EQ(parseError(problemJob("parameter.w = 1\nparameter.w.type = integer\n")),
              kAt +
                  "3: parameter.w.type = 'integer' is not a type; use INTEGER, REAL, BOOLEAN, "
                  "STRING");
    EXPECT_EQ(parseError(problemJob("parameter.w.type = REAL\n")),
              kAt + "2: parameter.w.type has no effect without parameter.w");
    EXPECT_EQ(parseError(problemJob("parameter.w = a = b\n")),
              kAt +
                  "2: parameter.w = 'a = b': 'a = b' holds ' = ', which OMPL's log cannot hold "
                  "in an experiment property's value");
    EXPECT_EQ(parseError(problemJob("parameter.w =\n")),
              kAt + "2: parameter.w is empty; give the parameter's value");
    EXPECT_EQ(parseError(problemJob("parameter.w = 1\nparameter.W = 2\n")),
              kAt +
                  "3: parameter.W makes the experiment parameter 'W', as parameter.w (line 2) "
                  "does; parameter names must differ (ignoring case, as SQL columns do)");
    EXPECT_EQ(parseError(problemJob("parameter.w = 1\nparameter.w.type = sweep(REAL, STRING)\n")),
              kAt +
                  "3: parameter.w.type = 'sweep(REAL, STRING)': a parameter's type cannot sweep; "
                  "sweep() is allowed in [problem] keys, parameter.NAME and planner parameters");
}

TEST(ProblemSweeps, GiveOneExperimentPerValue) {
    const Job job = parse(problemJob("goal.theta = sweep(0, 1.5708)\n"));
    ASSERT_EQ(job.experiments.size(), 2u);
    EXPECT_EQ(experimentNames(job), (Lines{"NO_NAME_goal.theta=0", "NO_NAME_goal.theta=1.5708"}));
    EXPECT_DOUBLE_EQ(job.experiments[0].problem.goal.theta, 0);
    EXPECT_DOUBLE_EQ(job.experiments[1].problem.goal.theta, 1.5708);
    for (const ExperimentSpec& e : job.experiments) {
        EXPECT_EQ(e.declared, 0u);
        EXPECT_EQ(e.where.line, 1);
        EXPECT_EQ(e.planners.size(), 1u);
        EXPECT_EQ(e.planners[0].declared, 0u);
    }
    EXPECT_EQ(described(job.experiments[0].swept), (Lines{"goal.theta=0@2"}));
    EXPECT_EQ(described(job.experiments[1].parameters), (Lines{"goal_theta REAL 1.5708@2"}));
    EXPECT_EQ(described(job.experiments[0].parameters), (Lines{"goal_theta REAL 0@2"}));
}

TEST(ProblemSweeps, CrossKeysInFileOrderWithMeshesNamedByTheirFiles) {
    const Job job = parse(
        problemJob("name = maze\nworld = sweep(meshes/a.dae, meshes/b.dae)\nparameter.width = 2\n"
                   "longest_valid_segment_fraction = sweep(0.01 .. 0.03 step 0.01)\n"));
    EXPECT_EQ(experimentNames(job),
              (Lines{"maze_world=a.dae_longest_valid_segment_fraction=0.01",
                     "maze_world=a.dae_longest_valid_segment_fraction=0.02",
                     "maze_world=a.dae_longest_valid_segment_fraction=0.03",
                     "maze_world=b.dae_longest_valid_segment_fraction=0.01",
                     "maze_world=b.dae_longest_valid_segment_fraction=0.02",
                     "maze_world=b.dae_longest_valid_segment_fraction=0.03"}));
    const ExperimentSpec& last = job.experiments.at(5);
    EXPECT_EQ(described(last.parameters),
              (Lines{"longest_valid_segment_fraction REAL 0.03@5", "width INTEGER 2@4",
                     "world STRING meshes/b.dae@3"}));
    EXPECT_EQ(described(last.swept),
              (Lines{"world=meshes/b.dae@3", "longest_valid_segment_fraction=0.03@5"}));
    EXPECT_EQ(last.problem.world->asWritten, "meshes/b.dae");
    EXPECT_EQ(last.problem.world->where.line, 3);  // a missing mesh names the sweep's line
    // The swept context key reaches the problem and every planner instance.
    ASSERT_EQ(last.problem.context.size(), 1u);
    EXPECT_EQ(last.problem.context[0].value, "0.03");
    EXPECT_EQ(last.planners.at(0).context.at(0).value, "0.03");
}

TEST(ProblemSweeps, OfAParameterNameTheExperimentByItsName) {
    EXPECT_EQ(experimentNames(parse(problemJob("parameter.robot = sweep(a/b, c/d)\n"))),
              (Lines{"NO_NAME_robot=a_b", "NO_NAME_robot=c_d"}));
    const Job job = parse(problemJob("name = gap\nparameter.width = sweep(1, 2.5)\n"));
    EXPECT_EQ(experimentNames(job), (Lines{"gap_width=1", "gap_width=2.5"}));
    EXPECT_EQ(described(job.experiments[0].parameters), (Lines{"width REAL 1@3"}));
    EXPECT_EQ(described(job.experiments[0].swept), (Lines{"parameter.width=1@3"}));
    EXPECT_EQ(parseError(problemJob("parameter.width = sweep(1, x)\n"
                                    "parameter.width.type = INTEGER\n")),
              kAt +
                  "2: parameter.width = 'sweep(1, x)': 'x' is not a value of type INTEGER (line "
                  "3)");
    const Job flags =
        parse(problemJob("parameter.lit = sweep(true, false)\nparameter.lit.type = BOOLEAN\n"));
    EXPECT_EQ(experimentNames(flags), (Lines{"NO_NAME_lit=true", "NO_NAME_lit=false"}));
    EXPECT_EQ(described(flags.experiments[1].parameters), (Lines{"lit BOOLEAN 0@2"}));
}

TEST(ProblemSweeps, TypeTheirColumnFromAllTheirValues) {
    const Job job = parse(problemJob("threshold = sweep(1, 0.5)\nsampler = sweep(a, 2)\n"));
    ASSERT_EQ(job.experiments.size(), 4u);
    EXPECT_EQ(described(job.experiments[0].parameters),
              (Lines{"sampler STRING a@3", "threshold REAL 1@2"}));
    EXPECT_EQ(described(job.experiments[3].parameters),
              (Lines{"sampler STRING 2@3", "threshold REAL 0.5@2"}));
}

TEST(ProblemSweeps, ExpandEachExperimentInPlace) {
    const Job job =
        parse(problemJob("threshold = sweep(0.1, 0.2)\n") +
              "[experiment]\n[problem]\nname = a\n"                 // 15-17
              "[experiment]\n[problem]\nname = b\nthreshold = 1\n"  // 18-21
              "[experiment]\n[problem]\nname = c\n[planner]\nrrt.range = sweep(1, 2)\n");
    EXPECT_EQ(experimentNames(job), (Lines{"a_threshold=0.1", "a_threshold=0.2", "b",
                                           "c_threshold=0.1", "c_threshold=0.2"}));
    std::vector<std::uint32_t> declared;
    for (const ExperimentSpec& e : job.experiments) declared.push_back(e.declared);
    EXPECT_EQ(declared, (std::vector<std::uint32_t>{0, 0, 1, 2, 2}));
    EXPECT_TRUE(job.experiments[2].parameters.empty());
    EXPECT_EQ(job.experiments[3].planners.size(), 2u);
    EXPECT_EQ(job.experiments[3].where.line, 23);
}

TEST(ProblemSweeps, CheckEveryValueAsAPlainExperiment) {
    EXPECT_EQ(parseError(problemJob("threshold = sweep(1, -1)\n")),
              kAt + "2: threshold = '-1' must be 0 or more");
    EXPECT_EQ(parseError(problemJob("goal.theta = sweep(0, x)\n")),
              kAt + "2: goal.theta = 'x' is not a number");
}

TEST(ProblemSweeps, RefuseTheNameAndClashingParameters) {
    EXPECT_EQ(parseError(problemJob("name = sweep(a, b)\n")),
              kAt +
                  "2: name = 'sweep(a, b)': the name cannot sweep (the experiments a sweep makes "
                  "get its values appended to their name); sweep() is allowed in [problem] keys, "
                  "parameter.NAME and planner parameters");
    EXPECT_EQ(parseError(problemJob("parameter.goal_theta = 1\ngoal.theta = sweep(0, 1)\n")),
              kAt +
                  "3: goal.theta makes the experiment parameter 'goal_theta', as "
                  "parameter.goal_theta (line 2) does; parameter names must differ (ignoring "
                  "case, as SQL columns do)");
}

TEST(ProblemSweeps, MakeNamesOfAllowedCharactersThatMustDiffer) {
    const Job job = parse(problemJob("name = m\nsampler = sweep(a b, c*d)\n"));
    EXPECT_EQ(experimentNames(job), (Lines{"m_sampler=a_b", "m_sampler=c_d"}));
    EXPECT_EQ(described(job.experiments[0].parameters), (Lines{"sampler STRING a b@3"}));
    EXPECT_EQ(parseError(problemJob("world = sweep(a/x.dae, b/x.dae)\n")),
              kAt +
                  "2: the sweeps make the experiment name 'NO_NAME_world=x.dae' twice: for the "
                  "experiment at line 1 with world = b/x.dae and for the experiment at line 1 "
                  "with world = a/x.dae; experiment names must be unique within a job");
    EXPECT_EQ(
        parseError(kValidJob + "[experiment]\n[problem]\nname = a_w=1\n"
                               "[experiment]\n[problem]\nname = a\nparameter.w = sweep(1, 2)\n"),
        kAt +
            "21: the sweeps make the experiment name 'a_w=1' twice: for the experiment at "
            "line 18 with parameter.w = 1 and for the experiment at line 15; experiment "
            "names must be unique within a job");
    EXPECT_EQ(parseError(problemJob("name = " + std::string(120, 'n') +
                                    "\nthreshold = sweep(0.1, 0.2)\n")),
              kAt + "3: the experiment name '" + std::string(120, 'n') +
                  "_threshold=0.1' that the sweeps make is 134 characters long; experiment names "
                  "become file names, so they may have at most 128 (give a shorter name, or "
                  "shorter values)");
}

// The example of docs/jobs.md, "Sweeps and experiment parameters".
TEST(SweepDocs, ExampleExpandsAsDocumented) {
    const Job job = parse(
        "[problem]\nname = maze\nworld = sweep(meshes/maze-1.0.obj, meshes/maze-1.2.obj)\n"
        "parameter.robot_size = 1\n" +
        completed("", kProblemKeys, {}) + kBenchmark +
        "[planner]\nrrtconnect =\nrrt.range = sweep(1, 2, 4, 8)\n"
        "rrt.goal_bias = sweep(0.05 .. 0.25 step 0.05)\n");
    EXPECT_EQ(experimentNames(job), (Lines{"maze_world=maze-1.0.obj", "maze_world=maze-1.2.obj"}));
    std::size_t instances = 0;
    for (const ExperimentSpec& e : job.experiments) {
        instances += e.planners.size();
        EXPECT_EQ(described(e.parameters).size(), 2u);
        EXPECT_EQ(e.parameters.at(0).name + " " + e.parameters.at(0).type, "robot_size INTEGER");
        EXPECT_EQ(e.parameters.at(1).name + " " + e.parameters.at(1).type, "world STRING");
        EXPECT_EQ(described(e.planners.front().swept), (Lines{"range=1@18", "goal_bias=0.05@19"}));
        EXPECT_EQ(described(e.planners.at(19).swept), (Lines{"range=8@18", "goal_bias=0.25@19"}));
        EXPECT_EQ(e.planners.back().shortName, "rrtconnect");
    }
    EXPECT_EQ(instances, 42u);
}

TEST(SweepBound, RefusesAJobPastItBeforeExpandingIt) {
    const std::string job =
        problemJob("threshold = sweep(1 .. 3)\n", {}) + "rrt.range = sweep(1 .. 5000)\n";
    const ParseOptions bounded{kDefaultMaxPlannerInstances};
    try {
        parseJob(job, kJobFile, bounded);
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()),
                  kAt +
                      "16: rrt.range = 'sweep(1 .. 5000)' has 5000 values: with its sweeps the "
                      "job would have 15000 planner instances, more than the bound of 10000; "
                      "check the sweep, or run with --allow-large-sweep to confirm");
    }
    const Job confirmed = parseJob(job, kJobFile, ParseOptions{UINT64_MAX});
    EXPECT_EQ(confirmed.experiments.size(), 3u);
    EXPECT_EQ(confirmed.experiments[2].planners.size(), 5000u);
    EXPECT_EQ(confirmed.experiments[2].planners.back().params.at(0).value, "5000");
    // Exactly at the bound is fine.
    EXPECT_EQ(parseJob(plannerJob("rrt.range = sweep(1 .. 10000)\n"), kJobFile, bounded)
                  .experiments[0]
                  .planners.size(),
              10000u);
}

TEST(SweepBound, CountsWithoutOverflow) {
    const std::string huge =
        plannerJob("rrt.range = sweep(1 .. 4294967296)\nrrt.goal_bias = sweep(1 .. 4294967297)\n");
    try {
        parseJob(huge, kJobFile, ParseOptions{kDefaultMaxPlannerInstances});
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()),
                  kAt +
                      "15: rrt.goal_bias = 'sweep(1 .. 4294967297)' has 4294967297 values: with "
                      "its sweeps the job would have at least 18446744073709551615 planner "
                      "instances, more than the bound of 10000; check the sweep, or run with "
                      "--allow-large-sweep to confirm");
    }
    // Confirmed, it still cannot number its tasks, and fails before making any instance.
    EXPECT_EQ(parseError(plannerJob("rrt.range = sweep(0 .. 1e300 step 1)\n")),
              kAt +
                  "12: run_count = '3' for at least 18446744073709551615 planner instances: the "
                  "job would have more than 9223372036854775807 tasks, more than task ids can "
                  "number");
}

}  // namespace
}  // namespace bench_mpi::test
