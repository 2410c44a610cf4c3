#include <mpi.h>

#include <cstdlib>
#include <list>
#include <stdexcept>
#include <thread>

#include "protocol.hpp"

namespace bench_mpi {

using namespace mpi;  // the protocol

bool launchedByMpi() {
    // mpirun (Open MPI), and srun or other PMIx/PMI launchers.
    for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(variable)) return true;
    return false;
}

struct MpiTransport::State {
    struct PendingSend {
        std::string buffer;  // must outlive the send
        MPI_Request request = MPI_REQUEST_NULL;
    };
    int rank = 0;
    int size = 1;
    std::list<PendingSend> pending;

    void dropCompletedSends() {
        for (auto it = pending.begin(); it != pending.end();) {
            int done = 0;
            MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
            it = done ? pending.erase(it) : std::next(it);
        }
    }
};

MpiTransport::MpiTransport(int* argc, char*** argv) : state_(std::make_unique<State>()) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &state_->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &state_->size);
}

MpiTransport::~MpiTransport() {
    for (auto& send : state_->pending) MPI_Wait(&send.request, MPI_STATUS_IGNORE);
    state_->pending.clear();
    MPI_Finalize();
}

int MpiTransport::rank() const { return state_->rank; }
int MpiTransport::workerCount() const { return state_->size - 1; }

void MpiTransport::send(int peer, MessageKind kind, std::string payload) {
    state_->dropCompletedSends();
    if (payload.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw std::runtime_error("message too large for MPI");
    auto& send = state_->pending.emplace_back();
    send.buffer = std::move(payload);
    MPI_Isend(send.buffer.data(), static_cast<int>(send.buffer.size()), MPI_BYTE, peer,
              static_cast<int>(kind), MPI_COMM_WORLD, &send.request);
}

std::optional<Envelope> MpiTransport::receive(std::chrono::milliseconds timeout) {
    // Probe, then sleep a little longer each time (up to 1 ms): an idle rank wakes about a
    // thousand times a second instead of spinning in a blocking MPI_Recv.
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    auto pause = std::chrono::microseconds(10);
    while (true) {
        state_->dropCompletedSends();
        int arrived = 0;
        MPI_Message message;
        MPI_Status status;
        MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &message, &status);
        if (arrived) {
            int bytes = 0;
            MPI_Get_count(&status, MPI_BYTE, &bytes);
            Envelope envelope;
            envelope.peer = status.MPI_SOURCE;
            envelope.kind = static_cast<MessageKind>(status.MPI_TAG);
            envelope.payload.resize(static_cast<std::size_t>(bytes));
            MPI_Mrecv(envelope.payload.data(), bytes, MPI_BYTE, &message, MPI_STATUS_IGNORE);
            return envelope;
        }
        if (std::chrono::steady_clock::now() >= deadline) return {};
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::microseconds(1000));
    }
}

void MpiTransport::abortAll(int status) {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::abort();
}

}  // namespace bench_mpi
