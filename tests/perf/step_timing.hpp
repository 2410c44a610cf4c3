#pragma once
// A step timed again and again, for the perf programs that print its median and mean.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace bench_mpi::perf {

struct Timing {
    double median = 0, mean = 0;  // seconds
};

// step(i) for each i below `count`, each call timed on its own.
template <class Step>
Timing timeEach(std::size_t count, Step&& step) {
    using Clock = std::chrono::steady_clock;
    std::vector<double> seconds;
    for (std::size_t i = 0; i < count; ++i) {
        const auto start = Clock::now();
        step(i);
        seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    Timing timing;
    for (double s : seconds) timing.mean += s / seconds.size();
    std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
    timing.median = seconds[seconds.size() / 2];
    return timing;
}

}  // namespace bench_mpi::perf
