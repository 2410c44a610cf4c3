#pragma once
// The tables and views of ompl_benchmark_statistics 1.5.2 (spec 2.2, 2.7), in its own SQL text
// so that sqlite_master reads the same, plus bench_mpi's additive tables.

#include <sqlite3.h>

#include <string>
#include <vector>

namespace bench_mpi::detail {

// Creates every table of a new store and the rows of the `status` enum.
void createSchema(sqlite3* db);

// Drops and recreates the script's two views. Like the script, total_time is
// time + simplification_time only if runs has a column spelled exactly simplification_time.
void rebuildOmplViews(sqlite3* db);

struct TableColumn {
    std::string name;
    std::string declaredType;
};
// PRAGMA table_info, in table order.
std::vector<TableColumn> tableColumns(sqlite3* db, const std::string& table);

}  // namespace bench_mpi::detail
