#pragma once
// Where a running job stands: on a terminal one line rewritten in place, otherwise (a batch
// job's output file) a plain line at most every `batchInterval`, so `tail -f` shows it.

#include <chrono>
#include <cstdint>
#include <ostream>

namespace bench_mpi::cli {

class ProgressLine {
  public:
    ProgressLine(std::ostream& out, bool terminal, std::uint64_t total,
                 std::chrono::seconds batchInterval = std::chrono::seconds(30));
    // One run finished; `failed` if it did not end with an exact solution.
    void runFinished(bool failed);
    // The final line.
    void finish();

  private:
    void print(bool final);

    std::ostream& out_;
    const bool terminal_;
    const std::uint64_t total_;
    const std::chrono::seconds batchInterval_;
    const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point lastPrint_ = start_;
    std::uint64_t done_ = 0, failed_ = 0;
};

}  // namespace bench_mpi::cli
