#pragma once
// The report's model as the JSON object page.js reads: every key is defined in
// docs/report-data.md, and the test report.data_contract checks that what this writes, the
// contract and what page.js reads agree.

#include "json_writer.hpp"
#include "report_model.hpp"

namespace bench_mpi::report {

void writeReportData(JsonWriter& json, const ReportModel& model);

}  // namespace bench_mpi::report
