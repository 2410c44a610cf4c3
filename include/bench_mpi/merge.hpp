#pragma once
// Databases combined: every row of another bench_mpi (or ompl_benchmark_statistics) database
// added to a store, as one database of a study split over array tasks or machines.

#include <cstdint>
#include <filesystem>

#include "bench_mpi/results.hpp"

namespace bench_mpi {

// What mergeDatabase added.
struct MergedDatabase {
    std::uint64_t experiments = 0;
    std::uint64_t runs = 0;
    std::uint64_t progressRows = 0;
};

// Adds every experiment, planner configuration, run and progress row of `other`, with
// bench_mpi's own tables, in one transaction, then rebuilds the views; planner configurations
// are shared as the script shares them, and run and progress values stored as the store
// stores a run's. Throws StoreError if `other` is missing, not a database of OMPL's schema, or
// the store's own database.
MergedDatabase mergeDatabase(ResultStore& store, const std::filesystem::path& other);

}  // namespace bench_mpi
