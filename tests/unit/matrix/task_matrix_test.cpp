#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "bench_mpi/matrix.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

Job jobWith(const std::vector<std::pair<unsigned, unsigned>>& plannersAndRuns) {
    Job job;
    for (const auto& [planners, runs] : plannersAndRuns) {
        ExperimentSpec experiment;
        experiment.declared = static_cast<std::uint32_t>(job.experiments.size());
        experiment.benchmark.runCount = runs;
        experiment.planners.resize(planners);
        for (std::uint32_t p = 0; p < planners; ++p) experiment.planners[p].declared = p;
        job.experiments.push_back(experiment);
    }
    return job;
}

TEST(TaskMatrix, HoldsEveryTaskOnceWithIdsInOmplOrder) {
    const Job job = jobWith({{2, 3}, {1, 4}});
    const TaskMatrix matrix(job, 42, TaskOrder::Ompl);
    ASSERT_EQ(matrix.size(), 10u);
    for (std::uint64_t id = 0; id < 10; ++id) EXPECT_EQ(matrix.at(id).id, id);
    EXPECT_EQ(matrix.at(4).experiment, 0u);
    EXPECT_EQ(matrix.at(4).planner, 1u);
    EXPECT_EQ(matrix.at(4).run, 1u);
    EXPECT_EQ(matrix.at(9).experiment, 1u);
    EXPECT_EQ(matrix.at(9).run, 3u);
}

TEST(TaskMatrix, RoundRobinInterleavesPlannersAndExperiments) {
    const Job job = jobWith({{2, 3}, {1, 4}});
    const TaskMatrix matrix(job, 42, TaskOrder::RoundRobin);
    ASSERT_EQ(matrix.size(), 10u);
    // Run 0 of each of the three planner instances first.
    for (int i = 0; i < 3; ++i) EXPECT_EQ(matrix.at(i).run, 0u);
    std::set<std::pair<std::uint32_t, std::uint32_t>> firstThree;
    for (int i = 0; i < 3; ++i) firstThree.insert({matrix.at(i).experiment, matrix.at(i).planner});
    EXPECT_EQ(firstThree.size(), 3u);
    // Same tasks, same seeds, as in OMPL order.
    const TaskMatrix ompl(job, 42, TaskOrder::Ompl);
    for (std::uint64_t position = 0; position < matrix.size(); ++position) {
        const Task task = matrix.at(position);
        EXPECT_EQ(matrix.byId(task.id).seed, ompl.byId(task.id).seed);
        EXPECT_EQ(ompl.byId(task.id).run, task.run);
    }
}

bool operator==(const Task& a, const Task& b) {
    return a.id == b.id && a.experiment == b.experiment && a.planner == b.planner &&
           a.run == b.run && a.seed == b.seed;
}

// Tasks computed on demand are those of the matrix written out in full: every task in OMPL's
// order, and round robin as the stable sort of that list by run index.
TEST(TaskMatrix, ComputesEveryTaskAsTheWrittenOutMatrixHasIt) {
    const Job job = jobWith({{2, 3}, {3, 1}, {0, 5}, {1, 6}, {2, 3}});
    std::vector<Task> written;
    for (std::uint32_t e = 0; e < job.experiments.size(); ++e)
        for (std::uint32_t p = 0; p < job.experiments[e].planners.size(); ++p)
            for (std::uint32_t r = 0; r < job.experiments[e].benchmark.runCount; ++r)
                written.push_back(Task{written.size(), e, p, r, runSeed(42, e, p, r)});
    const TaskMatrix ompl(job, 42, TaskOrder::Ompl);
    const TaskMatrix roundRobin(job, 42, TaskOrder::RoundRobin);
    ASSERT_EQ(ompl.size(), written.size());
    ASSERT_EQ(roundRobin.size(), written.size());
    for (std::uint64_t i = 0; i < written.size(); ++i) {
        EXPECT_TRUE(ompl.at(i) == written[i]) << "position " << i;
        EXPECT_TRUE(ompl.byId(i) == written[i]) << "id " << i;
        EXPECT_TRUE(roundRobin.byId(i) == written[i]) << "id " << i;
    }
    std::stable_sort(written.begin(), written.end(),
                     [](const Task& a, const Task& b) { return a.run < b.run; });
    for (std::uint64_t i = 0; i < written.size(); ++i)
        EXPECT_TRUE(roundRobin.at(i) == written[i]) << "position " << i;
}

