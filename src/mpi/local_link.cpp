#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

#include "protocol.hpp"

namespace bench_mpi {

using namespace mpi;  // the protocol

struct LocalLink::Queues {
    std::mutex mutex;
    std::condition_variable arrived;
    std::deque<Envelope> toMaster;
    std::vector<std::deque<Envelope>> toWorkers;  // by rank - 1
};

class LocalLink::Endpoint : public Transport {
  public:
    Endpoint(Queues& queues, int rank) : queues_(queues), rank_(rank) {}
    int rank() const override { return rank_; }
    int workerCount() const override { return static_cast<int>(queues_.toWorkers.size()); }

    void send(int peer, MessageKind kind, std::string payload) override {
        {
            std::lock_guard<std::mutex> lock(queues_.mutex);
            inbox(peer).push_back(Envelope{rank_, kind, std::move(payload)});
        }
        queues_.arrived.notify_all();
    }

    std::optional<Envelope> receive(std::chrono::milliseconds timeout) override {
        std::unique_lock<std::mutex> lock(queues_.mutex);
        auto& mine = inbox(rank_);
        if (!queues_.arrived.wait_for(lock, timeout, [&] { return !mine.empty(); })) return {};
        Envelope envelope = std::move(mine.front());
        mine.pop_front();
        return envelope;
    }

  private:
    std::deque<Envelope>& inbox(int rank) {
        return rank == 0 ? queues_.toMaster
                         : queues_.toWorkers.at(static_cast<std::size_t>(rank - 1));
    }
    Queues& queues_;
    const int rank_;
};

LocalLink::LocalLink(int workers)
    : queues_(std::make_unique<Queues>()), master_(std::make_unique<Endpoint>(*queues_, 0)) {
    queues_->toWorkers.resize(static_cast<std::size_t>(workers));
    for (int rank = 1; rank <= workers; ++rank)
        workers_.push_back(std::make_unique<Endpoint>(*queues_, rank));
}

LocalLink::~LocalLink() = default;
Transport& LocalLink::master() { return *master_; }
Transport& LocalLink::worker(int rank) { return *workers_.at(static_cast<std::size_t>(rank - 1)); }
void LocalLink::stopWorker(int rank) { master_->send(rank, MessageKind::Stop, {}); }

}  // namespace bench_mpi
