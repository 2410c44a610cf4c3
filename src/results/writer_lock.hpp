#pragma once
// One writer per database: an exclusive flock on "<database>.lock", a file that names the
// holder (pid and hostname), so that a second bench_mpi is refused with a message saying who
// writes. The kernel drops the lock when the holder dies, whatever kills it, so a lock file left
// behind by a killed process never blocks anyone.

#include <filesystem>
#include <string>

namespace bench_mpi::results {

class WriterLock {
  public:
    // Throws StoreError if another process holds the lock of `database`, or if the lock file
    // cannot be made.
    explicit WriterLock(const std::filesystem::path& database);
    WriterLock(const WriterLock&) = delete;
    WriterLock& operator=(const WriterLock&) = delete;
    // Removes the lock file and releases the lock.
    ~WriterLock();

  private:
    std::filesystem::path file_;
    int descriptor_ = -1;
    long ownerPid_ = 0;  // a forked child that inherits the lock must not remove it
};

}  // namespace bench_mpi::results
