// mergeDatabase: the databases of separate jobs (one per Slurm array task, say)
// become one, which ompl_benchmark_statistics and Planner Arena read.

#include <gtest/gtest.h>

#include <fstream>

#include "bench_mpi/merge.hpp"
#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "store_test_tools.hpp"

namespace bench_mpi {
namespace {

using test::makeRun;
using test::queryRows;
using test::queryValue;
using test::ScratchDir;
using test::testData;
using test::typedRows;
using Rows = std::vector<std::vector<std::string>>;

// What one array task of a study stores: tasks firstTask.. on machine `host`. RRTConnect's
// configuration is the same in every task, RRT*'s range is the task's own.
std::filesystem::path arrayTaskDatabase(const ScratchDir& scratch, const std::string& host,
                                        int firstTask, const std::string& starRange) {
    const auto file = scratch.path() / (host + ".db");
    auto store = ResultStore::create(file);
    store.setJobValue("job file", "study.cfg");
    store.setJobValue("array task", host);
    const auto experiment = store.addExperiment(test::mazeExperimentRow(host));
    const auto connect = store.plannerConfigId({"geometric_RRTConnect", {{"range", "0.5"}}});
    const auto star = store.plannerConfigId({"geometric_RRTstar", {{"range", starRange}}});
    const auto node = store.nodeId({host, "cpu of " + host, 4, 1u << 30, "Linux", "1.5.2", "0.1.0",
                                    "job-" + host, "subreaper"});
    store.addWorker(1, node, 1000 + firstTask);
    const auto task = [&](int offset) {
        return PropertyMap{{"task id INTEGER", std::to_string(firstTask + offset)},
                           {"node id INTEGER", std::to_string(node)},
                           {"time REAL", "0." + std::to_string(firstTask + offset)},
                           {"solved BOOLEAN", "1"},
                           {"simplification time REAL", "0.001"}};
    };
    store.addRun(experiment, connect, makeRun(task(0)));
    auto crashed = makeRun(task(1));
    crashed.properties["solved BOOLEAN"] = "0";
    crashed.consoleTail = "segfault in task " + std::to_string(firstTask + 1);
    store.addRun(experiment, connect, crashed);
    store.addRun(experiment, star,
                 makeRun(task(2), {"best cost REAL", "time REAL"},
                         {{"inf", "0.1"}, {std::to_string(firstTask) + ".5", "0.2"}}));
    store.rebuildViews();
    return file;
}

// Each run by task id with what it refers to, as names: the same in any database.
const std::string runsByTask =
    "SELECT task_id, typeof(time), time, solved, p.name, p.settings, e.hostname, n.hostname, "
    "n.scheduler_job_id FROM runs JOIN plannerConfigs p ON p.id = plannerid "
    "JOIN experiments e ON e.id = experimentid LEFT JOIN bench_nodes n ON n.id = node_id "
    "ORDER BY task_id";
const std::string progressByTask =
    "SELECT task_id, progress.time, progress.best_cost FROM progress JOIN runs ON runs.id = runid "
    "ORDER BY task_id, progress.time";
const std::string consoleByTask =
    "SELECT task_id, output FROM bench_console JOIN runs ON runs.id = runid ORDER BY task_id";
const std::string workers =
    "SELECT rank, pid, hostname FROM bench_workers JOIN bench_nodes n ON n.id = nodeid "
    "ORDER BY pid";

Rows concatenated(Rows first, const Rows& second) {
    first.insert(first.end(), second.begin(), second.end());
    return first;
}

TEST(DatabaseMerge, TwoArrayTasksOfAStudyBecomeOneDatabase) {
    ScratchDir scratch;
    const auto first = arrayTaskDatabase(scratch, "node1", 0, "0.25");
    const auto second = arrayTaskDatabase(scratch, "node2", 3, "0.75");
    const auto merged = scratch.path() / "merged.db";
    {
        auto store = ResultStore::create(merged);
        const auto fromFirst = mergeDatabase(store, first);
        EXPECT_EQ(fromFirst.experiments, 1u);
        EXPECT_EQ(fromFirst.runs, 3u);
        EXPECT_EQ(fromFirst.progressRows, 2u);
        mergeDatabase(store, second);
    }
    for (const auto& query : {runsByTask, progressByTask, consoleByTask, workers})
        EXPECT_EQ(queryRows(merged, query),
                  concatenated(queryRows(first, query), queryRows(second, query)))
            << query;
    // Ids are new: the second database's runs follow the first's.
    EXPECT_EQ(queryRows(merged, "SELECT id, experimentid FROM runs ORDER BY id"),
              (Rows{{"1", "1"}, {"2", "1"}, {"3", "1"}, {"4", "2"}, {"5", "2"}, {"6", "2"}}));
    // RRTConnect's configuration is shared, as the script shares it.
    EXPECT_EQ(queryRows(merged, "SELECT name, settings FROM plannerConfigs ORDER BY id"),
              (Rows{{"geometric_RRTConnect", "range = 0.5\n;"},
                    {"geometric_RRTstar", "range = 0.25\n;"},
                    {"geometric_RRTstar", "range = 0.75\n;"}}));
    EXPECT_EQ(queryValue(merged, "SELECT COUNT(*) FROM enums WHERE name = 'termination'"), "9");
    // Each database's job rows, under its path.
    EXPECT_EQ(queryRows(merged, "SELECT source, key, value FROM bench_merged_jobs ORDER BY rowid"),
              (Rows{{first.string(), "array task", "node1"},
                    {first.string(), "job file", "study.cfg"},
                    {second.string(), "array task", "node2"},
                    {second.string(), "job file", "study.cfg"}}));
    EXPECT_EQ(queryValue(merged, "SELECT COUNT(*) FROM bench_job"), "0");
    // The views see every run.
    EXPECT_EQ(queryValue(merged, "SELECT COUNT(*) FROM bestPlannerConfigsPerExperiment"), "4");
}

TEST(DatabaseMerge, TheMergedDatabaseReadsAsTheScriptReadsItsLogs) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    ScratchDir scratch;
    const auto merged = scratch.path() / "merged.db";
    auto store = ResultStore::create(merged);
    mergeDatabase(store, arrayTaskDatabase(scratch, "node1", 0, "0.25"));
    mergeDatabase(store, arrayTaskDatabase(scratch, "node2", 3, "0.75"));
    // bench_planner_properties came along: each experiment's log lists its properties.
    std::vector<std::filesystem::path> logs;
    for (const auto& experiment : store.experiments()) {
        logs.push_back(scratch.path() / ("experiment" + std::to_string(experiment.id) + ".log"));
        std::ofstream out(logs.back());
        writeLog(store, experiment.id, out);
    }
    const auto check = test::runRoundTripCheck(merged, logs, scratch);
    EXPECT_EQ(check.exitStatus, 0) << check.output;

