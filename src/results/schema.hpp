#pragma once
// The tables and views of ompl_benchmark_statistics 1.5.2 (spec 2.2, 2.7), in its own SQL text
// so that sqlite_master reads the same, plus bench_mpi's additive tables.

#include <sqlite3.h>

#include <string>
#include <vector>

#include "bench_mpi/sqlite.hpp"

namespace bench_mpi::results {

// Creates the tables a database lacks: all of them in a new store, the bench_ tables in a
// database the script made (it creates its own tables this way when it appends).
void createMissingTables(sqlite3* db);

// Drops and recreates the script's two views. Like the script, total_time is
// time + simplification_time only if runs has a column spelled exactly simplification_time;
// for a database of MoveIt logs (runs with total_time and without time) they are the views of
// the script's --moveit.
void rebuildOmplViews(sqlite3* db);

// The experiments columns after id that the log's preamble fills, in table order.
const std::vector<std::string>& experimentValueColumns();

// The columns of experiments after id and the fixed ones (the experiment properties of OMPL's
// logs), in table order.
std::vector<sqlite::TableColumn> experimentPropertyColumns(sqlite3* db);

}  // namespace bench_mpi::results
