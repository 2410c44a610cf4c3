#include <unistd.h>

#include <deque>

#include "bench_mpi/mpi.hpp"

namespace bench_mpi {

void runWorker(Transport& transport, const NodeRecord& node,
               const std::function<std::unique_ptr<TaskExecutor>(const JobSource&)>& makeExecutor) {
    WorkerHello hello;
    hello.node = node;
    hello.rank = transport.rank();
    hello.pid = static_cast<long>(getpid());
    transport.send(0, MessageKind::Hello, encode(hello));

    std::unique_ptr<TaskExecutor> executor;
    std::deque<Task> queue;
    bool stopping = false;
    auto fail = [&](const std::string& message) {
        transport.send(0, MessageKind::Failure, encode(WorkerFailure{message}));
    };
    while (true) {
        // Take every message that is waiting; wait only when there is nothing to run.
        auto wait = queue.empty() ? std::chrono::milliseconds(200) : std::chrono::milliseconds(0);
        while (auto envelope = transport.receive(wait)) {
            wait = std::chrono::milliseconds(0);
            switch (envelope->kind) {
                case MessageKind::Start:
                    try {
                        executor = makeExecutor(decode<JobSource>(envelope->payload));
                    } catch (const std::exception& e) {
                        return fail(e.what());
                    }
                    break;
                case MessageKind::Tasks:
                    for (const Task& task : decode<TaskBatch>(envelope->payload).tasks)
                        queue.push_back(task);
                    break;
                case MessageKind::Stop:
                    stopping = true;
                    break;
                default:
                    break;
            }
        }
        if (queue.empty()) {
            if (stopping) return;
            continue;
        }
        if (!executor) return fail("tasks arrived before the job");
        const Task task = queue.front();
        queue.pop_front();
        try {
            transport.send(0, MessageKind::Result, encode(executor->run(task)));
        } catch (const std::exception& e) {
            return fail("task " + std::to_string(task.id) + ": " + e.what());
        }
    }
}

}  // namespace bench_mpi