    // The script's -v builds the same views on a copy.
    const auto copy = scratch.path() / "copy.db";
    queryRows(merged, "VACUUM INTO '" + copy.string() + "'");
    const auto views = test::runCommand(
        "'" + test::statisticsScript.string() + "' -v -d '" + copy.string() + "'", scratch);
    ASSERT_EQ(views.exitStatus, 0) << views.output;
    const std::string viewSql = "SELECT sql FROM sqlite_master WHERE type = 'view' ORDER BY name";
    EXPECT_EQ(queryRows(merged, viewSql), queryRows(copy, viewSql));
    EXPECT_EQ(queryRows(merged, "SELECT * FROM bestPlannerConfigs"),
              queryRows(copy, "SELECT * FROM bestPlannerConfigs"));
}

TEST(DatabaseMerge, IntoADatabaseWithRunsTheNewRunsFollow) {
    ScratchDir scratch;
    const auto first = arrayTaskDatabase(scratch, "node1", 0, "0.25");
    const auto second = arrayTaskDatabase(scratch, "node2", 3, "0.75");
    const auto before = queryRows(first, runsByTask);
    {
        auto store = ResultStore::open(first);
        mergeDatabase(store, second);
    }
    EXPECT_EQ(queryRows(first, runsByTask), concatenated(before, queryRows(second, runsByTask)));
    EXPECT_EQ(queryRows(first, "SELECT hostname, isolation FROM bench_nodes ORDER BY id"),
              (Rows{{"node1", "subreaper"}, {"node2", "subreaper"}}));
}

TEST(DatabaseMerge, DatabasesTheScriptMadeMergeIntoWhatTheScriptMakesOfAllTheirLogs) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    ScratchDir scratch;
    const std::vector<std::filesystem::path> logs = {testData("maze_se2_example.log"),
                                                     testData("script_quirks.log")};
    const auto first = test::scriptDatabase("first.db", {logs[0]}, scratch);
    const auto second = test::scriptDatabase("second.db", {logs[1]}, scratch);
    const auto merged = scratch.path() / "merged.db";
    {
        auto store = ResultStore::create(merged);
        mergeDatabase(store, first);
        mergeDatabase(store, second);
    }
    // Experiment-property columns of both (num_obstacles, numobstacles), their types, the
    // first status enum kept: everything as the script makes it of the two logs at once.
    EXPECT_EQ(test::differencesFrom(merged, test::scriptDatabase("both.db", logs, scratch)),
              std::vector<std::string>{});
}

