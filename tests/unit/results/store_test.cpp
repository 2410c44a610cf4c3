// ResultStore as the master uses it: creating the database, storing runs, reading them back
// from another connection.

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <fstream>

#include "bench_mpi/results.hpp"
#include "store_fixtures.hpp"

namespace bench_mpi {
namespace {

using test::diesOfASignal;
using test::experimentRow;
using test::filesIn;
using test::makeRun;
using test::NewStore;
using test::queryRows;
using test::queryValue;
using test::ResultStoreExperiments;
using test::ScratchDir;
using test::StoreFile;

const PlannerRecord rrtConnect{"geometric_RRTConnect", {{"range", "0.5"}}};

class ResultStoreCreate : public StoreFile {};
class ResultStoreKilled : public StoreFile {};
class ResultStorePlanners : public NewStore {};
class ResultStoreJob : public NewStore {};

// A new store with an experiment and a planner configuration to add runs to.
class ResultStoreRuns : public NewStore {
  protected:
    const std::int64_t experiment = store.addExperiment(experimentRow("maze"));
    const std::int64_t planner = store.plannerConfigId(rrtConnect);
};

TEST_F(ResultStoreCreate, RefusesAnExistingFileAndLeavesItAlone) {
    scratch.write("results.db", "precious");
    try {
        ResultStore::create(file);
        FAIL() << "create() accepted an existing file";
    } catch (const StoreError& error) {
        EXPECT_EQ(
            std::string(error.what()),
            "database " + file.string() + " already exists; bench_mpi never overwrites a database");
    }
    std::ifstream in(file);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "precious");
}

TEST_F(ResultStoreCreate, ReportsAnUncreatableFileNamingIt) {
    const auto missing = scratch.path() / "no such folder" / "results.db";
    try {
        ResultStore::create(missing);
        FAIL() << "create() succeeded in a missing folder";
    } catch (const StoreError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("database " + missing.string()), std::string::npos) << message;
        EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
    }
}

TEST_F(ResultStoreCreate, UsesWriteAheadLogging) {
    auto store = ResultStore::create(file);
    EXPECT_EQ(queryValue(file, "PRAGMA journal_mode"), "wal");
    EXPECT_EQ(store.file(), file);
}

using Names = std::vector<std::string>;
using Rows = std::vector<std::vector<std::string>>;

TEST_F(ResultStoreCreate, TheDatabaseAppearsOnlyOnceItHoldsItsFirstRows) {
    auto store = ResultStore::create(file, [&](ResultStore& building) {
        EXPECT_EQ(filesIn(scratch.path()), (Names{".results.db.creating", "results.db.lock"}));
        building.addExperiment(experimentRow("maze"));
        building.setJobValue("seed", "42");
    });
    EXPECT_EQ(store.file(), file);
    EXPECT_EQ(queryRows(file, "SELECT name FROM experiments"), (Rows{{"maze"}}));
    EXPECT_EQ(store.jobValue("seed"), "42");
    EXPECT_EQ(queryValue(file, "PRAGMA journal_mode"), "wal");
    EXPECT_FALSE(std::filesystem::exists(scratch.path() / ".results.db.creating"));
}

// The moment that must be atomic: killed with its first rows half written, create() leaves no
// database, and the next create() starts afresh.
TEST_F(ResultStoreCreate, AKillWhileCreatingLeavesNoDatabaseAndDoesNotBlockTheNext) {
    ASSERT_TRUE(diesOfASignal([&] {
        ResultStore::create(file, [](ResultStore& building) {
            building.addExperiment(experimentRow("maze"));
            kill(getpid(), SIGKILL);  // inside its first rows: no destructor, no rename
        });
    }));
    EXPECT_FALSE(std::filesystem::exists(file));
    EXPECT_TRUE(std::filesystem::exists(scratch.path() / ".results.db.creating"));
    auto store = ResultStore::create(file);
    EXPECT_TRUE(store.experiments().empty());
    EXPECT_FALSE(std::filesystem::exists(scratch.path() / ".results.db.creating"));
}

// As a kill inside the tables' transaction leaves it: a half-written file and its hot journal.
TEST_F(ResultStoreCreate, RemovesAHalfCreatedFileAndItsJournal) {
    scratch.write(".results.db.creating", std::string(1024, 'x'));
    scratch.write(".results.db.creating-journal", std::string(512, 'y'));
    auto store = ResultStore::create(file);
    EXPECT_EQ(filesIn(scratch.path()), (Names{"results.db", "results.db.lock"}));
    EXPECT_EQ(queryValue(file, "PRAGMA integrity_check"), "ok");
}

