#pragma once
// The report's data: what the page draws, aggregated from the studies (report_model.cpp).
// docs/report.md describes its shape; page.js reads it.

#include <cstdint>
#include <string>
#include <vector>

#include "bench_mpi/study.hpp"
#include "json_writer.hpp"

namespace bench_mpi::detail {

// Writes the data of the studies (one per database, in the order given) as one JSON object;
// returns how many runs they hold.
std::uint64_t writeReportData(JsonWriter& json, const std::vector<Study>& studies,
                              const std::string& created);

}  // namespace bench_mpi::detail
