#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bench_mpi/recorder.hpp"
#include "bench_mpi/version.hpp"
#include "database_query.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

using test::query;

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

std::vector<Task> tasksOf(const TaskMatrix& matrix) {  // by id
    std::vector<Task> tasks;
    for (std::uint64_t id = 0; id < matrix.size(); ++id) tasks.push_back(matrix.byId(id));
    return tasks;
}

// twoExperimentJob in a scratch folder, with its output files and its tasks.
struct TwoExperiments {
    test::ScratchDir dir;
    Job job = twoExperimentJob(dir.path());
    OutputFiles files = outputFilesFor(job, std::nullopt);
    TaskMatrix matrix{job, 9, TaskOrder::Ompl};
    std::vector<Task> tasks = tasksOf(matrix);
};

NodeRecord nodeNamed(const std::string& hostname) {
    NodeRecord node;
    node.hostname = hostname;
    node.cpuInfo = "Model name: " + hostname + " cpu\n";
    return node;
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

// What a resume checks is in the database from the moment it has its name: a kill at any
// instant leaves no database or one that resumes.
TEST(JobStore, HoldsTheExperimentsAndWhatAResumeChecksFromItsFirstMoment) {
    const TwoExperiments study;
    const auto& [dir, job, files, matrix, tasks] = study;
    Job described = job;
    described.text = "[problem]\nname = maze\n";
    const ResultStore store = createJobStore(described, 9, files.database);
    EXPECT_EQ(query(files.database, "SELECT id, name, runcount, seed FROM experiments"),
              "1|maze|2|9\n2|forest|2|9\n");
    EXPECT_EQ(query(files.database,
                    "SELECT key, value FROM bench_job WHERE key IN ('job text', 'seed') "
                    "ORDER BY key"),
              "job text|[problem]\nname = maze\n\nseed|9\n");
    EXPECT_EQ(
        query(files.database, "SELECT COUNT(*) FROM bench_job WHERE key = 'bench_mpi version'"),
        "1\n");
}

TEST(JobRecorder, StoresRunsWithTheirWorkerAndNodeAndWritesEveryLog) {
    const TwoExperiments study;
    const auto& [dir, job, files, matrix, tasks] = study;
    {
        JobRecorder recorder(job, files, createJobStore(job, 9, files.database));
        recorder.recordWorker(1, 100, nodeNamed("alpha"));
        recorder.recordWorker(2, 200, nodeNamed("beta"));
        recorder.recordWorker(3, 300, nodeNamed("alpha"));
        recorder.recordSetup(setupOf(0));
        recorder.recordSetup(setupOf(1));
        for (std::uint64_t id = 0; id < matrix.size(); ++id) {
            const Task task = matrix.byId(id);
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
        EXPECT_EQ(first, "OMPL version " BENCH_MPI_OMPL_VERSION) << log;
    }
}

// A job's experiment parameters (`parameter.NAME`, problem sweeps) are the experiments'
// columns after the fixed ones, and a job that resumes must have the stored ones.
TEST(JobRecorder, StoresTheExperimentParametersAndResumesOnlyWithTheSame) {
    TwoExperiments study;
    auto& [dir, job, files, matrix, tasks] = study;
    job.experiments[0].parameters = {{"goal_theta", "REAL", "1.5708", {"study.cfg", 4}},
                                     {"num_obstacles", "INTEGER", "3", {"study.cfg", 5}}};
    job.experiments[1].parameters = {{"goal_theta", "REAL", "0", {"study.cfg", 9}}};
    { JobRecorder recorder(job, files, createJobStore(job, 9, files.database)); }
    EXPECT_EQ(query(files.database,
                    "SELECT name, type FROM pragma_table_info('experiments') WHERE cid >= 12"),
              "goal_theta|REAL\nnum_obstacles|INTEGER\n");
    EXPECT_EQ(query(files.database,
                    "SELECT name, goal_theta, typeof(num_obstacles), num_obstacles FROM "
                    "experiments ORDER BY id"),
              "maze|1.5708|integer|3\nforest|0.0|null|NULL\n");

    EXPECT_NO_THROW(JobRecorder(job, files, ResultStore::open(files.database)));
    job.experiments[0].parameters[1].value = "4";
    try {
        JobRecorder resumed(job, files, ResultStore::open(files.database));
        ADD_FAILURE() << "a job with other parameters took the stored experiments";
    } catch (const StoreError& e) {
        EXPECT_EQ(std::string(e.what()),
                  files.database.string() +
                      " holds experiment 'maze' with parameters goal_theta = 1.5708, "
                      "num_obstacles = 3 where the job has goal_theta = 1.5708, num_obstacles = 4 "
                      "(they differ in num_obstacles)");
    }
}

// Workers announce in any order; the hosts are named in the order of their ranks.
TEST(JobRecorder, NamesTheNodesInTheOrderOfTheirRanks) {
    const TwoExperiments study;
    const auto& [dir, job, files, matrix, tasks] = study;
    JobRecorder recorder(job, files, createJobStore(job, 9, files.database));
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
    const TwoExperiments study;
    const auto& [dir, job, files, matrix, tasks] = study;
    {
        JobRecorder first(job, files, createJobStore(job, 9, files.database));
        first.recordWorker(1, 100, nodeNamed("alpha"));
        first.recordSetup(setupOf(0));
        first.taskStarted(tasks[0]);
        first.recordRun(tasks[0], runOf(tasks[0]), 1);
    }
    {
        JobRecorder resumed(job, files, ResultStore::open(files.database));
        const StoredTasks stored = resumed.storedTasks(matrix.size());
        EXPECT_EQ(stored.count, 1u);
        EXPECT_EQ(stored.byId, (std::vector<bool>{true, false, false, false}));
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
    JobRecorder recorder(job, files, createJobStore(job, 9, files.database));
    recorder.recordWorker(1, 1, nodeNamed("alpha"));
    recorder.recordSetup(setupOf(0));
    const double costs[] = {5, 3, 4};
    for (std::uint64_t id = 0; id < matrix.size(); ++id) {
        const Task task = matrix.byId(id);
        recorder.recordRun(
            task, runOf(task, costs[task.run], "path of run " + std::to_string(task.run) + "\n"),
            1);
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "maze_geometric_RRT_0.path"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "maze_geometric_RRT_2.path"));
    std::ifstream best(dir.path() / "maze_geometric_RRT_1.path");
    std::stringstream text;
    text << best.rdbuf();
    EXPECT_EQ(text.str(), "path of run 1\n");
}

double totalTimeOf(const std::filesystem::path& db, const std::string& experiment) {
    return std::stod(query(
        db,
        "SELECT printf('%!.17g', totaltime) FROM experiments WHERE name = '" + experiment + "'"));
}

// An experiment's totaltime is the sum of every session that worked on it.
TEST(JobRecorder, TotalTimeSumsEverySessionOfAResumedJob) {
    const TwoExperiments study;
    const auto& [dir, job, files, matrix, tasks] = study;
    auto recordTask = [&](JobRecorder& recorder, std::uint64_t id) {
        const Task task = matrix.byId(id);
        recorder.taskStarted(task);
        recorder.recordRun(task, runOf(task), 1);
    };
    auto startSession = [&](JobRecorder& recorder) {
        recorder.recordWorker(1, 100, nodeNamed("alpha"));
        recorder.recordSetup(setupOf(0));
        recorder.recordSetup(setupOf(1));
    };
    double firstMaze = 0, firstForest = 0;
    {
        JobRecorder first(job, files, createJobStore(job, 9, files.database));
        startSession(first);
        recordTask(first, 0);  // maze
        recordTask(first, 2);  // forest
        first.finish();
        firstMaze = totalTimeOf(files.database, "maze");
        firstForest = totalTimeOf(files.database, "forest");
    }
    ASSERT_GT(firstMaze, 0);
    JobRecorder resumed(job, files, ResultStore::open(files.database));
    startSession(resumed);
    recordTask(resumed, 1);  // maze only: forest's time stays the first session's
    const std::vector<ExperimentSummary> summaries = resumed.finish();
    ASSERT_GT(summaries.at(0).wallSeconds, 0);
    EXPECT_DOUBLE_EQ(totalTimeOf(files.database, "maze"), firstMaze + summaries[0].wallSeconds);
    EXPECT_DOUBLE_EQ(totalTimeOf(files.database, "forest"), firstForest);
}

// save_paths = best keeps one path per planner instance over every session of the job.
TEST(JobRecorder, BestPathIsDecidedOverEverySession) {
    const test::ScratchDir dir;
    Job job = twoExperimentJob(dir.path(), SavePaths::Best);
    job.experiments.pop_back();
    job.experiments[0].benchmark.runCount = 3;
    const OutputFiles files = outputFilesFor(job, std::nullopt);
    const TaskMatrix matrix(job, 9, TaskOrder::Ompl);
    auto session = [&](ResultStore store,
                       const std::vector<std::pair<std::uint32_t, double>>& runs) {
        JobRecorder recorder(job, files, std::move(store));
        recorder.recordWorker(1, 1, nodeNamed("alpha"));
        recorder.recordSetup(setupOf(0));
        for (const auto& [run, cost] : runs) {
            const Task task = matrix.byId(run);
            recorder.recordRun(task, runOf(task, cost, "path of run " + std::to_string(run)), 1);
        }
    };
    const auto pathOf = [&](int run) {
        return dir.path() / ("maze_geometric_RRT_" + std::to_string(run) + ".path");
    };
    session(createJobStore(job, 9, files.database), {{0, 3}});
    session(ResultStore::open(files.database), {{1, 4}});  // worse than the first session's
    EXPECT_TRUE(std::filesystem::exists(pathOf(0)));
    EXPECT_FALSE(std::filesystem::exists(pathOf(1)));
    session(ResultStore::open(files.database), {{2, 2.5}});  // better: it replaces run 0's
    EXPECT_FALSE(std::filesystem::exists(pathOf(0)));
    EXPECT_TRUE(std::filesystem::exists(pathOf(2)));
}

TEST(JobRecorder, AStoppedJobKeepsItsReasonUntilItRunsAgain) {
    const test::ScratchDir dir;
    const Job job = twoExperimentJob(dir.path());
    const OutputFiles files = outputFilesFor(job, std::nullopt);
    JobRecorder recorder(job, files, createJobStore(job, 9, files.database));
    recorder.markStopped("cannot write: No space left on device");
    EXPECT_EQ(query(files.database,
                    "SELECT key, value FROM bench_job WHERE key LIKE 'st%' "
                    "ORDER BY key"),
              "state|stopped\nstop reason|cannot write: No space left on device\n");
    recorder.setJobState("running");
    EXPECT_EQ(query(files.database, "SELECT key, value FROM bench_job WHERE key LIKE 'st%'"),
              "state|running\n");
}

// As the farm's sink, the recorder tells a run the store refuses (the worker's fault) from a
// store that cannot go on, and stores nothing of either.
TEST(JobRecorder, TellsTheFarmARefusedRunFromAFailedStore) {
    const test::ScratchDir dir;
    const Job job = twoExperimentJob(dir.path(), SavePaths::All);
    OutputFiles files = outputFilesFor(job, std::nullopt);
    files.pathsDir = dir.path() / "a file, not a folder";
    std::ofstream(files.pathsDir) << "x";
    const TaskMatrix matrix(job, 9, TaskOrder::Ompl);
    JobRecorder recorder(job, files, createJobStore(job, 9, files.database));
    recorder.recordWorker(1, 1, nodeNamed("alpha"));
    recorder.recordSetup(setupOf(0));
    const Task task = matrix.byId(0);
    RunRecord untyped = runOf(task);
    untyped.properties["untyped"] = "1";
    EXPECT_THROW(recorder.recordRun(task, untyped, 1), RunRefused);
    try {
        recorder.recordRun(task, runOf(task, 1, "1 2 3\n"), 1);
        ADD_FAILURE() << "a path that cannot be written was taken";
    } catch (const RunRefused& e) {
        ADD_FAILURE() << "refused: " << e.what();
    } catch (const SinkError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write " + files.pathsDir.string()),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(recorder.storedTasks(matrix.size()).count, 0u);
}

}  // namespace
}  // namespace bench_mpi
