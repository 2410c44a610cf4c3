#pragma once
// The task farm: a master that hands out tasks dynamically and hands every result to a
// ResultSink as it arrives, and workers that run them. Master and workers talk through a
// Transport: MPI across ranks (`mpirun -n N bench_mpi job.cfg`: rank 0 the master, ranks
// 1..N-1 workers), or an in-process link to local worker threads when there is no mpirun.
// Either way the same master and worker code runs. The messages are the farm's own
// (src/mpi/protocol.hpp). Nothing here knows OMPL or SQLite: a worker runs tasks through a
// TaskExecutor, the master stores results through a ResultSink.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_mpi/matrix.hpp"
#include "bench_mpi/records.hpp"

namespace bench_mpi {

// The farm's messages, private to the module (src/mpi/protocol.hpp).
namespace mpi {
enum class MessageKind : int;
struct Envelope;
}  // namespace mpi

// This machine, as a worker announces it. Hostname and cpuinfo as OMPL's machine::getHostname
// and getCPUInfo give them (lscpu's output; empty if lscpu is missing); `isolation` is left to
// the caller. It runs lscpu through popen, so call it before MPI_Init: Open MPI warns about
// fork() after it.
NodeRecord describeLocalNode();

// How the master (rank 0) and the workers (1..workerCount()) reach each other.
class Transport {
  public:
    virtual ~Transport() = default;
    virtual int rank() const = 0;
    virtual int workerCount() const = 0;
    // Never blocks on the receiver (a worker busy with a run must not stall the master).
    virtual void send(int peer, mpi::MessageKind kind, std::string payload) = 0;
    // The next message, or nothing after `timeout`. Waiting sleeps instead of spinning, so an
    // idle master costs next to no CPU even where MPI's own receives would busy-poll.
    virtual std::optional<mpi::Envelope> receive(std::chrono::milliseconds timeout) = 0;
};

// True when this process was started by mpirun or srun (so MPI_Init must be called).
bool launchedByMpi();

// Answers every worker's hello with Stop, for a master that found the job invalid: the
// workers then exit cleanly instead of being aborted.
void sendWorkersHome(Transport& transport);

// MPI_COMM_WORLD. Construct once per process: it initialises MPI, and finalises it when
// destroyed (waiting for messages still being sent).
class MpiTransport : public Transport {
  public:
    MpiTransport(int* argc, char*** argv);
    ~MpiTransport() override;
    int rank() const override;
    int workerCount() const override;
    void send(int peer, mpi::MessageKind kind, std::string payload) override;
    std::optional<mpi::Envelope> receive(std::chrono::milliseconds timeout) override;
    // Ends every rank at once (MPI_Abort), for a master that cannot go on.
    [[noreturn]] void abortAll(int status);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

// An in-process link between a master and local workers: master() is rank 0, worker(r) rank r
// (1..workers).
class LocalLink {
  public:
    explicit LocalLink(int workers = 1);
    ~LocalLink();
    Transport& master();
    Transport& worker(int rank = 1);
    // Tells worker `rank`, as the master would, that no more tasks come: it finishes the ones
    // it holds and returns. For a master that ended without saying so (it threw).
    void stopWorker(int rank = 1);

  private:
    struct Queues;
    class Endpoint;
    std::unique_ptr<Queues> queues_;
    std::unique_ptr<Endpoint> master_;
    std::vector<std::unique_ptr<Endpoint>> workers_;
};

// Runs one task on a worker: the caller's side, which knows OMPL (in a sandbox, or in process).
using TaskExecutor = std::function<RunRecord(const Task& task)>;

// Where the master puts what its workers report, each call done before it returns (a run
// committed): the job's recorder (recorder.hpp), or a test's memory.
class ResultSink {
  public:
    virtual ~ResultSink() = default;
    // A worker announced itself.
    virtual void recordWorker(int rank, long pid, const NodeRecord& node) = 0;
    // A task is handed out.
    virtual void taskStarted(const Task& task) = 0;
    // A worker's result for `task`. Throws RunRefused or SinkError.
    virtual void recordRun(const Task& task, RunRecord run, int rank) = 0;
};

// A ResultSink that cannot store anything more (the disk is full, say).
class SinkError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// A run the sink refuses for what it holds (a property name without a type word): the
// worker's fault, not the sink's; nothing of it is stored.
class RunRefused : public SinkError {
  public:
    using SinkError::SinkError;
};

// The tasks a job's sink already holds (a job that resumes).
struct StoredTasks {
    std::vector<bool> byId;  // one flag per task id
    std::uint64_t count = 0;
};

struct MasterReport {
    std::uint64_t runsStored = 0;  // in this session
    // Results for unknown or already finished tasks, that cannot be read, or that the sink
    // refused (each of those stored as a crash row)
    std::uint64_t rejectedResults = 0;
    int failedWorkers = 0;
    bool stopped = false;            // a stop was asked for before every task was done
    std::uint64_t runsInFlight = 0;  // handed out but not stored when the master stopped
    // Why storing failed (the disk is full, say), if it did: the master then stopped at once.
    // Everything stored before is kept; the job goes on with --resume once the cause is gone.
    std::string storeFailure;
    double wallSeconds = 0;
    double threadCpuSeconds = 0;   // the master loop's own thread, user + system
    double processCpuSeconds = 0;  // its whole process (with MPI: all of rank 0)
};

struct MasterOptions {
    JobSource start;
    // Tasks stored before (a job that resumes): never handed out again.
    StoredTasks alreadyStored;
    // Polled in the master's loop; once true, no more tasks are handed out, results that
    // arrive within 200 ms are still stored, and runMaster returns.
    std::function<bool()> stopRequested;
    // Called after each run is stored, from the master's loop.
    std::function<void(const Task&, const RunRecord&)> onRunStored;
};

// Every worker failed before the job was done; what() names each worker's failure.
class FarmError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Hands out every task of `matrix` not already stored and hands every result to `sink` (each
// stored before its task counts as done), then stops the workers (if it was stopped early with
// runs in flight, it leaves the workers to its caller). A message that cannot be decoded means
// that worker's channel is broken: it counts as failed (its tasks go to the others) and is sent
// Stop. A result the sink refuses (RunRefused) is stored as a minimal row for its task (status
// Crash, termination MalformedResult, the sink's reason as its console tail), so the task is
// done. A sink that fails (SinkError) stops the master at once (MasterReport::storeFailure).
// Throws FarmError if every worker failed before the job was done.
MasterReport runMaster(Transport& transport, const TaskMatrix& matrix, ResultSink& sink,
                       const MasterOptions& options);

// Announces `node`, receives the job, makes the executor for it and runs the tasks it is given
// until told to stop. A failure to make the executor or to run a task is reported to the
// master, and ends this worker.
void runWorker(Transport& transport, const NodeRecord& node,
               const std::function<TaskExecutor(const JobSource&)>& executorFor);

}  // namespace bench_mpi
