#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <set>
#include <thread>

#include "bench_mpi/mpi.hpp"
#include "test_support.hpp"

namespace bench_mpi {
namespace {

using std::chrono::milliseconds;

Job smallJob(const std::filesystem::path& folder, unsigned planners, unsigned runs) {
    Job job;
    job.file = folder / "small.cfg";
    job.outputDir = folder;
    job.text = "the job text";
    ExperimentSpec experiment;
    experiment.problem.name = "small";
    experiment.benchmark.timeLimit = 1;
    experiment.benchmark.memLimit = 100;
    experiment.benchmark.runCount = runs;
    experiment.planners.resize(planners);
    job.experiments.push_back(experiment);
    return job;
}

// A recorder for smallJob, with the setup already recorded (as the master's caller does).
struct Recording {
    Recording(const test::ScratchDir& dir, const Job& job)
        : files(outputFilesFor(job, std::nullopt)),
          recorder(job, 3, files, ResultStore::create(files.database)) {
        ExperimentSetupRecord setup;
        for (std::size_t p = 0; p < job.experiments[0].planners.size(); ++p)
            setup.planners.push_back({"geometric_P" + std::to_string(p), {}});
        recorder.recordSetup(setup);
        (void)dir;
    }
    OutputFiles files;
    JobRecorder recorder;
};

RunRecord resultFor(const Task& task) {
    RunRecord run;
    run.taskId = task.id;
    run.properties = {{"time REAL", "0.001"}, {"task id INTEGER", std::to_string(task.id)}};
    return run;
}

class EchoExecutor : public TaskExecutor {
  public:
    RunRecord run(const Task& task) override { return resultFor(task); }
};

// The rows `sql` selects, one line each, values joined by '|'.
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

// Runs `worker` (a real one, with an EchoExecutor) on `transport` in a thread of its own.
std::thread echoWorker(Transport& transport) {
    return std::thread([&transport] {
        runWorker(transport, NodeRecord{},
                  [](const JobSource&) { return std::make_unique<EchoExecutor>(); });
    });
}

// The first batch of tasks the master sends to `worker`.
std::vector<Task> firstTasks(Transport& worker) {
    while (true) {
        const auto envelope = worker.receive(milliseconds(5000));
        if (!envelope) throw std::runtime_error("the master went silent");
        if (envelope->kind == MessageKind::Tasks) return decode<TaskBatch>(envelope->payload).tasks;
    }
}

// Whether the master sends `worker` Stop (after whatever else it still sends).
bool sentHome(Transport& worker) {
    for (auto envelope = worker.receive(milliseconds(5000)); envelope;
         envelope = worker.receive(milliseconds(5000)))
        if (envelope->kind == MessageKind::Stop) return true;
    return false;
}

TEST(Messages, RoundTripThroughTheirEncoding) {
    RunRecord run = resultFor(Task{7, 0, 1, 2, 99});
    run.progressNames = {"best cost REAL", "time REAL"};
    run.progress = {{"inf", "0.05"}, {"3.5", "0.1"}};
    run.pathText = "1 2 3 \n";
    const RunRecord back = decode<RunRecord>(encode(run));
    EXPECT_EQ(back.taskId, 7u);
    EXPECT_EQ(back.properties, run.properties);
    EXPECT_EQ(back.progress, run.progress);
    EXPECT_EQ(back.pathText, run.pathText);
    TaskBatch batch{{Task{1, 2, 3, 4, 5}}};
    const TaskBatch tasks = decode<TaskBatch>(encode(batch));
    ASSERT_EQ(tasks.tasks.size(), 1u);
    EXPECT_EQ(tasks.tasks[0].seed, 5u);
    EXPECT_THROW(decode<RunRecord>("garbage"), std::runtime_error);
}

TEST(Farm, MasterAndLocalWorkerRunEveryTaskOnce) {
    const test::ScratchDir dir;
    const Job job = smallJob(dir.path(), 3, 20);
    Recording recording(dir, job);
    const TaskMatrix matrix(job, 3, TaskOrder::RoundRobin);
    LocalLink link;
    std::thread worker([&] {
        runWorker(link.worker(), NodeRecord{}, [](const JobSource& start) {
            EXPECT_EQ(start.text, "the job text");
            return std::make_unique<EchoExecutor>();
        });
    });
    std::set<std::uint64_t> stored;
    MasterOptions options;
    options.start = JobSource{job.file.string(), job.text, {}};
    options.onRunStored = [&](const Task& task, const RunRecord&) {
        EXPECT_TRUE(stored.insert(task.id).second) << "task " << task.id << " stored twice";
    };
    const MasterReport report = runMaster(link.master(), matrix, recording.recorder, options);
    worker.join();
    EXPECT_EQ(report.runsStored, 60u);
    EXPECT_EQ(stored.size(), 60u);
    EXPECT_EQ(report.rejectedResults, 0u);
}

// The test plays the worker: the master must reject a result for a task it never gave out,
// one for a task that does not exist, and a second result for a finished task.
TEST(Farm, MasterRejectsUnknownDuplicateAndUnassignedResults) {
    const test::ScratchDir dir;
    const Job job = smallJob(dir.path(), 1, 3);
    Recording recording(dir, job);
    const TaskMatrix matrix(job, 3, TaskOrder::Ompl);
    LocalLink link;
    MasterReport report;
    std::thread master(
        [&] { report = runMaster(link.master(), matrix, recording.recorder, MasterOptions{}); });
    Transport& worker = link.worker();
    worker.send(0, MessageKind::Hello, encode(WorkerHello{}));
    std::vector<Task> given;
    bool stopped = false;
    bool sentBad = false;
    while (!stopped) {
        const auto envelope = worker.receive(milliseconds(5000));
        ASSERT_TRUE(envelope) << "the master went silent";
        if (envelope->kind == MessageKind::Stop) stopped = true;
        if (envelope->kind != MessageKind::Tasks) continue;
        for (const Task& task : decode<TaskBatch>(envelope->payload).tasks) {
            if (!sentBad) {
                worker.send(0, MessageKind::Result, encode(resultFor(Task{99, 0, 0, 0, 1})));
                const Task other = matrix.byId(task.id == 0 ? 1 : 0);
                worker.send(0, MessageKind::Result, encode(resultFor(other)));  // not given
                sentBad = true;
            }
            given.push_back(task);
            // A second result for every task but the last (after which the master stops).
            if (given.size() < matrix.size())
                worker.send(0, MessageKind::Result, encode(resultFor(task)));
            worker.send(0, MessageKind::Result, encode(resultFor(task)));
        }
    }
    master.join();
    EXPECT_EQ(report.runsStored, 3u);
    EXPECT_EQ(report.rejectedResults, 2u + 2u);
}

TEST(Farm, AWorkerThatCannotStartIsAFailureOfTheJob) {
    const test::ScratchDir dir;
    const Job job = smallJob(dir.path(), 1, 2);
    Recording recording(dir, job);
    const TaskMatrix matrix(job, 3, TaskOrder::Ompl);
    LocalLink link;
    std::thread worker([&] {
        runWorker(link.worker(), NodeRecord{},
                  [](const JobSource&) -> std::unique_ptr<TaskExecutor> {
                      throw std::runtime_error("mesh missing on this node");
                  });
    });
    try {
        runMaster(link.master(), matrix, recording.recorder, MasterOptions{});
        ADD_FAILURE() << "the master went on without workers";
    } catch (const FarmError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "every worker failed (rank 1: mesh missing on this node); 2 runs were not done");
    }
    worker.join();
}

// A path file that cannot be written is the master's failure, not the worker's: it stops at
// once with the reason, handing out nothing more, and nothing of that task is stored.
TEST(Farm, AFailureToStoreStopsTheMasterWithItsReason) {
    const test::ScratchDir dir;
    Job job = smallJob(dir.path(), 1, 5);
    job.experiments[0].benchmark.savePaths = SavePaths::All;
    OutputFiles files = outputFilesFor(job, std::nullopt);
    files.pathsDir = dir.path() / "a file, not a folder";
    std::ofstream(files.pathsDir) << "x";
    JobRecorder recorder(job, 3, files, ResultStore::create(files.database));
    ExperimentSetupRecord setup;
    setup.planners.push_back({"geometric_P0", {}});
    recorder.recordSetup(setup);
    const TaskMatrix matrix(job, 3, TaskOrder::Ompl);
    LocalLink link;
    MasterReport report;
    std::thread master(
        [&] { report = runMaster(link.master(), matrix, recorder, MasterOptions{}); });
    Transport& worker = link.worker();
    worker.send(0, MessageKind::Hello, encode(WorkerHello{}));
    std::optional<Envelope> tasks;
    while (!tasks || tasks->kind != MessageKind::Tasks) {
        tasks = worker.receive(milliseconds(5000));
        ASSERT_TRUE(tasks) << "the master went silent";
    }
    const Task first = decode<TaskBatch>(tasks->payload).tasks.at(0);
    RunRecord run = resultFor(first);
    run.pathText = "1 2 3\n";
    worker.send(0, MessageKind::Result, encode(run));
    master.join();
    EXPECT_NE(report.storeFailure.find("cannot write " + files.pathsDir.string()),
              std::string::npos)
        << report.storeFailure;
    EXPECT_EQ(report.runsStored, 0u);
    EXPECT_EQ(recorder.storedTasks(matrix.size()).count, 0u);
    // Nothing was in flight any more, so the worker was sent home; no task came after the first.
    for (auto envelope = worker.receive(milliseconds(0)); envelope;
         envelope = worker.receive(milliseconds(0)))
        EXPECT_NE(envelope->kind, MessageKind::Tasks);
}

// A result whose contents the store refuses costs its task one truthful row, and the job goes
// on: the task is done, as a crash that says why.
TEST(Farm, AResultTheStoreRefusesIsStoredAsACrash) {
    const test::ScratchDir dir;
    const Job job = smallJob(dir.path(), 1, 2);
    Recording recording(dir, job);
    const TaskMatrix matrix(job, 3, TaskOrder::Ompl);
    LocalLink link;
    MasterReport report;
    std::thread master(
        [&] { report = runMaster(link.master(), matrix, recording.recorder, MasterOptions{}); });
    Transport& worker = link.worker();
    worker.send(0, MessageKind::Hello, encode(WorkerHello{}));
    for (bool stopped = false; !stopped;) {
        const auto envelope = worker.receive(milliseconds(5000));
        ASSERT_TRUE(envelope) << "the master went silent";
        stopped = envelope->kind == MessageKind::Stop;
        if (envelope->kind != MessageKind::Tasks) continue;
        for (const Task& task : decode<TaskBatch>(envelope->payload).tasks) {
            RunRecord run = resultFor(task);
            if (task.id == 0) run.properties["untyped"] = "1";  // no type word
            worker.send(0, MessageKind::Result, encode(run));
        }
    }
    master.join();
    EXPECT_EQ(report.rejectedResults, 1u);
    EXPECT_EQ(report.runsStored, 2u);
    EXPECT_TRUE(report.storeFailure.empty()) << report.storeFailure;
    EXPECT_EQ(
        query(recording.files.database,
              "SELECT task_id, run_seed, status, termination, solved, time FROM runs "
              "ORDER BY task_id"),
        "0|" + std::to_string(matrix.byId(0).seed) + "|7|7|0|NULL\n1|NULL|NULL|NULL|NULL|0.001\n");
    const std::string console =
        query(recording.files.database,
              "SELECT output FROM bench_console JOIN runs ON runs.id = runid WHERE task_id = 0");
    EXPECT_NE(console.find("could not be stored"), std::string::npos) << console;
    EXPECT_NE(console.find("untyped"), std::string::npos) << console;
}

// Bytes that are no result mean the worker's channel is broken: it is failed (once, whatever it
// sends after) and sent home, and the task it held goes to another worker.
TEST(Farm, AResultThatCannotBeReadFailsItsWorker) {
    const test::ScratchDir dir;
    const Job job = smallJob(dir.path(), 2, 5);
    Recording recording(dir, job);
    const TaskMatrix matrix(job, 3, TaskOrder::Ompl);
    LocalLink link(2);
    std::multiset<std::uint64_t> stored;
    MasterOptions options;
    options.onRunStored = [&](const Task& task, const RunRecord&) { stored.insert(task.id); };
    MasterReport report;
    std::thread master(
        [&] { report = runMaster(link.master(), matrix, recording.recorder, options); });
    Transport& broken = link.worker(1);
    broken.send(0, MessageKind::Hello, encode(WorkerHello{}));
    const std::vector<Task> held = firstTasks(broken);  // before rank 2 is there to take them
    broken.send(0, MessageKind::Result, "not a result");
    broken.send(0, MessageKind::Failure, encode(WorkerFailure{"and then it failed"}));
    std::thread healthy = echoWorker(link.worker(2));  // its hello comes after those two
    EXPECT_TRUE(sentHome(broken));
    master.join();
    healthy.join();
    EXPECT_EQ(report.failedWorkers, 1);
    EXPECT_EQ(report.rejectedResults, 1u);
    EXPECT_EQ(report.runsStored, matrix.size());
    EXPECT_EQ(stored.size(), matrix.size());
    for (std::uint64_t id = 0; id < matrix.size(); ++id) EXPECT_EQ(stored.count(id), 1u) << id;
    for (const Task& task : held)
        EXPECT_EQ(query(recording.files.database,
                        "SELECT worker_rank FROM runs WHERE task_id = " + std::to_string(task.id)),
                  "2\n");
}

// A hello that cannot be read: that worker is failed and sent home, the others do the job.
TEST(Farm, AHelloThatCannotBeReadFailsItsWorker) {
    const test::ScratchDir dir;
    const Job job = smallJob(dir.path(), 1, 3);
    Recording recording(dir, job);
    const TaskMatrix matrix(job, 3, TaskOrder::Ompl);
    LocalLink link(2);
    MasterReport report;
    std::thread master(
        [&] { report = runMaster(link.master(), matrix, recording.recorder, MasterOptions{}); });
    link.worker(1).send(0, MessageKind::Hello, "not a hello");
    std::thread healthy = echoWorker(link.worker(2));
    EXPECT_TRUE(sentHome(link.worker(1)));
    master.join();
    healthy.join();
    EXPECT_EQ(report.failedWorkers, 1);
    EXPECT_EQ(report.runsStored, matrix.size());
}

}  // namespace
}  // namespace bench_mpi
