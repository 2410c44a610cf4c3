#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "bench_mpi/matrix.hpp"

namespace bench_mpi {
namespace {

Job jobWith(const std::vector<std::pair<unsigned, unsigned>>& plannersAndRuns) {
    Job job;
    for (const auto& [planners, runs] : plannersAndRuns) {
        ExperimentSpec experiment;
        experiment.benchmark.runCount = runs;
        experiment.planners.resize(planners);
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

}  // namespace
}  // namespace bench_mpi
