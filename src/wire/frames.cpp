#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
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

// The header's checks, before a byte of its payload is allocated: a size within the limit
// (so no sum with it can wrap) and a kind that is an int.
void checkHeader(const FrameHeader& header, std::uint64_t maxPayload) {
    if (header.size > maxPayload)
        throw FrameError("a frame of " + std::to_string(header.size) +
                         " bytes, over the limit of " + std::to_string(maxPayload));
    if (header.kind < INT_MIN || header.kind > INT_MAX)
        throw FrameError("a frame of kind " + std::to_string(header.kind));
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

std::runtime_error systemError(const std::string& what) {
    return std::runtime_error(what + ": " + std::strerror(errno));
}

void writeFrame(int fd, int kind, const std::string& payload) {
    const FrameHeader header{kind, payload.size()};
    std::string frame(reinterpret_cast<const char*>(&header), sizeof header);
    frame += payload;  // one write, so that frames of one writer never interleave
    writeAll(fd, frame.data(), frame.size());
}

std::optional<Frame> readFrame(int fd, std::uint64_t maxPayload) {
    FrameHeader header{};
    if (!readAll(fd, reinterpret_cast<char*>(&header), sizeof header)) return {};
    checkHeader(header, maxPayload);
    Frame frame{static_cast<int>(header.kind), std::string(header.size, '\0')};
    if (header.size > 0 && !readAll(fd, frame.payload.data(), header.size))
        throw std::runtime_error("pipe closed in the middle of a message");
    return frame;
}

std::vector<Frame> FrameReader::append(const char* bytes, std::size_t size) {
    // Takes only the bytes the frame under way still lacks, so the buffer never holds more.
    const auto take = [&](std::size_t wanted) {
        const std::size_t taken = std::min(wanted, size);
        buffer_.append(bytes, taken);
        bytes += taken;
        size -= taken;
    };
    const auto header = [this] {
        FrameHeader header{};
        std::memcpy(&header, buffer_.data(), sizeof header);
        return header;
    };
    std::vector<Frame> frames;
    while (size > 0) {
        if (buffer_.size() < sizeof(FrameHeader)) {
            take(sizeof(FrameHeader) - buffer_.size());
            if (buffer_.size() < sizeof(FrameHeader)) break;
            checkHeader(header(), maxPayload_);
        }
        const std::size_t frameBytes = sizeof(FrameHeader) + header().size;
        take(frameBytes - buffer_.size());
        if (buffer_.size() == frameBytes) {
            frames.push_back(
                {static_cast<int>(header().kind), buffer_.substr(sizeof(FrameHeader))});
            buffer_.clear();
        }
    }
    return frames;
}

}  // namespace bench_mpi
