// ResultStore::open and the writer lock: adding to a database made before (by bench_mpi or by
// ompl_benchmark_statistics), and one writer at a time.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "bench_mpi/results.hpp"
#include "store_fixtures.hpp"

namespace bench_mpi {
namespace {

using test::diesOfASignal;
using test::experimentRow;
using test::makeRun;
using test::queryRows;
using test::queryValue;
using test::ResultStoreExperiments;
using test::ScratchDir;
using Rows = std::vector<std::vector<std::string>>;

std::string thisHost() {
    char name[256] = {};
    gethostname(name, sizeof name - 1);
    return name;
}

std::string openError(const std::filesystem::path& file) {
    try {
        ResultStore::open(file);
    } catch (const StoreError& error) {
        return error.what();
    }
    return "(opened)";
}

TEST(ResultStoreOpen, AddsToADatabaseItMadeBefore) {
    ScratchDir scratch;
    const auto file = scratch.path() / "results.db";
    std::int64_t experiment = 0, planner = 0;
    {
        auto store = ResultStore::create(file);
        experiment = store.addExperiment(experimentRow("maze"));
        planner = store.plannerConfigId({"geometric_RRT", {}});
        store.addRun(experiment, planner, makeRun({{"task id INTEGER", "4"}, {"time REAL", "1"}}));
    }
    auto store = ResultStore::open(file);
    const auto experiments = store.experiments();
    ASSERT_EQ(experiments.size(), 1u);
    EXPECT_EQ(experiments[0].id, experiment);
    EXPECT_EQ(experiments[0].row.name, "maze");
    EXPECT_EQ(experiments[0].row.runCount, 3);
    EXPECT_EQ(store.plannerConfigId({"geometric_RRT", {}}), planner);
    store.addRun(experiment, planner, makeRun({{"task id INTEGER", "7"}, {"time REAL", "2"}}));
    auto ids = store.storedTaskIds();
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<std::uint64_t>{4, 7}));
    EXPECT_EQ(queryValue(file, "PRAGMA journal_mode"), "wal");
}

TEST(ResultStoreOpen, TakesADatabaseTheScriptMadeAndAddsOnlyBenchTables) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    ScratchDir scratch;
    const auto file =
        test::scriptDatabase("script.db", {test::testData("maze_se2_example.log")}, scratch);
    const auto before = queryRows(file, "SELECT * FROM runs ORDER BY id");
    auto store = ResultStore::open(file);
    EXPECT_EQ(queryValue(file, "PRAGMA journal_mode"), "wal");
    EXPECT_EQ(queryRows(file,
                        "SELECT name FROM sqlite_master WHERE type = 'table' AND name LIKE "
                        "'bench%' ORDER BY name"),
              (Rows{{"bench_console"},
                    {"bench_job"},
                    {"bench_nodes"},
                    {"bench_planner_properties"},
                    {"bench_workers"}}));
    EXPECT_EQ(queryRows(file, "SELECT * FROM runs ORDER BY id"), before);
    const auto experiments = store.experiments();
    ASSERT_EQ(experiments.size(), 1u);
    EXPECT_EQ(experiments[0].row.name, "maze_se2");
    EXPECT_EQ(experiments[0].row.version, "OMPL version");
    EXPECT_EQ(experiments[0].row.seed, "11020422980286146");
    EXPECT_EQ(experiments[0].row.memoryLimit, 1000);
    EXPECT_TRUE(store.storedTaskIds().empty());  // runs has no task_id column
}

TEST(ResultStoreOpen, RefusesAMissingFileAndLeavesNothingBehind) {
    ScratchDir scratch;
    const auto file = scratch.path() / "missing.db";
    EXPECT_EQ(openError(file), "database " + file.string() + " does not exist");
    EXPECT_TRUE(std::filesystem::is_empty(scratch.path()));
}

TEST(ResultStoreOpen, RefusesAFileThatIsNotADatabaseAndLeavesItAlone) {
    ScratchDir scratch;
    const auto file = scratch.write("notes.db", "these are notes, not a database\n");
    EXPECT_EQ(openError(file), "database " + file.string() + " is not an SQLite database");
    EXPECT_EQ(test::readFile(file), "these are notes, not a database\n");
}