TEST(RunSeed, DependsOnlyOnTheTaskIdentityAndStaysInOmplsRange) {
    EXPECT_EQ(runSeed(7, 1, 2, 3), runSeed(7, 1, 2, 3));
    EXPECT_NE(runSeed(7, 1, 2, 3), runSeed(8, 1, 2, 3));
    EXPECT_NE(runSeed(7, 1, 2, 3), runSeed(7, 2, 2, 3));
    EXPECT_NE(runSeed(7, 1, 2, 3), runSeed(7, 1, 3, 3));
    std::set<std::uint32_t> seeds;
    for (std::uint32_t run = 0; run < 100000; ++run) {
        const std::uint32_t seed = runSeed(123, 0, 0, run);
        ASSERT_GE(seed, 1u);
        ASSERT_LE(seed, kMaxRunSeed);
        seeds.insert(seed);
    }
    EXPECT_EQ(seeds.size(), 100000u);  // one instance's runs never share a seed
}

// The seeds of jobs without sweeps, as runSeed gave them when its identities were the
// experiment's and planner's indices (computed with that code): existing jobs repeat.
TEST(RunSeed, OfATaskWithoutSweepsIsWhatItWasBeforeSweeps) {
    EXPECT_EQ(runSeed(42, 0, 0, 0), 1734411003u);
    EXPECT_EQ(runSeed(42, 1, 2, 3), 1002953524u);
    EXPECT_EQ(runSeed(2026, 0, 2, 9), 1560526516u);
    EXPECT_EQ(runSeed(11, 2, 1, 4), 1670508938u);
    EXPECT_EQ(runSeed(std::uint64_t{1} << 62, 7, 300, 123456), 720320401u);
    EXPECT_EQ(runSeed(9, 0, 5, 2147483561u), 1995937432u);
    const TaskMatrix matrix(jobWith({{1, 1}, {3, 4}}), 42, TaskOrder::Ompl);
    // Experiment 1, planner 2, run 3: 1 task before experiment 1, then 2 x 4.
    EXPECT_EQ(matrix.byId(1 + 2 * 4 + 3).seed, 1002953524u);
}

// A parsed job without sweeps: its tasks' seeds are those it had before sweeps (computed with
// that code: runSeed(11, experiment, planner, run)).
TEST(TaskMatrix, AShippedJobWithoutSweepsKeepsItsSeeds) {
    const Job job = parseJobFile(test::sourceDir() / "jobs" / "multi.cfg");
    ASSERT_EQ(job.seed, 11u);
    const TaskMatrix matrix(job, *job.seed, TaskOrder::Ompl);
    ASSERT_EQ(matrix.size(), 30u);  // 3 experiments x 2 planners x 5 runs
    EXPECT_EQ(matrix.byId(0).seed, 898088762u);
    EXPECT_EQ(matrix.byId(1 * 10 + 1 * 5 + 2).seed, 1710891986u);
    EXPECT_EQ(matrix.byId(2 * 10 + 1 * 5 + 4).seed, 1670508938u);
}

SweptValue swept(const std::string& key, const std::string& value) {
    return SweptValue{key, value, {"sweep.cfg", 7}};
}

// An experiment sweeping `world` over `worlds`, each with a planner sweeping `range` over
// `ranges` (declared 0) and one that sweeps nothing (declared 1, after them as OMPL orders
// rrt before rrtconnect), then an experiment without sweeps (declared 1).
Job sweptJob(const std::vector<std::string>& worlds, const std::vector<std::string>& ranges) {
    Job job;
    for (const std::string& world : worlds) {
        ExperimentSpec experiment;
        experiment.problem.name = "passage_world=" + world;
        experiment.declared = 0;
        experiment.swept = {swept("world", world)};
        experiment.benchmark.runCount = 3;
        for (const std::string& range : ranges) {
            PlannerSpec rrt;
            rrt.shortName = "rrt";
            rrt.declared = 0;
            rrt.swept = {swept("range", range)};
            experiment.planners.push_back(rrt);
        }
        PlannerSpec rrtConnect;
        rrtConnect.shortName = "rrtconnect";
        rrtConnect.declared = 1;
        experiment.planners.push_back(rrtConnect);
        job.experiments.push_back(experiment);
    }
    ExperimentSpec unswept;
    unswept.problem.name = "plain";
    unswept.declared = 1;
    unswept.benchmark.runCount = 3;
    unswept.planners.resize(2);
    unswept.planners[1].declared = 1;
    job.experiments.push_back(unswept);
    return job;
}

