#pragma once
// The task farm: a master that hands out tasks dynamically and stores results as they
// arrive, and workers that run them. Master and workers talk through a Transport: MPI across
// ranks (`mpirun -n N bench_mpi job.cfg`: rank 0 the master, ranks 1..N-1 workers), or an
// in-process link to one local worker thread when there is no mpirun. Either way the same
// master and worker code runs. Messages are Boost.Serialization archives of plain structs.
// Nothing here knows OMPL: a worker runs tasks through a TaskExecutor.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_mpi/matrix.hpp"
#include "bench_mpi/recorder.hpp"
#include "bench_mpi/records.hpp"
#include "bench_mpi/sandbox.hpp"
#include "bench_mpi/wire.hpp"

namespace bench_mpi {

// Bumped whenever a message's layout changes; a worker of another version is refused.
constexpr std::uint32_t kProtocolVersion = 1;

// The MPI tag of each message. 4 stays unused: it named an experiment setup from a worker,
// never sent (the master describes every experiment itself).
enum class MessageKind : int {
    Hello = 1,    // worker -> master: WorkerHello
    Start = 2,    // master -> worker: JobSource
    Tasks = 3,    // master -> worker: TaskBatch
    Result = 5,   // worker -> master: RunRecord
    Stop = 6,     // master -> worker: no more tasks; finish and exit
    Failure = 7,  // worker -> master: WorkerFailure (the worker cannot go on)
};

struct WorkerHello {
    std::uint32_t protocol = kProtocolVersion;
    NodeRecord node;
    int rank = 0;
    long pid = 0;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& protocol& node& rank& pid;
    }
};

struct TaskBatch {
    std::vector<Task> tasks;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& tasks;
    }
};

struct WorkerFailure {
    std::string message;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar& message;
    }
};

struct Envelope {
    int peer = 0;  // the sender
    MessageKind kind = MessageKind::Hello;
    std::string payload;
};

// Rank 0 is the master; workers are 1..workerCount().
class Transport {
  public:
    virtual ~Transport() = default;
    virtual int rank() const = 0;
    virtual int workerCount() const = 0;
    // Never blocks on the receiver (a worker busy with a run must not stall the master).
    virtual void send(int peer, MessageKind kind, std::string payload) = 0;
    // The next message, or nothing after `timeout`. Waiting sleeps instead of spinning, so an
    // idle master costs next to no CPU even where MPI's own receives would busy-poll.
    virtual std::optional<Envelope> receive(std::chrono::milliseconds timeout) = 0;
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
    void send(int peer, MessageKind kind, std::string payload) override;
    std::optional<Envelope> receive(std::chrono::milliseconds timeout) override;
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

  private:
    struct Queues;
    class Endpoint;
    std::unique_ptr<Queues> queues_;
    std::unique_ptr<Endpoint> master_;
    std::vector<std::unique_ptr<Endpoint>> workers_;
};

// The worker's OMPL side, provided by the caller.
class TaskExecutor {
  public:
    virtual ~TaskExecutor() = default;
    virtual RunRecord run(const Task& task) = 0;
};

struct MasterReport {
    std::uint64_t runsStored = 0;  // in this session
    // Results for unknown or already finished tasks, that cannot be read, or that the store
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
    // arrive within kStopWindow are still stored, and runMaster returns.
    std::function<bool()> stopRequested;
    // Called after each run is stored, from the master's loop.
    std::function<void(const Task&, const RunRecord&)> onRunStored;
};

// How long a stopping master still stores arriving results: mpirun kills every rank about
// a second (odls_base_sigkill_timeout) after it forwards SIGTERM.
constexpr std::chrono::milliseconds kStopWindow{200};

// Every worker failed before the job was done; what() names each worker's failure.
class FarmError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Hands out every task of `matrix` not already stored and stores every result through
// `recorder` (each committed before its task counts as done), then stops the workers (if it
// was stopped early with runs in flight, it leaves the workers to its caller). The recorder
// must already hold every experiment's setup. A message that cannot be decoded means that
// worker's channel is broken: it counts as failed (its tasks go to the others) and is sent Stop.
// A result whose contents the store refuses (RecordError) is stored as a minimal row for its
// task (status Crash, termination MalformedResult, the store's reason as its console tail), so
// the task is done. A failure to store (StoreError) stops the master at once
// (MasterReport::storeFailure). Throws FarmError if every worker failed before the job was done.
MasterReport runMaster(Transport& transport, const TaskMatrix& matrix, JobRecorder& recorder,
                       const MasterOptions& options);

// Announces `node`, receives the job, builds an executor for it and runs the tasks it is given
// until told to stop. A failure to build the executor or to run a task is reported to the
// master, and ends this worker.
void runWorker(Transport& transport, const NodeRecord& node,
               const std::function<std::unique_ptr<TaskExecutor>(const JobSource&)>& makeExecutor);

}  // namespace bench_mpi
