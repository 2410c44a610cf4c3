#include <sys/resource.h>

#include <algorithm>
#include <deque>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "protocol.hpp"

namespace bench_mpi {

using namespace mpi;  // the protocol
namespace {

using Clock = std::chrono::steady_clock;

// Tasks a worker holds at once: one for runs longer than the latency budget (pure dynamic
// scheduling), more for runs shorter than a round trip, so workers never wait on messages.
constexpr double kLatencyBudgetSeconds = 0.002;
constexpr std::size_t kMaxTasksInFlight = 64;

// How long a stopping master still stores arriving results: mpirun kills every rank about
// a second (odls_base_sigkill_timeout) after it forwards SIGTERM.
constexpr std::chrono::milliseconds kStopWindow{200};

struct WorkerState {
    bool started = false;
    bool gone = false;  // failed, or refused
    std::deque<std::uint64_t> inFlight;
    Clock::time_point lastActivity;
    double meanRunSeconds = -1;  // exponential average; negative until measured

    std::size_t depth() const {
        if (meanRunSeconds < 0) return 1;
        const double extra = kLatencyBudgetSeconds / std::max(meanRunSeconds, 1e-6);
        return std::min(kMaxTasksInFlight, 1 + static_cast<std::size_t>(extra));
    }
};

// The row of a task whose result the sink refused: status Crash, and the sink's reason as its
// console tail.
RunRecord malformedResultRow(const Task& task, const std::string& reason) {
    return unfinishedRun(task.id, task.seed, Termination::MalformedResult, std::nullopt,
                         "bench_mpi: the worker's result could not be stored: " + reason + "\n");
}

double cpuSecondsOf(int who) {
    rusage usage{};
    getrusage(who, &usage);
    return cpuSeconds(usage);
}

class Master {
  public:
    Master(Transport& transport, const TaskMatrix& matrix, ResultSink& sink,
           const MasterOptions& options)
        : transport_(transport),
          matrix_(matrix),
          sink_(sink),
          options_(options),
          workers_(static_cast<std::size_t>(transport.workerCount()) + 1),
          done_(options.alreadyStored.byId),
          alreadyDone_(options.alreadyStored.count) {
        done_.resize(matrix.size(), false);
    }

    MasterReport run() {
        const auto start = Clock::now();
        const double threadCpuAtStart = cpuSecondsOf(RUSAGE_THREAD);
        const double processCpuAtStart = cpuSecondsOf(RUSAGE_SELF);
        std::optional<Clock::time_point> stopBy;
        while (report_.runsStored + alreadyDone_ < matrix_.size()) {
            if (!stopBy && options_.stopRequested && options_.stopRequested()) {
                stopBy = Clock::now() + kStopWindow;
                report_.stopped = true;
            }
            if (stopBy && (inFlight() == 0 || Clock::now() >= *stopBy)) break;
            if (liveWorkers() == 0 && !waitingForHellos())
                throw FarmError("every worker failed (" + failures_ + "); " +
                                std::to_string(matrix_.size() - report_.runsStored - alreadyDone_) +
                                " runs were not done");
            const auto wait =
                stopBy ? std::chrono::milliseconds(10) : std::chrono::milliseconds(200);
            try {
                if (auto envelope = transport_.receive(wait)) handle(*envelope);
            } catch (const SinkError& e) {
                // Ours, not a worker's: no task can count as done any more.
                report_.storeFailure = e.what();
                break;
            }
        }
        report_.runsInFlight = inFlight();
        if (report_.runsInFlight == 0)
            for (int rank = 1; rank < static_cast<int>(workers_.size()); ++rank)
                if (!workers_[rank].gone) transport_.send(rank, MessageKind::Stop, {});
        report_.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        report_.threadCpuSeconds = cpuSecondsOf(RUSAGE_THREAD) - threadCpuAtStart;
        report_.processCpuSeconds = cpuSecondsOf(RUSAGE_SELF) - processCpuAtStart;
        return report_;
    }

