#pragma once
// What the tests of the store and of what writes and reads its databases (ompl_log, merge,
// study) share: a second connection to read a database, and the two outside programs they check
// logs with (OMPL's ompl_benchmark_statistics and our ompl_roundtrip_check).

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench_mpi/records.hpp"
#include "bench_mpi/results.hpp"
#include "test_support.hpp"

namespace bench_mpi::test {

inline const std::filesystem::path statisticsScript = "/usr/bin/ompl_benchmark_statistics";

// The rows of `sql` on a new connection to `database`, each value as SQLite's text ("NULL" for
// NULL).
std::vector<std::vector<std::string>> queryRows(const std::filesystem::path& database,
                                                const std::string& sql);
// The first value of the first row.
std::string queryValue(const std::filesystem::path& database, const std::string& sql);
// The rows with every value's type: i:5, r:0.25 (17 significant digits), t:'text', NULL.
std::vector<std::vector<std::string>> typedRows(const std::filesystem::path& database,
                                                const std::string& sql);

// Everything a database holds: every table's and view's SQL, every table's rows (typed, in
// rowid order). Two databases with the same dump hold the same data.
std::string databaseDump(const std::filesystem::path& database);

// Where `ours` differs from `theirs` in what `theirs` has: each of its tables' columns (all of
// PRAGMA table_info) and rows (typed, in rowid order, so ids included), and its views' SQL.
std::vector<std::string> differencesFrom(const std::filesystem::path& ours,
                                         const std::filesystem::path& theirs);

// The names of the files in a folder, sorted.
std::vector<std::string> filesIn(const std::filesystem::path& folder);

// Runs `work` in a forked child, which `work` ends by SIGKILLing itself (no destructor runs, as
// for a process killed at that instant); true if the child died of a signal.
bool diesOfASignal(const std::function<void()>& work);

// A file of tests/data, and a file's text.
std::filesystem::path testData(const std::string& name);
std::string readFile(const std::filesystem::path& file);

struct CommandResult {
    int exitStatus;
    std::string output;  // stdout and stderr
};
// Runs a shell command line with its output collected in `scratch`.
CommandResult runCommand(const std::string& commandLine, const ScratchDir& scratch);

// ompl_statistics -d database log...
CommandResult runStatisticsScript(const std::filesystem::path& database,
                                  const std::vector<std::filesystem::path>& logs,
                                  const ScratchDir& scratch);
// The database the script makes of these logs (`options`: e.g. --moveit); throws if it fails.
std::filesystem::path scriptDatabase(const std::string& name,
                                     const std::vector<std::filesystem::path>& logs,
                                     const ScratchDir& scratch, const std::string& options = "");
// ompl_roundtrip_check database log...
CommandResult runRoundTripCheck(const std::filesystem::path& database,
                                const std::vector<std::filesystem::path>& logs,
                                const ScratchDir& scratch);

// An experiments row of "maze" run on `host`: 3 runs per planner, 1 s and 1000 MB per run.
ExperimentRow mazeExperimentRow(const std::string& host);

// A run with these properties and progress samples.
RunRecord makeRun(PropertyMap properties, std::vector<std::string> progressNames = {},
                  std::vector<std::vector<std::string>> progress = {});

}  // namespace bench_mpi::test

#define BENCH_MPI_REQUIRE_STATISTICS_SCRIPT()                          \
    if (!std::filesystem::exists(::bench_mpi::test::statisticsScript)) \
    GTEST_SKIP() << ::bench_mpi::test::statisticsScript << " is not installed"
