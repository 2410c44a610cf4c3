#pragma once
// Reads a test's result database with SQLite's C API alone, apart from the code under test.

#include <filesystem>
#include <string>

namespace bench_mpi::test {

// The rows `sql` returns from `database`, one line each ("a|b\n"), NULL as "NULL".
std::string query(const std::filesystem::path& database, const std::string& sql);

}  // namespace bench_mpi::test