  private:
    std::uint64_t inFlight() const {
        std::uint64_t count = 0;
        for (const WorkerState& worker : workers_) count += worker.inFlight.size();
        return count;
    }

    int liveWorkers() const {
        return static_cast<int>(std::count_if(workers_.begin() + 1, workers_.end(),
                                              [](const WorkerState& w) { return !w.gone; }));
    }
    bool waitingForHellos() const {
        return std::any_of(workers_.begin() + 1, workers_.end(),
                           [](const WorkerState& w) { return !w.started && !w.gone; });
    }

    void handle(const Envelope& envelope) {
        if (envelope.peer <= 0 || envelope.peer >= static_cast<int>(workers_.size())) return;
        switch (envelope.kind) {
            case MessageKind::Hello:
                if (const auto hello = decodeFrom<WorkerHello>(envelope, "a hello"))
                    welcome(envelope.peer, *hello);
                return;
            case MessageKind::Result:
                if (const auto run = decodeFrom<RunRecord>(envelope, "a result"))
                    store(envelope.peer, *run);
                return;
            case MessageKind::Failure: {
                std::string message;
                try {
                    message = decode<WorkerFailure>(envelope.payload).message;
                } catch (const std::runtime_error& e) {
                    message = std::string("a failure that cannot be read (") + e.what() + ")";
                }
                return lose(envelope.peer, message);
            }
            default:
                break;
        }
        std::cerr << "bench_mpi: warning: rank " << envelope.peer
                  << " sent an unexpected message (kind " << static_cast<int>(envelope.kind)
                  << "); ignored\n";
    }

    // The body of a hello or a result; nothing if it cannot be read (its worker is then lost).
    template <class Body>
    std::optional<Body> decodeFrom(const Envelope& envelope, const std::string& what) {
        try {
            return decode<Body>(envelope.payload);
        } catch (const std::runtime_error& e) {
            loseBrokenChannel(envelope.peer, what, e);
            return std::nullopt;
        }
    }

    void reject(int rank, const std::string& what) {
        ++report_.rejectedResults;
        std::cerr << "bench_mpi: warning: rank " << rank << " sent " << what << "; rejected\n";
    }

    // Bytes that are no message mean the worker's channel is broken: nothing it sends can be
    // trusted to answer its tasks, so it is failed (its tasks go to the others) and sent home.
    void loseBrokenChannel(int rank, const std::string& what, const std::runtime_error& why) {
        if (workers_[rank].gone) return reject(rank, what + " after it was given up");
        ++report_.rejectedResults;
        lose(rank, "sent " + what + " that cannot be read (" + why.what() + ")");
        transport_.send(rank, MessageKind::Stop, {});
    }

    void welcome(int rank, const WorkerHello& hello) {
        WorkerState& worker = workers_[rank];
        if (hello.protocol != kProtocolVersion) {
            std::cerr << "bench_mpi: warning: rank " << rank << " speaks protocol "
                      << hello.protocol << ", not " << kProtocolVersion << " (bench_mpi "
                      << hello.node.benchMpiVersion << "); not used\n";
            worker.gone = true;
            transport_.send(rank, MessageKind::Stop, {});
            return;
        }
        sink_.recordWorker(rank, hello.pid, hello.node);
        worker.started = true;
        transport_.send(rank, MessageKind::Start, encode(options_.start));
        refill(rank);
    }

