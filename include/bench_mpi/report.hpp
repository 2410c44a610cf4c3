#pragma once
// `bench_mpi report DB... [-o FILE.html]`: one self-contained HTML page of a study (several
// databases side by side), which opens from file:// with no server and no network: everything
// Planner Arena shows, plus the statistics of statistics.hpp. The aggregation happens here, in
// C++ (study.hpp reads the databases): the page holds per-plot summaries (box numbers, a
// bounded number of outliers, downsampled curves, binned progress), never the runs, so a
// million runs make a page of a few MB. plotly.js (MIT) is inside the binary.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace bench_mpi {

struct WrittenReport {
    std::uint64_t runs = 0;   // over all the databases
    std::uint64_t bytes = 0;  // the file's size
};

// Writes the page of the databases to `page`. Throws StudyError for a database that cannot be
// read, std::runtime_error naming `page` if it cannot be written.
WrittenReport writeReport(const std::vector<std::filesystem::path>& databases,
                          const std::filesystem::path& page);

// Where the page goes by default: next to the first database, .db replaced by .html.
std::filesystem::path defaultReportPath(const std::filesystem::path& firstDatabase);

}  // namespace bench_mpi
