#pragma once
// The row inserts of a log import, on a thread of their own while the reader goes on with the
// next lines: SQLite's work and the reading take two cores at once instead of one after the
// other. The connection is never used by both threads: the reader uses it only after idle(),
// which returns once every insert posted has run (and the mutex orders what they wrote).

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace bench_mpi::ompl_log {

class InsertThread {
  public:
    InsertThread();
    // Drops the inserts not yet run and waits for the one running: after a failure, the caller
    // rolls the transaction back.
    ~InsertThread();
    InsertThread(const InsertThread&) = delete;
    InsertThread& operator=(const InsertThread&) = delete;

    // Queues an insert; waits while the queue is full, so that memory does not grow with the
    // log. Rethrows what an earlier insert threw.
    void post(std::function<void()> insert);
    // Waits until every insert posted has run; rethrows what one threw.
    void idle();

  private:
    void loop();

    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::function<void()>> queue_;
    bool inserting_ = false;
    bool stopping_ = false;
    std::exception_ptr failure_;
    std::thread thread_;  // last: started once the rest is there
};

}  // namespace bench_mpi::ompl_log