// Values another program wrote, which no run a worker sends and no log can hold, are stored
// as a run's values are: line breaks become spaces, "; " in a run value ", ", ',' and ';' in
// a progress value spaces, and '' NULL.
TEST(DatabaseMerge, ValuesAreStoredAsARunsValuesAre) {
    ScratchDir scratch;
    const auto other = arrayTaskDatabase(scratch, "node1", 0, "0.25");
    queryRows(other,
              "UPDATE runs SET simplification_time = 'a; b' || char(10) || 'c' WHERE task_id = 0");
    queryRows(other, "UPDATE runs SET simplification_time = '' WHERE task_id = 1");
    queryRows(other, "UPDATE progress SET best_cost = '1,5;2' WHERE best_cost IS NULL");
    const auto merged = scratch.path() / "merged.db";
    {
        auto store = ResultStore::create(merged);
        mergeDatabase(store, other);
    }
    EXPECT_EQ(typedRows(merged, "SELECT simplification_time FROM runs ORDER BY task_id"),
              (Rows{{"t:'a, b c'"}, {"NULL"}, {"r:0.001"}}));
    EXPECT_EQ(typedRows(merged, "SELECT best_cost FROM progress ORDER BY time"),
              (Rows{{"t:'1 5 2'"}, {"r:0.5"}}));
}

TEST(DatabaseMerge, AFailedMergeLeavesTheDatabaseAsItWas) {
    ScratchDir scratch;
    const auto merged = scratch.path() / "merged.db";
    auto store = ResultStore::create(merged);
    mergeDatabase(store, arrayTaskDatabase(scratch, "node1", 0, "0.25"));
    const auto before = test::databaseDump(merged);

    // A database whose run names an experiment it does not have (and a column ours lacks).
    const auto broken = arrayTaskDatabase(scratch, "node2", 3, "0.75");
    queryRows(broken, "ALTER TABLE runs ADD COLUMN \"new column\" REAL");
    queryRows(broken, "UPDATE runs SET experimentid = 99 WHERE id = 3");
    try {
        mergeDatabase(store, broken);
        FAIL() << "merged";
    } catch (const StoreError& error) {
        EXPECT_EQ(
            std::string(error.what()),
            broken.string() + ": a row refers to id 99 of experiments, which has no such row");
    }
    EXPECT_EQ(test::databaseDump(merged), before);
}

TEST(DatabaseMerge, RefusesWhatIsNotAnotherDatabase) {
    ScratchDir scratch;
    const auto file = scratch.path() / "ours.db";
    auto store = ResultStore::create(file);
    const auto message = [&](const std::filesystem::path& other) {
        try {
            mergeDatabase(store, other);
        } catch (const StoreError& error) {
            return std::string(error.what());
        }
        return std::string("(merged)");
    };
    EXPECT_EQ(message(file), "cannot merge database " + file.string() + " into itself");
    EXPECT_EQ(message(scratch.path() / "missing.db"),
              "database " + (scratch.path() / "missing.db").string() + " does not exist");
    const auto notes = scratch.write("notes.db", "not a database\n");
    EXPECT_EQ(message(notes), "database " + notes.string() + " is not an SQLite database");
}

}  // namespace
}  // namespace bench_mpi