TEST_F(ResultStoreCreate, LeavesNothingWhenItsFirstRowsFail) {
    try {
        ResultStore::create(file, [](ResultStore&) { throw StoreError("no room"); });
        FAIL() << "create() succeeded";
    } catch (const StoreError& error) {
        EXPECT_EQ(std::string(error.what()),
                  "cannot create database " + file.string() + ": no room");
    }
    EXPECT_TRUE(std::filesystem::is_empty(scratch.path()));
}

// A database removed by hand leaves its -wal and -shm when its writer was killed: SQLite would
// replay that log into the next database of the name.
TEST_F(ResultStoreCreate, DoesNotTakeTheLogOfADatabaseThatIsGone) {
    ASSERT_TRUE(diesOfASignal([&] {
        auto store = ResultStore::create(file);
        store.addExperiment(experimentRow("old"));
        kill(getpid(), SIGKILL);  // the experiment is committed to the -wal only
    }));
    ASSERT_GT(std::filesystem::file_size(file.string() + "-wal"), 0u);
    std::filesystem::remove(file);
    auto store = ResultStore::create(file);
    EXPECT_TRUE(store.experiments().empty());
    EXPECT_EQ(queryValue(file, "PRAGMA integrity_check"), "ok");
}

TEST_F(ResultStoreRuns, ARunIsVisibleToAnotherConnectionOnceAddRunReturns) {
    const auto runId = store.addRun(experiment, planner,
                                    makeRun({{"time REAL", "0.25"}, {"solved BOOLEAN", "1"}}));
    EXPECT_EQ(queryRows(file, "SELECT id, time, typeof(time), solved, typeof(solved) FROM runs"),
              (std::vector<std::vector<std::string>>{
                  {std::to_string(runId), "0.25", "real", "1", "integer"}}));
}

TEST_F(ResultStoreKilled, LeavesEveryStoredRunInTheDatabase) {
    ASSERT_TRUE(diesOfASignal([&] {
        auto store = ResultStore::create(file);
        const auto experiment = store.addExperiment(experimentRow("maze"));
        const auto planner = store.plannerConfigId(rrtConnect);
        for (int i = 0; i < 3; ++i)
            store.addRun(experiment, planner, makeRun({{"time REAL", std::to_string(i)}}));
        kill(getpid(), SIGKILL);  // no destructor, no checkpoint: the WAL holds the runs
    }));
    EXPECT_EQ(queryValue(file, "SELECT group_concat(time, ' ') FROM runs ORDER BY id"),
              "0.0 1.0 2.0");
}

TEST_F(ResultStoreRuns, ValuesAreConvertedByColumnAffinityAndNullFollowsTheScriptsRule) {
    store.addRun(experiment, planner,
                 makeRun({{"time REAL", "8.7646e-05"},
                          {"graph states INTEGER", "23"},
                          {"approx goal distance REAL", "inf"},
                          {"best cost REAL", "nan"},
                          {"solution length REAL", ""},
                          {"solution clearance REAL", "-inf"},
                          {"reason STRING", "killed; out of memory\nat 3 GB"}}));
    EXPECT_EQ(
        queryRows(file,
                  "SELECT typeof(time), time, typeof(graph_states), approx_goal_distance, "
                  "best_cost, solution_length, typeof(solution_clearance), reason FROM runs"),
        (std::vector<std::vector<std::string>>{{"real", "8.7646e-05", "integer", "NULL", "NULL",
                                                "NULL", "text", "killed, out of memory at 3 GB"}}));
}

TEST_F(ResultStoreRuns, QuotesPropertyNamesThatAreSqlKeywords) {
    store.addRun(experiment, planner,
                 makeRun({{"order INTEGER", "3"}, {"select REAL", "1.5"}, {"say \"hi\" REAL", "2"}},
                         {"group INTEGER", "time REAL"}, {{"7", "0.1"}}));
    EXPECT_EQ(queryRows(file, "SELECT \"order\", \"select\", \"say_\"\"hi\"\"\" FROM runs"),
              (std::vector<std::vector<std::string>>{{"3", "1.5", "2.0"}}));
    EXPECT_EQ(queryValue(file, "SELECT \"group\" FROM progress"), "7");
}

