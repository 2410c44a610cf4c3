#include "insert_thread.hpp"

namespace bench_mpi::ompl_log {

namespace {

// Inserts waiting at most: each is a few hundred rows, so the queue holds a few MB at most.
constexpr std::size_t maxQueued = 8;

}  // namespace

InsertThread::InsertThread() : thread_([this] { loop(); }) {}

InsertThread::~InsertThread() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
        queue_.clear();
    }
    changed_.notify_all();
    thread_.join();
}

void InsertThread::post(std::function<void()> insert) {
    std::unique_lock<std::mutex> lock(mutex_);
    // Once full, the reader sleeps until half of it is done: one wake-up per several inserts.
    if (queue_.size() >= maxQueued)
        changed_.wait(lock, [this] { return failure_ || queue_.size() <= maxQueued / 2; });
    if (failure_) std::rethrow_exception(failure_);
    queue_.push_back(std::move(insert));
    const bool wasEmpty = queue_.size() == 1;
    lock.unlock();
    if (wasEmpty) changed_.notify_all();  // else the insert thread is busy and will look
}

void InsertThread::idle() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return failure_ || (queue_.empty() && !inserting_); });
    if (failure_) std::rethrow_exception(failure_);
}

void InsertThread::loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
        changed_.wait(lock, [this] { return stopping_ || (!queue_.empty() && !failure_); });
        if (stopping_) return;
        auto insert = std::move(queue_.front());
        queue_.pop_front();
        inserting_ = true;
        lock.unlock();
        std::exception_ptr failure;
        try {
            insert();
        } catch (...) {
            failure = std::current_exception();
        }
        lock.lock();
        inserting_ = false;
        if (failure) failure_ = failure;
        if (failure || queue_.size() <= maxQueued / 2) changed_.notify_all();
    }
}

}  // namespace bench_mpi::ompl_log
