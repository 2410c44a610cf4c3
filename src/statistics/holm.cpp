#include "bench_mpi/statistics.hpp"

#include <algorithm>
#include <numeric>

namespace bench_mpi {

std::vector<double> holmAdjusted(const std::vector<double>& pValues) {
    std::vector<std::size_t> order(pValues.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t i, std::size_t j) { return pValues[i] < pValues[j]; });
    std::vector<double> adjusted(pValues.size());
    double running = 0;
    for (std::size_t rank = 0; rank < order.size(); ++rank) {
        const double factor = static_cast<double>(order.size() - rank);
        running = std::max(running, std::min(1.0, factor * pValues[order[rank]]));
        adjusted[order[rank]] = running;
    }
    return adjusted;
}

}  // namespace bench_mpi
