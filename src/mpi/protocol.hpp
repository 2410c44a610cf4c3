#pragma once
// The farm's messages: the MPI tag of each kind and the struct its payload encodes (wire.hpp).
// Inside the mpi module (and its tests); its users see only the Transport that carries them.

#include <cstdint>
#include <string>
#include <vector>

#include "bench_mpi/mpi.hpp"
#include "bench_mpi/wire.hpp"

namespace bench_mpi::mpi {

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

}  // namespace bench_mpi::mpi
