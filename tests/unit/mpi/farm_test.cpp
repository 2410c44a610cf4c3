#include <gtest/gtest.h>

#include <map>
#include <set>
#include <thread>

#include "bench_mpi/mpi.hpp"
#include "protocol.hpp"

namespace bench_mpi::mpi {
namespace {

using std::chrono::milliseconds;

Job smallJob(unsigned planners, unsigned runs) {
    Job job;
    job.file = "small.cfg";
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

// What the master hands over, kept in memory. Like the job's store, it refuses a run with a
// property that has no type word; once `failure` is set, it stores nothing more.
class MemorySink : public ResultSink {
  public:
    struct StoredRun {
        int rank = 0;
        RunRecord run;
    };

    void recordWorker(int rank, long, const NodeRecord&) override { workers.insert(rank); }
    void taskStarted(const Task&) override {}
    void recordRun(const Task& task, RunRecord run, int rank) override {
        if (!failure.empty()) throw SinkError(failure);
        for (const auto& [name, value] : run.properties)
            if (name.find(' ') == std::string::npos)
                throw RunRefused("the property '" + name + "' has no type");
        runs[task.id] = {rank, std::move(run)};
    }

    std::string failure;
    std::set<int> workers;
    std::map<std::uint64_t, StoredRun> runs;  // by task id
};

RunRecord resultFor(const Task& task) {
    RunRecord run;
    run.taskId = task.id;
    run.properties = {{"time REAL", "0.001"}, {"task id INTEGER", std::to_string(task.id)}};
    return run;
}

TaskExecutor echoExecutor() { return resultFor; }

// Runs a real worker, with echoExecutor, on `transport` in a thread of its own.
std::thread echoWorker(Transport& transport) {
    return std::thread([&transport] {
        runWorker(transport, NodeRecord{}, [](const JobSource&) { return echoExecutor(); });
    });
}

// runMaster in a thread of its own, over a link to `workers` workers, into a MemorySink.
struct MasterThread {
    MasterThread(const Job& job, int workers = 1, MasterOptions masterOptions = {},
                 TaskOrder order = TaskOrder::Ompl)
        : matrix(job, 3, order), link(workers), options(std::move(masterOptions)) {
        thread = std::thread([this] { report = runMaster(link.master(), matrix, sink, options); });
    }
    const MasterReport& join() {
        thread.join();
        return report;
    }

    const TaskMatrix matrix;
    LocalLink link;
    MemorySink sink;
    const MasterOptions options;
    MasterReport report;
    std::thread thread;
};

void sayHello(Transport& worker) { worker.send(0, MessageKind::Hello, encode(WorkerHello{})); }

void sendResult(Transport& worker, const RunRecord& run) {
    worker.send(0, MessageKind::Result, encode(run));
}

// The first batch of tasks the master sends to `worker`.
std::vector<Task> firstTasks(Transport& worker) {
    while (true) {
        const auto envelope = worker.receive(milliseconds(5000));
        if (!envelope) throw std::runtime_error("the master went silent");
        if (envelope->kind == MessageKind::Tasks) return decode<TaskBatch>(envelope->payload).tasks;
    }
}

// Plays the worker until the master sends Stop: `answer` gets every task handed out.
void answerUntilStop(Transport& worker, const std::function<void(const Task&)>& answer) {
    for (bool stopped = false; !stopped;) {
        const auto envelope = worker.receive(milliseconds(5000));
        ASSERT_TRUE(envelope) << "the master went silent";
        stopped = envelope->kind == MessageKind::Stop;
        if (envelope->kind != MessageKind::Tasks) continue;
        for (const Task& task : decode<TaskBatch>(envelope->payload).tasks) answer(task);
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
    const Job job = smallJob(3, 20);
    std::set<std::uint64_t> stored;
    MasterOptions options;
    options.start = JobSource{job.file.string(), job.text, {}};
    options.onRunStored = [&](const Task& task, const RunRecord&) {
        EXPECT_TRUE(stored.insert(task.id).second) << "task " << task.id << " stored twice";
    };
    MasterThread master(job, 1, options, TaskOrder::RoundRobin);
    runWorker(master.link.worker(), NodeRecord{}, [](const JobSource& start) {
        EXPECT_EQ(start.text, "the job text");
        return echoExecutor();
    });
    const MasterReport& report = master.join();
    EXPECT_EQ(report.runsStored, 60u);
    EXPECT_EQ(stored.size(), 60u);
    EXPECT_EQ(master.sink.runs.size(), 60u);
    EXPECT_EQ(master.sink.workers, std::set<int>{1});
    EXPECT_EQ(report.rejectedResults, 0u);
}

// The test plays the worker: the master must reject a result for a task it never gave out,
// one for a task that does not exist, and a second result for a finished task.
TEST(Farm, MasterRejectsUnknownDuplicateAndUnassignedResults) {
    MasterThread master(smallJob(1, 3));
    Transport& worker = master.link.worker();
    sayHello(worker);
    std::vector<Task> given;
    answerUntilStop(worker, [&](const Task& task) {
        if (given.empty()) {
            sendResult(worker, resultFor(Task{99, 0, 0, 0, 1}));
            sendResult(worker, resultFor(master.matrix.byId(task.id == 0 ? 1 : 0)));  // not given
        }
        given.push_back(task);
        // A second result for every task but the last (after which the master stops).
        if (given.size() < master.matrix.size()) sendResult(worker, resultFor(task));
        sendResult(worker, resultFor(task));
    });
    const MasterReport& report = master.join();
    EXPECT_EQ(report.runsStored, 3u);
    EXPECT_EQ(report.rejectedResults, 2u + 2u);
}

TEST(Farm, AWorkerThatCannotStartIsAFailureOfTheJob) {
    const Job job = smallJob(1, 2);
    const TaskMatrix matrix(job, 3, TaskOrder::Ompl);
    LocalLink link;
    MemorySink sink;
    std::thread worker([&] {
        runWorker(link.worker(), NodeRecord{}, [](const JobSource&) -> TaskExecutor {
            throw std::runtime_error("mesh missing on this node");
        });
    });
    try {
        runMaster(link.master(), matrix, sink, MasterOptions{});
        ADD_FAILURE() << "the master went on without workers";
    } catch (const FarmError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "every worker failed (rank 1: mesh missing on this node); 2 runs were not done");
    }
    worker.join();
}

// A sink that cannot store (a full disk) stops the master at once with its reason, handing
// out nothing more.
TEST(Farm, AFailureToStoreStopsTheMasterWithItsReason) {
    MasterThread master(smallJob(1, 5));
    master.sink.failure = "cannot write small_geometric_P0_0.path: Not a directory";
    Transport& worker = master.link.worker();
    sayHello(worker);
    sendResult(worker, resultFor(firstTasks(worker).at(0)));
    const MasterReport& report = master.join();
    EXPECT_EQ(report.storeFailure, master.sink.failure);
    EXPECT_EQ(report.runsStored, 0u);
    EXPECT_TRUE(master.sink.runs.empty());
    // Nothing was in flight any more, so the worker was sent home; no task came after the first.
    for (auto envelope = worker.receive(milliseconds(0)); envelope;
         envelope = worker.receive(milliseconds(0)))
        EXPECT_NE(envelope->kind, MessageKind::Tasks);
}

// A result whose contents the sink refuses costs its task one truthful row, and the job goes
// on: the task is done, as a crash that says why.
TEST(Farm, AResultTheSinkRefusesIsStoredAsACrash) {
    MasterThread master(smallJob(1, 2));
    Transport& worker = master.link.worker();
    sayHello(worker);
    answerUntilStop(worker, [&](const Task& task) {
        RunRecord run = resultFor(task);
        if (task.id == 0) run.properties["untyped"] = "1";  // no type word
        sendResult(worker, run);
    });
    const MasterReport& report = master.join();
    EXPECT_EQ(report.rejectedResults, 1u);
    EXPECT_EQ(report.runsStored, 2u);
    EXPECT_TRUE(report.storeFailure.empty()) << report.storeFailure;
    const RunRecord& crash = master.sink.runs.at(0).run;
    EXPECT_EQ(crash.properties,
              (PropertyMap{{"task id INTEGER", "0"},
                           {"run seed INTEGER", std::to_string(master.matrix.byId(0).seed)},
                           {"status ENUM", "7"},
                           {"termination ENUM", "7"},
                           {"solved BOOLEAN", "0"}}));
    EXPECT_NE(crash.consoleTail.find("could not be stored"), std::string::npos)
        << crash.consoleTail;
    EXPECT_NE(crash.consoleTail.find("untyped"), std::string::npos) << crash.consoleTail;
    EXPECT_EQ(master.sink.runs.at(1).run.properties, resultFor(master.matrix.byId(1)).properties);
}

// Bytes that are no result mean the worker's channel is broken: it is failed (once, whatever it
// sends after) and sent home, and the task it held goes to another worker.
TEST(Farm, AResultThatCannotBeReadFailsItsWorker) {
    std::multiset<std::uint64_t> stored;
    MasterOptions options;
    options.onRunStored = [&](const Task& task, const RunRecord&) { stored.insert(task.id); };
    MasterThread master(smallJob(2, 5), 2, options);
    Transport& broken = master.link.worker(1);
    sayHello(broken);
    const std::vector<Task> held = firstTasks(broken);  // before rank 2 is there to take them
    broken.send(0, MessageKind::Result, "not a result");
    broken.send(0, MessageKind::Failure, encode(WorkerFailure{"and then it failed"}));
    std::thread healthy = echoWorker(master.link.worker(2));  // its hello comes after those two
    EXPECT_TRUE(sentHome(broken));
    const MasterReport& report = master.join();
    healthy.join();
    EXPECT_EQ(report.failedWorkers, 1);
    EXPECT_EQ(report.rejectedResults, 1u);
    EXPECT_EQ(report.runsStored, master.matrix.size());
    EXPECT_EQ(stored.size(), master.matrix.size());
    for (std::uint64_t id = 0; id < master.matrix.size(); ++id)
        EXPECT_EQ(stored.count(id), 1u) << id;
    for (const Task& task : held) EXPECT_EQ(master.sink.runs.at(task.id).rank, 2) << task.id;
}

// A hello that cannot be read: that worker is failed and sent home, the others do the job.
TEST(Farm, AHelloThatCannotBeReadFailsItsWorker) {
    MasterThread master(smallJob(1, 3), 2);
    master.link.worker(1).send(0, MessageKind::Hello, "not a hello");
    std::thread healthy = echoWorker(master.link.worker(2));
    EXPECT_TRUE(sentHome(master.link.worker(1)));
    const MasterReport& report = master.join();
    healthy.join();
    EXPECT_EQ(report.failedWorkers, 1);
    EXPECT_EQ(report.runsStored, master.matrix.size());
    EXPECT_EQ(master.sink.workers, std::set<int>{2});
}

}  // namespace
}  // namespace bench_mpi::mpi
