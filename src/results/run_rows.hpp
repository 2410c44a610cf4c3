#pragma once
// Inserting the runs (and progress samples) of one planner configuration in one experiment
// that all have the same properties: one run a worker sent, or a planner block of a log. The
// columns are added, the names recorded in bench_planner_properties and the INSERTs prepared
// once; each row then costs its bindings. Inside the caller's transaction.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "property_column.hpp"
#include "store_tables.hpp"

namespace bench_mpi::detail {

class RunRows {
  public:
    RunRows(StoreTables& tables, std::int64_t experimentId, std::int64_t plannerId,
            const PropertyList& properties);
    // One value per property, in the list's order, as the log has them ('', nan and inf are
    // NULL; see storedRunValue). Returns the runs.id.
    std::int64_t insert(const std::vector<std::string_view>& values);

  private:
    sqlite3* db_;
    std::int64_t experimentId_, plannerId_;
    Statement& insert_;
    std::vector<std::string> rewritten_;  // per column, for values that must change
};

class ProgressRows {
  public:
    ProgressRows(StoreTables& tables, std::int64_t experimentId, std::int64_t plannerId,
                 const PropertyList& properties);
    // `samples` samples of one run: one value per property for each sample, one sample after
    // the other. A sample whose time the run already has is skipped, as the script skips it.
    void insert(std::int64_t runId, std::size_t samples,
                const std::vector<std::string_view>& values);

  private:
    // The INSERT of `samples` rows at once: one statement per few samples, not one per sample,
    // is what makes a log's progress section cheap.
    Statement& insertOf(std::size_t samples);

    StoreTables& tables_;
    std::vector<std::string> columns_;  // runid, then the properties' columns
    std::vector<Statement*> insertBySamples_;
    std::vector<std::string> rewritten_;  // per value of a statement, for values that must change
};

}  // namespace bench_mpi::detail
