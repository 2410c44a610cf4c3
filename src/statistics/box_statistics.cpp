#include "bench_mpi/statistics.hpp"

#include <algorithm>

namespace bench_mpi {

std::optional<BoxStatistics> boxStatistics(std::vector<double> values) {
    if (values.empty()) {
        return std::nullopt;
    }
    std::sort(values.begin(), values.end());
    BoxStatistics box;
    box.count = values.size();
    box.firstQuartile = quantileOfSorted(values, 0.25);
    box.median = quantileOfSorted(values, 0.5);
    box.thirdQuartile = quantileOfSorted(values, 0.75);
    const double reach = 1.5 * (box.thirdQuartile - box.firstQuartile);
    const double lowest = box.firstQuartile - reach;
    const double highest = box.thirdQuartile + reach;
    const auto inside = std::lower_bound(values.begin(), values.end(), lowest);
    const auto beyond = std::upper_bound(values.begin(), values.end(), highest);
    // A whisker never ends inside the box (interpolated quartiles can lie between values).
    box.lowerWhisker = std::min(*inside, box.firstQuartile);
    box.upperWhisker = std::max(*(beyond - 1), box.thirdQuartile);
    box.outliers.assign(values.begin(), inside);
    box.outliers.insert(box.outliers.end(), beyond, values.end());
    return box;
}

}  // namespace bench_mpi