// Each run's seed by what it is: "experiment|planner values|run".
std::map<std::string, std::uint32_t> seedsByIdentity(const Job& job) {
    const TaskMatrix matrix(job, 77, TaskOrder::RoundRobin);
    std::map<std::string, std::uint32_t> seeds;
    for (std::uint64_t position = 0; position < matrix.size(); ++position) {
        const Task task = matrix.at(position);
        const PlannerSpec& planner = job.experiments[task.experiment].planners[task.planner];
        std::string name = job.experiments[task.experiment].problem.name + "|" + planner.shortName +
                           std::to_string(planner.declared);
        for (const SweptValue& value : planner.swept) name += " " + value.key + "=" + value.value;
        seeds[name + "|" + std::to_string(task.run)] = task.seed;
    }
    return seeds;
}

TEST(TaskMatrix, SweptValuesGiveEachInstanceItsOwnSeeds) {
    const Job job = sweptJob({"a.obj", "b.obj"}, {"2", "4"});
    const std::map<std::string, std::uint32_t> seeds = seedsByIdentity(job);
    ASSERT_EQ(seeds.size(), 2u * 3 * 3 + 2 * 3);
    std::set<std::uint32_t> distinct;
    for (const auto& [name, seed] : seeds) distinct.insert(seed);
    EXPECT_EQ(distinct.size(), seeds.size()) << "two runs share a seed";
    // The same declared planner with another value, the same value in another experiment.
    EXPECT_NE(seeds.at("passage_world=a.obj|rrt0 range=2|0"),
              seeds.at("passage_world=a.obj|rrt0 range=4|0"));
    EXPECT_NE(seeds.at("passage_world=a.obj|rrt0 range=2|0"),
              seeds.at("passage_world=b.obj|rrt0 range=2|0"));
    // Swept values count, not only the declared index: the same instance without them differs.
    Job unsweptRanges = job;
    for (ExperimentSpec& experiment : unsweptRanges.experiments)
        for (PlannerSpec& planner : experiment.planners) planner.swept.clear();
    EXPECT_NE(TaskMatrix(job, 77, TaskOrder::Ompl).byId(0).seed,
              TaskMatrix(unsweptRanges, 77, TaskOrder::Ompl).byId(0).seed);
    EXPECT_NE(seedIdentity(0, {swept("range", "2")}), seedIdentity(0, {}));
    EXPECT_NE(seedIdentity(0, {swept("range", "2")}), seedIdentity(1, {swept("range", "2")}));
    EXPECT_NE(seedIdentity(0, {swept("range", "2"), swept("goal_bias", "0.1")}),
              seedIdentity(0, {swept("range", "2"), swept("goal_bias", "0.2")}));
}

// A value added to a sweep (of a planner parameter and of a problem key) moves the instances
// and experiments after it, yet every run that was there keeps its seed.
TEST(TaskMatrix, AddingAValueToASweepKeepsTheOtherRunsSeeds) {
    const std::map<std::string, std::uint32_t> before =
        seedsByIdentity(sweptJob({"a.obj", "c.obj"}, {"2", "8"}));
    const std::map<std::string, std::uint32_t> after =
        seedsByIdentity(sweptJob({"a.obj", "b.obj", "c.obj"}, {"2", "4", "8", "16"}));
    ASSERT_EQ(before.size(), 2u * 3 * 3 + 2 * 3);
    ASSERT_EQ(after.size(), 3u * 5 * 3 + 2 * 3);
    for (const auto& [name, seed] : before) {
        ASSERT_EQ(after.count(name), 1u) << name;
        EXPECT_EQ(after.at(name), seed) << name;
    }
}

}  // namespace
}  // namespace bench_mpi
