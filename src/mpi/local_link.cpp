#include <condition_variable>
#include <deque>
#include <mutex>

#include "bench_mpi/mpi.hpp"

namespace bench_mpi {

struct LocalLink::Queues {
    std::mutex mutex;
    std::condition_variable arrived;
    std::deque<Envelope> toMaster, toWorker;
};

class LocalLink::Endpoint : public Transport {
  public:
    Endpoint(Queues& queues, int rank) : queues_(queues), rank_(rank) {}
    int rank() const override { return rank_; }
    int workerCount() const override { return 1; }

    void send(int peer, MessageKind kind, std::string payload) override {
        {
            std::lock_guard<std::mutex> lock(queues_.mutex);
            (peer == 0 ? queues_.toMaster : queues_.toWorker)
                .push_back(Envelope{rank_, kind, std::move(payload)});
        }
        queues_.arrived.notify_all();
    }

    std::optional<Envelope> receive(std::chrono::milliseconds timeout) override {
        std::unique_lock<std::mutex> lock(queues_.mutex);
        auto& inbox = rank_ == 0 ? queues_.toMaster : queues_.toWorker;
        if (!queues_.arrived.wait_for(lock, timeout, [&] { return !inbox.empty(); })) return {};
        Envelope envelope = std::move(inbox.front());
        inbox.pop_front();
        return envelope;
    }

  private:
    Queues& queues_;
    const int rank_;
};

LocalLink::LocalLink()
    : queues_(std::make_unique<Queues>()),
      master_(std::make_unique<Endpoint>(*queues_, 0)),
      worker_(std::make_unique<Endpoint>(*queues_, 1)) {}

LocalLink::~LocalLink() = default;
Transport& LocalLink::master() { return *master_; }
Transport& LocalLink::worker() { return *worker_; }

}  // namespace bench_mpi
