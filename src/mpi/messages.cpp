#include <sstream>
#include <stdexcept>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include "bench_mpi/mpi.hpp"

namespace bench_mpi {
namespace {
// Our own protocol version replaces Boost's archive header.
constexpr unsigned kArchiveFlags = boost::archive::no_header;
}  // namespace

template <class T>
std::string encode(const T& body) {
    std::ostringstream out;
    {
        boost::archive::binary_oarchive archive(out, kArchiveFlags);
        archive << body;
    }
    return out.str();
}

template <class T>
T decode(const std::string& payload) {
    T body;
    try {
        std::istringstream in(payload);
        boost::archive::binary_iarchive archive(in, kArchiveFlags);
        archive >> body;
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("malformed message: ") + e.what());
    }
    return body;
}

#define BENCH_MPI_MESSAGE(T)                       \
    template std::string encode<T>(const T& body); \
    template T decode<T>(const std::string& payload);
BENCH_MPI_MESSAGE(WorkerHello)
BENCH_MPI_MESSAGE(StartJob)
BENCH_MPI_MESSAGE(TaskBatch)
BENCH_MPI_MESSAGE(RunRecord)
BENCH_MPI_MESSAGE(WorkerFailure)
#undef BENCH_MPI_MESSAGE

}  // namespace bench_mpi
