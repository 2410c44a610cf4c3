#include "bench_mpi/config.hpp"

namespace bench_mpi {

std::string SourceLocation::str() const {
    return line > 0 ? file + ":" + std::to_string(line) : file;
}

JobError::JobError(SourceLocation where, const std::string& message)
    // An error of no file (an output folder, a database) is its message alone.
    : std::runtime_error(where.file.empty() ? message : where.str() + ": " + message),
      where_(std::move(where)),
      message_(message) {}

}  // namespace bench_mpi