    void store(int rank, const RunRecord& run) {
        const std::uint64_t id = run.taskId;
        WorkerState& worker = workers_[rank];
        const auto held = std::find(worker.inFlight.begin(), worker.inFlight.end(), id);
        if (id >= matrix_.size() || done_[id] || held == worker.inFlight.end()) {
            return reject(rank, "a result for task " + std::to_string(id) +
                                    (id >= matrix_.size() ? ", which does not exist"
                                     : done_[id]          ? ", which is already stored"
                                     : worker.gone        ? ", after it was given up"
                                                          : ", which it was not given"));
        }
        const Task task = matrix_.byId(id);
        const RunRecord* stored = &run;
        RunRecord malformed;
        try {
            sink_.recordRun(task, run, rank);
        } catch (const RunRefused& e) {
            // The task is done all the same, as one row that says what happened: running it
            // again would most likely give the same result.
            ++report_.rejectedResults;
            std::cerr << "bench_mpi: warning: rank " << rank << " sent a result for task " << id
                      << " that cannot be stored (" << e.what() << "); stored as a crash\n";
            malformed = malformedResultRow(task, e.what());
            sink_.recordRun(task, malformed, rank);
            stored = &malformed;
        }
        done_[id] = true;
        ++report_.runsStored;
        worker.inFlight.erase(held);
        const auto now = Clock::now();
        const double seconds = std::chrono::duration<double>(now - worker.lastActivity).count();
        worker.meanRunSeconds =
            worker.meanRunSeconds < 0 ? seconds : 0.8 * worker.meanRunSeconds + 0.2 * seconds;
        worker.lastActivity = now;
        if (options_.onRunStored) options_.onRunStored(task, *stored);
        refill(rank);
    }

    void lose(int rank, const std::string& message) {
        WorkerState& worker = workers_[rank];
        std::cerr << "bench_mpi: rank " << rank << " failed: " << message << "\n";
        if (worker.gone) return;  // given up already (its channel broke): counted then
        failures_ +=
            (failures_.empty() ? "rank " : "; rank ") + std::to_string(rank) + ": " + message;
        worker.gone = true;
        ++report_.failedWorkers;
        // Its tasks go to the others.
        for (std::uint64_t id : worker.inFlight) retry_.push_back(id);
        worker.inFlight.clear();
        for (int other = 1; other < static_cast<int>(workers_.size()); ++other)
            if (workers_[other].started && !workers_[other].gone) refill(other);
    }

    // Tasks are computed as they are handed out; the master's state per task is one bit.
    std::optional<Task> nextTask() {
        if (report_.stopped) return {};
        if (!retry_.empty()) {
            const std::uint64_t id = retry_.front();
            retry_.pop_front();
            return matrix_.byId(id);
        }
        while (next_ < matrix_.size()) {
            const Task task = matrix_.at(next_++);
            if (!done_[task.id]) return task;
        }
        return {};
    }

    void refill(int rank) {
        WorkerState& worker = workers_[rank];
        TaskBatch batch;
        while (worker.inFlight.size() < worker.depth()) {
            const auto task = nextTask();
            if (!task) break;
            worker.inFlight.push_back(task->id);
            sink_.taskStarted(*task);
            batch.tasks.push_back(*task);
        }
        if (batch.tasks.empty()) return;
        if (worker.inFlight.size() == batch.tasks.size()) worker.lastActivity = Clock::now();
        transport_.send(rank, MessageKind::Tasks, encode(batch));
    }

    Transport& transport_;
    const TaskMatrix& matrix_;
    ResultSink& sink_;
    const MasterOptions& options_;
    std::vector<WorkerState> workers_;  // by rank; [0] unused
    std::vector<bool> done_;            // by task id
    std::uint64_t alreadyDone_ = 0;     // stored before this session
    std::deque<std::uint64_t> retry_;
    std::string failures_;    // "rank N: why", of every worker that failed
    std::uint64_t next_ = 0;  // hand-out position in matrix_
    MasterReport report_;
};

}  // namespace

void sendWorkersHome(Transport& transport) {
    int waiting = transport.workerCount();
    while (waiting > 0) {
        const auto envelope = transport.receive(std::chrono::seconds(60));
        if (!envelope) return;  // a worker that never says hello is mpirun's to end
        if (envelope->kind != MessageKind::Hello) continue;
        transport.send(envelope->peer, MessageKind::Stop, {});
        --waiting;
    }
}

MasterReport runMaster(Transport& transport, const TaskMatrix& matrix, ResultSink& sink,
                       const MasterOptions& options) {
    return Master(transport, matrix, sink, options).run();
}

}  // namespace bench_mpi