TEST(ResultStoreOpen, RefusesADatabaseWithoutOmplsTables) {
    ScratchDir scratch;
    const auto file = scratch.path() / "other.db";
    std::ofstream(file).close();
    queryRows(file, "CREATE TABLE inventory (item TEXT)");
    EXPECT_EQ(openError(file), "database " + file.string() +
                                   " is not one of OMPL's benchmark schema: it has no "
                                   "experiments table");
    EXPECT_EQ(queryValue(file, "SELECT COUNT(*) FROM sqlite_master"), "1");
}

// What a create() killed before its tables were committed left, when it made them in place (as
// bench_mpi did before it made them under a hidden name): a WAL database without a table; and an
// empty file. Neither holds anything to resume, and neither is overwritten.
TEST(ResultStoreOpen, RefusesAFileWithoutTablesSayingToRemoveIt) {
    ScratchDir scratch;
    const auto tableless = scratch.write("tableless.db", "");
    queryRows(tableless, "PRAGMA journal_mode=WAL");
    const auto size = std::filesystem::file_size(tableless);
    const auto empty = scratch.write("empty.db", "");
    for (const auto& file : {tableless, empty})
        EXPECT_EQ(openError(file), "database " + file.string() +
                                       " has no tables, so it holds no results (an empty file, "
                                       "or one left by an older bench_mpi killed while creating "
                                       "it): remove it to start afresh");
    EXPECT_EQ(std::filesystem::file_size(tableless), size);
    EXPECT_EQ(std::filesystem::file_size(empty), 0u);
}

TEST(ResultStoreLock, ASecondWriterIsRefusedWhileTheFirstLivesAndWelcomeAfter) {
    ScratchDir scratch;
    const auto file = scratch.path() / "results.db";
    {
        auto first = ResultStore::create(file);
        EXPECT_EQ(test::readFile(file.string() + ".lock"),
                  std::to_string(getpid()) + " " + thisHost() + "\n");
        EXPECT_EQ(openError(file), "database " + file.string() +
                                       " is being written by another bench_mpi (pid " +
                                       std::to_string(getpid()) + " on host " + thisHost() +
                                       "); a database takes one writer at a time: wait until "
                                       "that one ends, or stop it");
    }
    EXPECT_FALSE(std::filesystem::exists(file.string() + ".lock"));
    auto second = ResultStore::open(file);
    EXPECT_THROW(ResultStore::open(file), StoreError);
}

// A child process opens the database and holds it until the parent lets it go.
TEST(ResultStoreLock, HoldsAgainstOtherProcesses) {
    ScratchDir scratch;
    const auto file = scratch.path() / "results.db";
    ResultStore::create(file);
    int ready[2], release[2];
    ASSERT_EQ(pipe(ready), 0);
    ASSERT_EQ(pipe(release), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        close(ready[0]);
        close(release[1]);
        int status = 0;
        try {
            auto store = ResultStore::open(file);
            char byte = 1;
            if (write(ready[1], &byte, 1) != 1) status = 1;
            if (read(release[0], &byte, 1) < 0) status = 1;  // returns 0 when the parent closes
        } catch (const StoreError&) {
            status = 2;
        }
        _exit(status);
    }
    close(ready[1]);
    close(release[0]);
    char byte = 0;
    ASSERT_EQ(read(ready[0], &byte, 1), 1);
    const auto message = openError(file);
    EXPECT_NE(message.find("is being written by another bench_mpi (pid " + std::to_string(child) +
                           " on host "),
              std::string::npos)
        << message;
    close(release[1]);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    EXPECT_NO_THROW(ResultStore::open(file));
    close(ready[0]);
}

TEST(ResultStoreLock, AKilledWritersLockFileDoesNotBlock) {
    ScratchDir scratch;
    const auto file = scratch.path() / "results.db";
    ASSERT_TRUE(diesOfASignal([&] {
        auto store = ResultStore::create(file);
        kill(getpid(), SIGKILL);  // no destructor: the lock file stays
    }));
    ASSERT_TRUE(std::filesystem::exists(file.string() + ".lock"));
    EXPECT_NO_THROW(ResultStore::open(file));
}

