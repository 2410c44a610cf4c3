#include <unistd.h>

#include <deque>

#include "protocol.hpp"

namespace bench_mpi {

using namespace mpi;  // the protocol
namespace {

// A worker's state between messages: the job's executor once it has arrived, the tasks it
// holds, and whether the master said there are no more.
class Worker {
  public:
    Worker(Transport& transport, const std::function<TaskExecutor(const JobSource&)>& executorFor)
        : transport_(transport), executorFor_(executorFor) {}

    void run(const NodeRecord& node) {
        WorkerHello hello;
        hello.node = node;
        hello.rank = transport_.rank();
        hello.pid = static_cast<long>(getpid());
        transport_.send(0, MessageKind::Hello, encode(hello));
        while (takeMessages()) {
            if (queue_.empty()) {
                if (stopping_) return;
                continue;
            }
            if (!executor_) return fail("tasks arrived before the job");
            const Task task = queue_.front();
            queue_.pop_front();
            try {
                transport_.send(0, MessageKind::Result, encode(executor_(task)));
            } catch (const std::exception& e) {
                return fail("task " + std::to_string(task.id) + ": " + e.what());
            }
        }
    }

  private:
    // Takes every message that is waiting; waits only when there is nothing to run. False once
    // this worker failed.
    bool takeMessages() {
        auto wait = queue_.empty() ? std::chrono::milliseconds(200) : std::chrono::milliseconds(0);
        while (auto envelope = transport_.receive(wait)) {
            wait = std::chrono::milliseconds(0);
            switch (envelope->kind) {
                case MessageKind::Start:
                    try {
                        executor_ = executorFor_(decode<JobSource>(envelope->payload));
                    } catch (const std::exception& e) {
                        fail(e.what());
                        return false;
                    }
                    break;
                case MessageKind::Tasks:
                    for (const Task& task : decode<TaskBatch>(envelope->payload).tasks)
                        queue_.push_back(task);
                    break;
                case MessageKind::Stop:
                    stopping_ = true;
                    break;
                default:
                    break;
            }
        }
        return true;
    }

    void fail(const std::string& message) {
        transport_.send(0, MessageKind::Failure, encode(WorkerFailure{message}));
    }

    Transport& transport_;
    const std::function<TaskExecutor(const JobSource&)>& executorFor_;
    TaskExecutor executor_;
    std::deque<Task> queue_;
    bool stopping_ = false;
};

}  // namespace

void runWorker(Transport& transport, const NodeRecord& node,
               const std::function<TaskExecutor(const JobSource&)>& executorFor) {
    Worker(transport, executorFor).run(node);
}

}  // namespace bench_mpi
