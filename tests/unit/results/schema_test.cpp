// The store's tables and views are those ompl_benchmark_statistics 1.5.2 creates.

#include <gtest/gtest.h>

#include "bench_mpi/results.hpp"
#include "store_test_tools.hpp"

namespace bench_mpi {
namespace {

using test::queryRows;
using test::queryValue;
using Rows = std::vector<std::vector<std::string>>;

// The script's database made from the example log (tests/data/maze_se2_example.log).
std::filesystem::path scriptDatabase(const test::ScratchDir& scratch) {
    const auto database = scratch.path() / "from_script.db";
    const auto result =
        test::runStatisticsScript(database, {test::testData("maze_se2_example.log")}, scratch);
    if (result.exitStatus != 0) throw std::runtime_error(result.output);
    return database;
}

Rows firstColumns(const std::filesystem::path& database, const std::string& table,
                  std::size_t count) {
    auto rows = queryRows(database, "PRAGMA table_info(" + table + ")");
    rows.resize(std::min(rows.size(), count));
    return rows;
}

TEST(ResultStoreSchema, FixedTablesHaveTheScriptsColumnsKeysAndForeignKeys) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    test::ScratchDir scratch;
    const auto ours = scratch.path() / "results.db";
    ResultStore::create(ours).addExperiment(ExperimentRow{});
    const auto theirs = scriptDatabase(scratch);

    // The script's tables also hold the log's property columns, after the fixed ones.
    const std::vector<std::pair<std::string, std::size_t>> fixedTables = {
        {"experiments", 12}, {"plannerConfigs", 3}, {"enums", 3}, {"runs", 3}, {"progress", 2}};
    for (const auto& [table, fixedColumns] : fixedTables) {
        SCOPED_TRACE(table);
        const auto ourColumns = queryRows(ours, "PRAGMA table_info(" + table + ")");
        EXPECT_EQ(ourColumns.size(), fixedColumns);
        EXPECT_EQ(ourColumns, firstColumns(theirs, table, fixedColumns));
        EXPECT_EQ(queryRows(ours, "PRAGMA foreign_key_list(" + table + ")"),
                  queryRows(theirs, "PRAGMA foreign_key_list(" + table + ")"));
        EXPECT_EQ(queryRows(ours, "PRAGMA index_list(" + table + ")"),
                  queryRows(theirs, "PRAGMA index_list(" + table + ")"));
    }
    for (const std::string table : {"plannerConfigs", "enums"})
        EXPECT_EQ(queryValue(ours, "SELECT sql FROM sqlite_master WHERE name = '" + table + "'"),
                  queryValue(theirs, "SELECT sql FROM sqlite_master WHERE name = '" + table + "'"));
    // An experiment of bench_mpi brings OMPL's status enum as the script stores it, and
    // bench_mpi's termination enum beside it.
    EXPECT_EQ(queryRows(ours, "SELECT * FROM enums WHERE name = 'status' ORDER BY value"),
              queryRows(theirs, "SELECT * FROM enums ORDER BY name, value"));
    EXPECT_EQ(queryRows(ours,
                        "SELECT value, description FROM enums WHERE name = 'termination' "
                        "ORDER BY value"),
              (Rows{{"0", "completed"},
                    {"1", "hard timeout"},
                    {"2", "memory limit"},
                    {"3", "signal"},
                    {"4", "exception"},
                    {"5", "exit without result"},
                    {"6", "measurement timeout"},
                    {"7", "malformed result"},
                    {"8", "sandbox failure"}}));
}

TEST(ResultStoreSchema, BenchTablesOnlyAdd) {
    test::ScratchDir scratch;
    const auto ours = scratch.path() / "results.db";
    ResultStore::create(ours);
    EXPECT_EQ(queryRows(ours, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name"),
              (Rows{{"bench_console"},
                    {"bench_job"},
                    {"bench_nodes"},
                    {"bench_planner_properties"},
                    {"bench_workers"},
                    {"enums"},
                    {"experiments"},
                    {"plannerConfigs"},
                    {"progress"},
                    {"runs"},
                    {"sqlite_sequence"}}));
}

// Our views, next to those the script's -v builds on a copy of the same database.
void expectTheScriptsViews(ResultStore& store, const test::ScratchDir& scratch) {
    store.rebuildViews();
    const auto copy = scratch.path() / "copy.db";
    queryRows(store.file(), "VACUUM INTO '" + copy.string() + "'");
    const auto result = test::runCommand(
        "'" + test::statisticsScript.string() + "' -v -d '" + copy.string() + "'", scratch);
    ASSERT_EQ(result.exitStatus, 0) << result.output;
    const std::string views =
        "SELECT name, sql FROM sqlite_master WHERE type = 'view' ORDER BY name";
    const auto ourViews = queryRows(store.file(), views);
    EXPECT_EQ(ourViews.size(), 2u);
    EXPECT_EQ(ourViews, queryRows(copy, views));
    const std::string best = "SELECT * FROM bestPlannerConfigs";
    EXPECT_EQ(queryRows(store.file(), best), queryRows(copy, best));
}

ExperimentRow someExperiment() {
    ExperimentRow row;
    row.name = "maze";
    row.version = "OMPL 1.5.2";
    row.seed = "1";
    return row;
}

TEST(ResultStoreSchema, ViewsAreTheScriptsAndAddSimplificationTimeWhenThereIsSuchAColumn) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    test::ScratchDir scratch;
    auto store = ResultStore::create(scratch.path() / "results.db");
    const auto experiment = store.addExperiment(someExperiment());
    const auto planner = store.plannerConfigId({"geometric_RRT", {}});
    store.addRun(
        experiment, planner,
        test::makeRun(
            {{"solved BOOLEAN", "1"}, {"time REAL", "1"}, {"simplification time REAL", "0.5"}}));
    store.addRun(experiment, planner, test::makeRun({{"solved BOOLEAN", "0"}, {"time REAL", "3"}}));
    expectTheScriptsViews(store, scratch);
    // The unsolved run has no simplification time, so its total time is NULL and not averaged.
    EXPECT_EQ(queryRows(store.file(), "SELECT * FROM bestPlannerConfigs"),
              (Rows{{std::to_string(planner), "0.5", "1.5"}}));
    EXPECT_EQ(queryRows(store.file(), "SELECT * FROM bestPlannerConfigsPerExperiment"),
              (Rows{{std::to_string(planner), std::to_string(experiment), "0.5", "1.5"}}));
}

TEST(ResultStoreSchema, ViewsUseTimeAloneWithoutASimplificationTimeColumn) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    test::ScratchDir scratch;
    auto store = ResultStore::create(scratch.path() / "results.db");
    const auto experiment = store.addExperiment(someExperiment());
    const auto planner = store.plannerConfigId({"control_KPIECE1", {}});
    store.addRun(experiment, planner, test::makeRun({{"solved BOOLEAN", "1"}, {"time REAL", "1"}}));
    store.addRun(experiment, planner, test::makeRun({{"solved BOOLEAN", "0"}, {"time REAL", "3"}}));
    expectTheScriptsViews(store, scratch);
    EXPECT_EQ(queryRows(store.file(), "SELECT * FROM bestPlannerConfigs"),
              (Rows{{std::to_string(planner), "0.5", "2.0"}}));
}

}  // namespace
}  // namespace bench_mpi
