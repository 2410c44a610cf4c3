#pragma once
// bench_mpi's one message format, for MPI messages and for the pipes between a worker, its
// sandbox helper and each run's process: Boost.Serialization binary archives of the plain
// structs in records.hpp and matrix.hpp, and frames (kind, size, bytes) on file descriptors.

#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

namespace bench_mpi {

// Without Boost's archive header. Versions are checked once, not per message: a worker's hello
// carries kProtocolVersion (src/mpi/protocol.hpp); a sandbox helper is the worker's own executable.
template <class T>
std::string encode(const T& body) {
    std::ostringstream out;
    {
        boost::archive::binary_oarchive archive(out, boost::archive::no_header);
        archive << body;
    }
    return out.str();
}

// Throws std::runtime_error on a malformed payload.
template <class T>
T decode(const std::string& payload) {
    T body;
    try {
        std::istringstream in(payload);
        boost::archive::binary_iarchive archive(in, boost::archive::no_header);
        archive >> body;
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("malformed message: ") + e.what());
    }
    return body;
}

struct Frame {
    int kind = 0;
    std::string payload;
};

// Bytes that are not a frame within the reader's bounds: a payload larger than its limit, a
// kind that is no int. The writer is at fault, not the reader.
class FrameError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Payload limits, checked on a frame's header before anything is allocated for it: a run's
// record (with its path and console tail), and the control messages (a job, a task).
constexpr std::uint64_t kResultFrameLimit = std::uint64_t{64} << 20;
constexpr std::uint64_t kControlFrameLimit = std::uint64_t{16} << 20;

// The error of a system call that failed: "<what>: <errno's text>".
std::runtime_error systemError(const std::string& what);

// Writes a whole frame, retrying interrupted and partial writes. Throws std::runtime_error
// (with errno's text) if the descriptor is closed or broken.
void writeFrame(int fd, int kind, const std::string& payload);

// Reads one whole frame, blocking; nothing at a clean end of file. Throws FrameError for a
// header beyond the limit, std::runtime_error for a frame cut short or a read error.
std::optional<Frame> readFrame(int fd, std::uint64_t maxPayload);

// Frames from a non-blocking descriptor, as bytes arrive. It holds at most one incomplete
// frame (header and up to maxPayload bytes).
class FrameReader {
  public:
    explicit FrameReader(std::uint64_t maxPayload) : maxPayload_(maxPayload) {}
    // The frames these bytes complete, in order. Throws FrameError as soon as a header beyond
    // the limit has arrived.
    std::vector<Frame> append(const char* bytes, std::size_t size);

  private:
    std::uint64_t maxPayload_;
    std::string buffer_;
};

}  // namespace bench_mpi
