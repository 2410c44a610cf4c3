#pragma once
// The store's inside for the modules that add rows through it or read it as a whole (ompl_log's
// writer and reader, merge): its tables and its connection, which results.hpp keeps out of its
// users' sight. Those modules' CMake targets add src/ to their include path; no other does.

#include "bench_mpi/results.hpp"
#include "store_tables.hpp"

namespace bench_mpi::results {

class StoreAccess {
  public:
    static StoreTables& tables(ResultStore& store) { return *store.tables_; }
    static sqlite3* db(const ResultStore& store) { return store.database_.handle(); }
};

}  // namespace bench_mpi::results