TEST_F(ResultStoreRuns, ColumnsAreMatchedWithoutRegardToCase) {
    store.addRun(experiment, planner, makeRun({{"Path Length REAL", "1"}}));
    store.addRun(experiment, planner, makeRun({{"path length REAL", "2"}}));
    EXPECT_EQ(queryValue(file, "SELECT group_concat(Path_Length, ' ') FROM runs"), "1.0 2.0");
    EXPECT_EQ(queryValue(file, "SELECT COUNT(*) FROM pragma_table_info('runs')"), "4");
}

TEST_F(ResultStoreRuns, RejectsPropertyNamesTheLogCannotCarryAndStoresNothing) {
    for (const auto& properties : std::vector<PropertyMap>{
             {{"time", "1"}},                                      // no type word
             {{"time REAL--", "1"}},                               // type is not a plain word
             {{"time NULL", "1"}},                                 // type is a keyword
             {{"id INTEGER", "1"}},                                // would overwrite runs.id
             {{"best cost REAL", "1"}, {"best_cost REAL", "2"}}})  // one column twice
        EXPECT_THROW(store.addRun(experiment, planner, makeRun(properties)), StoreError);
    EXPECT_THROW(store.addRun(experiment, planner,
                              makeRun({{"time REAL", "1"}}, {"runid INTEGER", "time REAL"}, {})),
                 StoreError);
    EXPECT_THROW(store.addRun(experiment, planner,
                              makeRun({{"time REAL", "1"}}, {"time REAL"}, {{"0.1", "2"}})),
                 StoreError);
    EXPECT_EQ(queryValue(file, "SELECT COUNT(*) FROM runs"), "0");
    EXPECT_EQ(queryValue(file, "SELECT COUNT(*) FROM pragma_table_info('runs')"), "3");
}

