#include <gtest/gtest.h>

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
    for (std::uint64_t id = 0; id < 10; ++id) EXPECT_EQ(matrix.tasks()[id].id, id);
    EXPECT_EQ(matrix.tasks()[4].experiment, 0u);
    EXPECT_EQ(matrix.tasks()[4].planner, 1u);
    EXPECT_EQ(matrix.tasks()[4].run, 1u);
    EXPECT_EQ(matrix.tasks()[9].experiment, 1u);
    EXPECT_EQ(matrix.tasks()[9].run, 3u);
}

TEST(TaskMatrix, RoundRobinInterleavesPlannersAndExperiments) {
    const Job job = jobWith({{2, 3}, {1, 4}});
    const TaskMatrix matrix(job, 42, TaskOrder::RoundRobin);
    ASSERT_EQ(matrix.size(), 10u);
    // Run 0 of each of the three planner instances first.
    for (int i = 0; i < 3; ++i) EXPECT_EQ(matrix.tasks()[i].run, 0u);
    std::set<std::pair<std::uint32_t, std::uint32_t>> firstThree;
    for (int i = 0; i < 3; ++i)
        firstThree.insert({matrix.tasks()[i].experiment, matrix.tasks()[i].planner});
    EXPECT_EQ(firstThree.size(), 3u);
    // Same tasks, same seeds, as in OMPL order.
    const TaskMatrix ompl(job, 42, TaskOrder::Ompl);
    for (const Task& task : matrix.tasks()) {
        EXPECT_EQ(matrix.byId(task.id).seed, ompl.byId(task.id).seed);
        EXPECT_EQ(ompl.byId(task.id).run, task.run);
    }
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
