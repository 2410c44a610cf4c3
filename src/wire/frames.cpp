#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "bench_mpi/wire.hpp"

namespace bench_mpi {
namespace {

// A frame's header: kind, then payload size, in this machine's byte order (both ends of a
// pipe are on one machine).
struct FrameHeader {
    std::int64_t kind;  // 64 bits: no padding bytes in the header
    std::uint64_t size;
};

std::runtime_error systemError(const char* what) {
    return std::runtime_error(std::string(what) + ": " + std::strerror(errno));
}

void writeAll(int fd, const char* bytes, std::size_t size) {
    while (size > 0) {
        const ssize_t written = ::write(fd, bytes, size);
        if (written < 0) {
            if (errno == EINTR) continue;
            throw systemError("write to pipe");
        }
        bytes += written;
        size -= static_cast<std::size_t>(written);
    }
}

// False at end of file before the first byte.
bool readAll(int fd, char* bytes, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
        const ssize_t got = ::read(fd, bytes + done, size - done);
        if (got < 0) {
            if (errno == EINTR) continue;
            throw systemError("read from pipe");
        }
        if (got == 0) {
            if (done == 0) return false;
            throw std::runtime_error("pipe closed in the middle of a message");
        }
        done += static_cast<std::size_t>(got);
    }
    return true;
}

}  // namespace

void writeFrame(int fd, int kind, const std::string& payload) {
    const FrameHeader header{kind, payload.size()};
    std::string frame(reinterpret_cast<const char*>(&header), sizeof header);
    frame += payload;  // one write, so that frames of one writer never interleave
    writeAll(fd, frame.data(), frame.size());
}

std::optional<Frame> readFrame(int fd) {
    FrameHeader header{};
    if (!readAll(fd, reinterpret_cast<char*>(&header), sizeof header)) return {};
    Frame frame{static_cast<int>(header.kind), std::string(header.size, '\0')};
    if (header.size > 0 && !readAll(fd, frame.payload.data(), header.size))
        throw std::runtime_error("pipe closed in the middle of a message");
    return frame;
}

std::optional<Frame> FrameReader::next() {
    FrameHeader header{};
    if (buffer_.size() < sizeof header) return {};
    std::memcpy(&header, buffer_.data(), sizeof header);
    if (buffer_.size() < sizeof header + header.size) return {};
    Frame frame{static_cast<int>(header.kind), buffer_.substr(sizeof header, header.size)};
    buffer_.erase(0, sizeof header + header.size);
    return frame;
}

}  // namespace bench_mpi