TEST_F(ResultStoreRuns, AFailedRunLeavesNoColumnBehindAndTheNextRunAddsIt) {
    const std::int64_t missingPlanner = planner + 100;
    try {
        store.addRun(experiment, missingPlanner, makeRun({{"fresh value REAL", "1"}}));
        FAIL() << "a run of a missing planner config was stored";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find("FOREIGN KEY constraint failed"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_EQ(
        queryValue(file,
                   "SELECT COUNT(*) FROM pragma_table_info('runs') WHERE name = 'fresh_value'"),
        "0");
    store.addRun(experiment, planner, makeRun({{"fresh value REAL", "2"}}));
    EXPECT_EQ(queryValue(file, "SELECT fresh_value FROM runs"), "2.0");
}

TEST_F(ResultStoreRuns, ADuplicateProgressTimeIsSkippedAsTheScriptSkipsIt) {
    const auto runId =
        store.addRun(experiment, planner,
                     makeRun({{"time REAL", "1"}}, {"best cost REAL", "time REAL"},
                             {{"inf", "0.1"}, {"3", "0.2"}, {"2.5", "0.2"}, {"1,5", "0.3"}}));
    EXPECT_EQ(queryRows(file, "SELECT runid, time, best_cost FROM progress ORDER BY rowid"),
              (std::vector<std::vector<std::string>>{{std::to_string(runId), "0.1", "NULL"},
                                                     {std::to_string(runId), "0.2", "3.0"},
                                                     {std::to_string(runId), "0.3", "1 5"}}));
}

TEST_F(ResultStorePlanners, AConfigurationIsStoredOnceAcrossInstancesAndExperiments) {
    const auto first = store.plannerConfigId(rrtConnect);
    EXPECT_EQ(store.plannerConfigId(rrtConnect), first);
    const PlannerRecord otherRange{"geometric_RRTConnect", {{"range", "0.7"}}};
    EXPECT_NE(store.plannerConfigId(otherRange), first);
    EXPECT_EQ(queryRows(file, "SELECT name, settings FROM plannerConfigs ORDER BY id"),
              (std::vector<std::vector<std::string>>{{"geometric_RRTConnect", "range = 0.5\n;"},
                                                     {"geometric_RRTConnect", "range = 0.7\n;"}}));
}

TEST_F(ResultStoreExperiments, StoresFieldsAsTheLogWillReadThemBack) {
    auto row = experimentRow("my maze");
    row.hostname = "";
    row.setup = "first\n|>>> looks like an end\nlast";
    row.cpuInfo = "";
    const auto id = store.addExperiment(row);
    EXPECT_EQ(queryRows(file, "SELECT name, hostname, setup, cpuinfo FROM experiments"),
              (std::vector<std::vector<std::string>>{
                  {"my_maze", "UNKNOWN", "first\n |>>> looks like an end\nlast\n", ""}}));

    row.totalTime = 7.25;
    store.updateExperiment(id, row);
    EXPECT_EQ(queryValue(file, "SELECT totaltime FROM experiments"), "7.25");
    EXPECT_THROW(store.updateExperiment(id + 1, row), StoreError);
}

// As ompl_benchmark_statistics adds a log's experiment properties
// (docs/log-format.md#experiment-properties).
TEST_F(ResultStoreExperiments, PropertiesBecomeColumnsOfTheirTypesAndNullWhereAnExperimentHasNone) {
    auto maze = experimentRow("maze");
    // Unsorted: the columns are added in sorted order.
    maze.properties = {
        {"world", "STRING", "alpha-1.0.dae"}, {"width", "REAL", "0.50"}, {"count", "INTEGER", "3"}};
    const auto mazeId = store.addExperiment(maze);
    auto forest = experimentRow("forest");
    // The column's type is its first creator's; a new property adds a column.
    forest.properties = {{"width", "INTEGER", "2"}, {"seeded", "BOOLEAN", "1"}};
    store.addExperiment(forest);
    using Rows = std::vector<std::vector<std::string>>;
    EXPECT_EQ(
        queryRows(file, "SELECT name, type FROM pragma_table_info('experiments') WHERE cid >= 12"),
        (Rows{
            {"count", "INTEGER"}, {"width", "REAL"}, {"world", "STRING"}, {"seeded", "BOOLEAN"}}));
    EXPECT_EQ(
        test::typedRows(file, "SELECT count, width, world, seeded FROM experiments ORDER BY id"),
        (Rows{{"i:3", "r:0.5", "t:'alpha-1.0.dae'", "NULL"}, {"NULL", "r:2", "NULL", "i:1"}}));

    // updateExperiment changes the fixed columns only.
    maze.properties.clear();
    maze.totalTime = 9;
    store.updateExperiment(mazeId, maze);
    EXPECT_EQ(test::typedRows(file, "SELECT totaltime, count, width FROM experiments WHERE id = " +
                                        std::to_string(mazeId)),
              (Rows{{"r:9", "i:3", "r:0.5"}}));
}

TEST_F(ResultStoreExperiments, PropertyValuesAreStoredAsTheLogWillReadThemBack) {
    auto row = experimentRow("maze");
    // The reader strips the line and ends the value at a " = "; a value that leaves nothing
    // cannot be written, so it is NULL.
    row.properties = {{"note", "STRING", "two\nlines  = cut here"},
                      {"blank", "STRING", " \t "},
                      {"unset", "REAL", std::nullopt},
                      {"padded", "STRING", "  inner spaces stay "}};
    store.addExperiment(row);
    EXPECT_EQ(test::typedRows(file, "SELECT note, blank, unset, padded FROM experiments"),
              (std::vector<std::vector<std::string>>{
                  {"t:'two lines'", "NULL", "NULL", "t:'  inner spaces stay'"}}));
}

TEST_F(ResultStoreExperiments,
       RefusesPropertiesThatNameAFixedColumnOrOneColumnTwiceAndStoresNothing) {
    for (const auto& properties : std::vector<std::vector<ExperimentProperty>>{
             {{"Seed", "INTEGER", "1"}},
             {{"id", "INTEGER", "1"}},
             {{"width", "REAL", "1"}, {"Width", "REAL", "2"}}}) {
        auto row = experimentRow("maze");
        row.properties = properties;
        EXPECT_THROW(store.addExperiment(row), RecordError) << properties[0].name;
    }
    EXPECT_EQ(queryValue(file, "SELECT COUNT(*) FROM experiments"), "0");
    EXPECT_EQ(queryValue(file, "SELECT COUNT(*) FROM pragma_table_info('experiments')"), "12");
    // The cache forgot the rolled-back column: the next experiment adds it again.
    auto row = experimentRow("maze");
    row.properties = {{"width", "REAL", "1"}};
    store.addExperiment(row);
    EXPECT_EQ(queryValue(file, "SELECT width FROM experiments"), "1.0");
}

TEST_F(ResultStoreJob, KeepsOneValuePerKey) {
    EXPECT_EQ(store.jobValue("seed"), std::nullopt);
    store.setJobValue("seed", "1");
    store.setJobValue("seed", "2");
    store.setJobValue("job file", "maze.cfg");
    EXPECT_EQ(store.jobValue("seed"), "2");
    EXPECT_EQ(store.jobValue("job file"), "maze.cfg");
}

}  // namespace
}  // namespace bench_mpi
