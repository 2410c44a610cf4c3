#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <sstream>

#include "bench_mpi/recorder.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

Job twoExperimentJob(const std::filesystem::path& folder, SavePaths savePaths = SavePaths::None) {
    Job job;
    job.file = folder / "study.cfg";
    job.outputDir = folder;
    for (const char* name : {"maze", "forest"}) {
        ExperimentSpec experiment;
        experiment.problem.name = name;
        experiment.benchmark.timeLimit = 1;
        experiment.benchmark.memLimit = 100;
        experiment.benchmark.runCount = 2;
        experiment.benchmark.savePaths = savePaths;
        experiment.planners.resize(1);
        job.experiments.push_back(experiment);
    }
    return job;
}

ExperimentSetupRecord setupOf(std::uint32_t experiment) {
    ExperimentSetupRecord setup;
    setup.experiment = experiment;
    setup.setupText = "setup\n";
    setup.planners.push_back({"geometric_RRT", {{"range", "1"}}});
    return setup;
}

RunRecord runOf(const Task& task, double pathCost = 0, std::string pathText = {}) {
    RunRecord run;
    run.taskId = task.id;
    run.properties = {{"time REAL", "0.5"}, {"task id INTEGER", std::to_string(task.id)}};
    run.pathCost = pathCost;
    run.pathText = std::move(pathText);
    return run;
}

NodeRecord nodeNamed(const std::string& hostname) {
    NodeRecord node;
    node.hostname = hostname;
    node.cpuInfo = "Model name: " + hostname + " cpu\n";
    return node;
}

std::string query(const std::filesystem::path& db, const std::string& sql) {
    sqlite3* handle = nullptr;
    sqlite3_open(db.c_str(), &handle);
    std::string text;
    sqlite3_exec(
        handle, sql.c_str(),
        [](void* out, int columns, char** values, char**) {
            auto& result = *static_cast<std::string*>(out);
            for (int i = 0; i < columns; ++i)
                result +=
                    std::string(values[i] ? values[i] : "NULL") + (i + 1 < columns ? "|" : "\n");
            return 0;
        },
        &text, nullptr);
    sqlite3_close(handle);
    return text;
}

TEST(OutputFiles, FollowOmplAppNamesOrThePrefix) {
    Job job = twoExperimentJob("/data/jobs");
    job.outputDir = "/data/results";
    const OutputFiles files = outputFilesFor(job, std::nullopt);
    EXPECT_EQ(files.database, "/data/results/study.db");
    EXPECT_EQ(files.logs, (std::vector<std::filesystem::path>{"/data/results/study.maze.log",
                                                              "/data/results/study.forest.log"}));
    EXPECT_EQ(files.pathsDir, "/data/results");
    job.experiments.pop_back();
    const OutputFiles prefixed = outputFilesFor(job, std::filesystem::path("/tmp/run7"));
    EXPECT_EQ(prefixed.database, "/tmp/run7.db");
    EXPECT_EQ(prefixed.logs, std::vector<std::filesystem::path>{"/tmp/run7.log"});
}

TEST(JobRecorder, StoresRunsWithTheirWorkerAndNodeAndWritesEveryLog) {
    const test::ScratchDir dir;
    const Job job = twoExperimentJob(dir.path());
    const OutputFiles files = outputFilesFor(job, std::nullopt);
    const TaskMatrix matrix(job, 9, TaskOrder::Ompl);
    {
        JobRecorder recorder(job, 9, files, ResultStore::create(files.database));
        recorder.recordWorker(1, 100, nodeNamed("alpha"));
        recorder.recordWorker(2, 200, nodeNamed("beta"));
        recorder.recordWorker(3, 300, nodeNamed("alpha"));
        recorder.recordSetup(setupOf(0));
        recorder.recordSetup(setupOf(1));
        for (const Task& task : matrix.tasks()) {
            recorder.taskStarted(task);
            // Experiment 0 runs on alpha only (ranks 1 and 3), experiment 1 on both nodes.
            const int rank = task.experiment == 0 ? (task.run == 0 ? 1 : 3) : 1 + task.run;
            recorder.recordRun(task, runOf(task), rank);
        }
        recorder.finish();
    }
    EXPECT_EQ(query(files.database, "SELECT id, hostname FROM bench_nodes ORDER BY id"),
              "1|alpha\n2|beta\n");
    EXPECT_EQ(query(files.database, "SELECT rank, nodeid, pid FROM bench_workers ORDER BY rank"),
              "1|1|100\n2|2|200\n3|1|300\n");
    EXPECT_EQ(
        query(files.database, "SELECT task_id, worker_rank, node_id FROM runs ORDER BY task_id"),
        "0|1|1\n1|3|1\n2|1|1\n3|2|2\n");
    // One word for OMPL's reader; each node's cpuinfo under a header when there are several.
    EXPECT_EQ(query(files.database, "SELECT name, hostname FROM experiments ORDER BY id"),
              "maze|alpha\nforest|alpha,beta\n");
    EXPECT_EQ(query(files.database, "SELECT cpuinfo FROM experiments WHERE name = 'forest'"),
              "==> alpha <==\nModel name: alpha cpu\n==> beta <==\nModel name: beta cpu\n\n");
    for (const auto& log : files.logs) {
        std::ifstream in(log);
        std::string first;
        std::getline(in, first);
        EXPECT_EQ(first, "OMPL version 1.5.2") << log;
    }
}

