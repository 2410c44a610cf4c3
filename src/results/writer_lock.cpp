#include "writer_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "bench_mpi/results.hpp"

namespace bench_mpi::results {

namespace {

// "pid N on host H", from the "<pid> <hostname>" the holder wrote.
std::string holderText(int descriptor) {
    char buffer[512];
    const ssize_t size = pread(descriptor, buffer, sizeof buffer - 1, 0);
    std::istringstream text(std::string(buffer, size > 0 ? static_cast<std::size_t>(size) : 0));
    std::string pid, host;
    if (!(text >> pid >> host)) return "it has not recorded its pid yet";
    return "pid " + pid + " on host " + host;
}

std::string hostname() {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0) return "UNKNOWN";
    return name;
}

bool sameFile(int descriptor, const std::filesystem::path& path) {
    struct stat opened = {}, named = {};
    return fstat(descriptor, &opened) == 0 && stat(path.c_str(), &named) == 0 &&
           opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
}

}  // namespace

// flock works between the processes of one machine. On network file systems it may not hold
// across nodes (NFS before Linux 2.6.12, Lustre mounted without -o flock, where it may also
// fail with ENOSYS): the database belongs on a local disk or one with cluster-wide locks, as
// SQLite's WAL journal needs anyway (its readers and writers must share one machine's memory).
WriterLock::WriterLock(const std::filesystem::path& database)
    : file_(database.string() + ".lock"), ownerPid_(getpid()) {
    for (;;) {
        descriptor_ = open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (descriptor_ < 0)
            throw StoreError("cannot create " + file_.string() + ", the writer lock of database " +
                             database.string() + ": " + std::strerror(errno));
        if (flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
            const int error = errno;
            const std::string holder = holderText(descriptor_);
            close(descriptor_);
            descriptor_ = -1;
            if (error == EWOULDBLOCK)
                throw StoreError("database " + database.string() +
                                 " is being written by another bench_mpi (" + holder +
                                 "); a database takes one writer at a time: wait until that one "
                                 "ends, or stop it");
            throw StoreError("cannot lock " + file_.string() + ": " + std::strerror(error) +
                             " (the file system does not support flock; keep the database on "
                             "a local disk)");
        }
        // The holder before us removes the file just before it unlocks: if that happened between
        // our open and our flock, we hold the lock of a file no one else can find.
        if (sameFile(descriptor_, file_)) break;
        close(descriptor_);
    }
    const std::string holder = std::to_string(ownerPid_) + " " + hostname() + "\n";
    if (ftruncate(descriptor_, 0) != 0 || pwrite(descriptor_, holder.data(), holder.size(), 0) !=
                                              static_cast<ssize_t>(holder.size())) {
        const int error = errno;
        unlink(file_.c_str());
        close(descriptor_);
        throw StoreError("cannot write " + file_.string() + ": " + std::strerror(error));
    }
}

WriterLock::~WriterLock() {
    if (descriptor_ < 0) return;
    // Removed while still locked, so that no one locks the file we are about to let go.
    if (getpid() == ownerPid_) unlink(file_.c_str());
    close(descriptor_);
}

}  // namespace bench_mpi::results
