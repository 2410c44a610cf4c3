#pragma once
// A database of a problem set for the benchmark programs: PROBLEMS experiments of one problem
// sweep ("set_goal_x=1", ... with the parameter goal_x), ten planners, RUNS runs in all spread
// evenly over them, a third of them unsolved; two planners are optimizing, with 10 progress
// samples of best cost per run. OMPL's schema, written with SQL. The same arguments give the
// same database.

#include <cstddef>
#include <filesystem>

namespace bench_mpi::perf {

void writeGeneratedSuite(const std::filesystem::path& file, std::size_t problems, std::size_t runs);

}  // namespace bench_mpi::perf