// Workers announce in any order; the hosts are named in the order of their ranks.
TEST(JobRecorder, NamesTheNodesInTheOrderOfTheirRanks) {
    const test::ScratchDir dir;
    const Job job = twoExperimentJob(dir.path());
    const OutputFiles files = outputFilesFor(job, std::nullopt);
    const TaskMatrix matrix(job, 9, TaskOrder::Ompl);
    const std::vector<Task>& tasks = matrix.tasks();
    JobRecorder recorder(job, 9, files, ResultStore::create(files.database));
    recorder.recordWorker(2, 200, nodeNamed("beta"));
    recorder.recordWorker(1, 100, nodeNamed("alpha"));
    recorder.recordSetup(setupOf(0));
    recorder.taskStarted(tasks[0]);
    recorder.recordRun(tasks[0], runOf(tasks[0]), 2);
    recorder.taskStarted(tasks[1]);
    recorder.recordRun(tasks[1], runOf(tasks[1]), 1);
    EXPECT_EQ(query(files.database, "SELECT hostname FROM experiments WHERE name = 'maze'"),
              "alpha,beta\n");
}

// A job resumed on another machine: the experiment names the nodes of both sessions.
TEST(JobRecorder, AResumedExperimentNamesTheNodesOfEverySession) {
    const test::ScratchDir dir;
    const Job job = twoExperimentJob(dir.path());
    const OutputFiles files = outputFilesFor(job, std::nullopt);
    const TaskMatrix matrix(job, 9, TaskOrder::Ompl);
    const std::vector<Task>& tasks = matrix.tasks();
    {
        JobRecorder first(job, 9, files, ResultStore::create(files.database));
        first.recordWorker(1, 100, nodeNamed("alpha"));
        first.recordSetup(setupOf(0));
        first.taskStarted(tasks[0]);
        first.recordRun(tasks[0], runOf(tasks[0]), 1);
    }
    {
        JobRecorder resumed(job, 9, files, ResultStore::open(files.database));
        EXPECT_EQ(resumed.storedTaskIds(), std::vector<std::uint64_t>{tasks[0].id});
        resumed.recordWorker(1, 200, nodeNamed("beta"));
        resumed.recordSetup(setupOf(0));
        resumed.recordSetup(setupOf(1));
        for (std::size_t t = 1; t < tasks.size(); ++t) {
            resumed.taskStarted(tasks[t]);
            resumed.recordRun(tasks[t], runOf(tasks[t]), 1);
        }
        resumed.finish();
    }
    EXPECT_EQ(query(files.database, "SELECT name, hostname FROM experiments ORDER BY id"),
              "maze|alpha,beta\nforest|beta\n");
    EXPECT_EQ(query(files.database, "SELECT cpuinfo FROM experiments WHERE name = 'maze'"),
              "==> alpha <==\nModel name: alpha cpu\n==> beta <==\nModel name: beta cpu\n\n");
}

TEST(JobRecorder, BestPathKeepsOnlyTheCheapestFileNamedByItsRun) {
    const test::ScratchDir dir;
    Job job = twoExperimentJob(dir.path(), SavePaths::Best);
    job.experiments.pop_back();
    job.experiments[0].benchmark.runCount = 3;
    const OutputFiles files = outputFilesFor(job, std::nullopt);
    const TaskMatrix matrix(job, 9, TaskOrder::Ompl);
    JobRecorder recorder(job, 9, files, ResultStore::create(files.database));
    recorder.recordWorker(1, 1, nodeNamed("alpha"));
    recorder.recordSetup(setupOf(0));
    const double costs[] = {5, 3, 4};
    for (const Task& task : matrix.tasks())
        recorder.recordRun(
            task, runOf(task, costs[task.run], "path of run " + std::to_string(task.run) + "\n"),
            1);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "maze_geometric_RRT_0.path"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "maze_geometric_RRT_2.path"));
    std::ifstream best(dir.path() / "maze_geometric_RRT_1.path");
    std::stringstream text;
    text << best.rdbuf();
    EXPECT_EQ(text.str(), "path of run 1\n");
}

}  // namespace
}  // namespace bench_mpi
