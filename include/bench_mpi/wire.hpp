#pragma once
// bench_mpi's one message format, for MPI messages and for the pipes between a worker, its
// sandbox helper and each run's process: Boost.Serialization binary archives of the plain
// structs in records.hpp and matrix.hpp, and frames (kind, size, bytes) on file descriptors.

#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

namespace bench_mpi {

// Our own protocol versions (kProtocolVersion, the sandbox's) replace Boost's archive header.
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

// Writes a whole frame, retrying interrupted and partial writes. Throws std::runtime_error
// (with errno's text) if the descriptor is closed or broken.
void writeFrame(int fd, int kind, const std::string& payload);

// Reads one whole frame, blocking; nothing at a clean end of file. Throws std::runtime_error
// for a frame cut short or a read error.
std::optional<Frame> readFrame(int fd);

// Frames from a non-blocking descriptor, as bytes arrive.
class FrameReader {
  public:
    void append(const char* bytes, std::size_t size) { buffer_.append(bytes, size); }
    // The next complete frame, if one has arrived.
    std::optional<Frame> next();
    bool empty() const { return buffer_.empty(); }

  private:
    std::string buffer_;
};

}  // namespace bench_mpi