TEST_F(ResultStoreExperiments, ReadsBackEveryFixedColumn) {
    auto row = experimentRow("first");
    row.timeLimit = std::nan("");  // stored as NULL
    const auto first = store.addExperiment(row);
    const auto second = store.addExperiment(experimentRow("second"));
    const auto experiments = store.experiments();
    ASSERT_EQ(experiments.size(), 2u);
    EXPECT_EQ(experiments[0].id, first);
    EXPECT_EQ(experiments[1].id, second);
    const auto& stored = experiments[0].row;
    EXPECT_EQ(stored.name, "first");
    EXPECT_EQ(stored.totalTime, 2.5);
    EXPECT_TRUE(std::isnan(stored.timeLimit));
    EXPECT_EQ(stored.memoryLimit, 1000);
    EXPECT_EQ(stored.runCount, 3);
    EXPECT_EQ(stored.version, "OMPL 1.5.2");
    EXPECT_EQ(stored.hostname, "node1");
    EXPECT_EQ(stored.cpuInfo, "cpu\n");
    EXPECT_EQ(stored.date, "2024-01-31 14:05:09");
    EXPECT_EQ(stored.seed, "42");
    EXPECT_EQ(stored.setup, "setup\n");
}

TEST_F(ResultStoreExperiments, ReadsBackThePropertiesItHolds) {
    auto row = experimentRow("maze");
    row.properties = {{"width", "REAL", "0.50"}, {"world", "STRING", "alpha"}};
    store.addExperiment(row);
    row.properties = {{"count", "INTEGER", "7"}};
    store.addExperiment(row);
    const auto experiments = store.experiments();
    ASSERT_EQ(experiments.size(), 2u);
    const auto shown = [](const std::vector<ExperimentProperty>& properties) {
        std::vector<std::string> texts;
        for (const auto& property : properties)
            texts.push_back(property.name + " " + property.type + " = " + property.value.value());
        return texts;
    };
    EXPECT_EQ(shown(experiments[0].row.properties),
              (std::vector<std::string>{"width REAL = 0.5", "world STRING = alpha"}));
    EXPECT_EQ(shown(experiments[1].row.properties),
              (std::vector<std::string>{"count INTEGER = 7"}));
}

TEST_F(ResultStoreExperiments, SaysWhichPropertiesDifferFromTheGivenOnes) {
    auto row = experimentRow("maze");
    row.properties = {{"width", "REAL", "0.5"}, {"world", "STRING", "alpha"}};
    const auto maze = store.addExperiment(row);
    row.properties = {{"count", "INTEGER", "7"}};
    const auto forest = store.addExperiment(row);

    // Compared as stored: "0.50" is the REAL 0.5; the other experiment's column is NULL here.
    EXPECT_EQ(store.propertiesDifferingFrom(
                  maze, {{"world", "STRING", "alpha"}, {"width", "REAL", "0.50"}}),
              std::vector<std::string>{});
    EXPECT_EQ(store.propertiesDifferingFrom(maze, {{"width", "REAL", "0.25"},
                                                   {"world", "STRING", "alpha"},
                                                   {"count", "INTEGER", "1"}}),
              (std::vector<std::string>{"width", "count"}));
    EXPECT_EQ(store.propertiesDifferingFrom(maze, {{"width", "REAL", "0.5"}}),
              std::vector<std::string>{"world"});
    EXPECT_EQ(store.propertiesDifferingFrom(
                  forest, {{"count", "INTEGER", "7"}, {"depth", "INTEGER", std::nullopt}}),
              std::vector<std::string>{});
    EXPECT_EQ(store.propertiesDifferingFrom(forest,
                                            {{"count", "INTEGER", "7"}, {"depth", "INTEGER", "3"}}),
              std::vector<std::string>{"depth"});
}

TEST_F(ResultStoreExperiments, StoredTaskIdsSkipsRunsWithoutOne) {
    EXPECT_TRUE(store.storedTaskIds().empty());
    const auto experiment = store.addExperiment(experimentRow("maze"));
    const auto planner = store.plannerConfigId({"geometric_RRT", {}});
    store.addRun(experiment, planner, makeRun({{"time REAL", "1"}}));
    EXPECT_TRUE(store.storedTaskIds().empty());
    for (const char* id : {"12", "3", "9000000000"})
        store.addRun(experiment, planner, makeRun({{"task id INTEGER", id}}));
    store.addRun(experiment, planner, makeRun({{"time REAL", "1"}}));
    auto ids = store.storedTaskIds();
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<std::uint64_t>{3, 12, 9000000000}));
}

}  // namespace
}  // namespace bench_mpi
