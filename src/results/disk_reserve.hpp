#pragma once
// Disk space held back for a store's last few writes: a file in the database's folder, unlinked
// as soon as it is made (no one sees it, and it goes when the process does), whose blocks are
// allocated while the store is open and given back by release(). A job whose disk just filled
// can then still mark itself stopped.

#include <sys/types.h>

#include <filesystem>

namespace bench_mpi::results {

class DiskReserve {
  public:
    static constexpr off_t kBytes = 256 * 1024;
    // Best effort: a folder that takes no file, or a file system without fallocate, holds no
    // reserve (the last writes then depend on the disk alone).
    explicit DiskReserve(const std::filesystem::path& folder);
    DiskReserve(const DiskReserve&) = delete;
    DiskReserve& operator=(const DiskReserve&) = delete;
    ~DiskReserve();
    void release();

  private:
    int descriptor_ = -1;
};

}  // namespace bench_mpi::results
