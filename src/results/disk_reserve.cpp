#include "disk_reserve.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace bench_mpi::results {

DiskReserve::DiskReserve(const std::filesystem::path& folder) {
    std::string name =
        (folder.empty() ? std::filesystem::path(".") : folder) / ".bench_mpi_reserve.XXXXXX";
    descriptor_ = mkostemp(name.data(), O_CLOEXEC);
    if (descriptor_ < 0) return;
    unlink(name.c_str());
    if (posix_fallocate(descriptor_, 0, kBytes) != 0) release();
}

DiskReserve::~DiskReserve() { release(); }

void DiskReserve::release() {
    if (descriptor_ < 0) return;
    close(descriptor_);
    descriptor_ = -1;
}

}  // namespace bench_mpi::results
