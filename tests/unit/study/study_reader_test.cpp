// Study: reading each kind of database of the schema (bench_mpi's own, a running job's, an
// imported OMPL or MoveIt log, a merged one, ompl_benchmark_statistics' own), checked against
// values read off the logs by hand and against sqlite3 on the same file.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <fstream>
#include <optional>

#include "bench_mpi/merge.hpp"
#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "bench_mpi/study.hpp"
#include "results_test_tools.hpp"

namespace bench_mpi {
namespace {

using test::filesIn;
using test::makeRun;
using test::queryValue;
using test::ScratchDir;
using test::testData;

PropertyMap runProperties(const std::string& time, const std::string& solved,
                          const std::string& status, const std::string& termination,
                          std::int64_t node) {
    return {{"time REAL", time},
            {"solved BOOLEAN", solved},
            {"status ENUM", status},
            {"termination ENUM", termination},
            {"node id INTEGER", std::to_string(node)}};
}

// bench_mpi's own: RRTConnect 3 runs (one killed at its hard timeout), RRT* 2 runs with
// best cost and progress; two nodes.
std::filesystem::path benchDatabase(const ScratchDir& scratch) {
    const auto file = scratch.path() / "bench.db";
    auto store = ResultStore::create(file);
    store.setJobValue("state", "complete");
    const auto experiment = store.addExperiment(test::mazeExperimentRow("node1"));
    const auto connect = store.plannerConfigId({"geometric_RRTConnect", {{"range", "0.5"}}});
    const auto star = store.plannerConfigId({"geometric_RRTstar", {{"range", "0.5"}}});
    const auto node1 = store.nodeId({"node1", "Architecture: x86_64\nModel name:   Test CPU 9000\n",
                                     4, 1u << 30, "Linux", "1.5.2", "0.1.0", "77", "subreaper"});
    const auto node2 =
        store.nodeId({"node2", "", 2, 1u << 29, "Linux", "1.5.2", "0.1.0", "77", "pid namespace"});
    store.addRun(experiment, connect, makeRun(runProperties("0.25", "1", "6", "0", node1)));
    store.addRun(experiment, connect, makeRun(runProperties("0.5", "1", "6", "0", node2)));
    auto killed = makeRun(runProperties("1.5", "0", "4", "1", node2));
    killed.consoleTail = "still planning\n";
    store.addRun(experiment, connect, killed);
    auto starRun = [&](const std::string& time, const std::string& cost) {
        auto properties = runProperties(time, "1", "6", "0", node1);
        properties["best cost REAL"] = cost;
        return makeRun(properties, {"best cost REAL", "time REAL"},
                       {{"inf", "0.1"}, {cost, "0.2"}});
    };
    store.addRun(experiment, star, starRun("1", "3.5"));
    store.addRun(experiment, star, starRun("1", "2.5"));
    return file;
}

const RunGroup& groupOf(const std::vector<RunGroup>& groups, const Study& study,
                        const std::string& planner) {
    for (const RunGroup& group : groups)
        if (study.planners()[group.planner].displayName == planner) return group;
    throw std::runtime_error("no group of " + planner);
}

std::uint64_t countOf(const std::vector<ValueCount>& counts, const std::string& label) {
    for (const ValueCount& count : counts)
        if (count.label == label) return count.count;
    return 0;
}

TEST(StudyReader, ReadsBenchMpisOwnDatabase) {
    const ScratchDir scratch;
    const auto file = benchDatabase(scratch);
    const Study study = Study::open(file);

    ASSERT_EQ(study.experiments().size(), 1u);
    const Experiment& experiment = study.experiments()[0];
    EXPECT_EQ(experiment.name, "maze");
    EXPECT_EQ(experiment.timeLimit, 1);
    EXPECT_EQ(experiment.version, "OMPL 1.5.2");
    EXPECT_TRUE(experiment.parameters.empty());

    ASSERT_EQ(study.planners().size(), 2u);
    EXPECT_EQ(study.planners()[0].name, "geometric_RRTConnect");
    EXPECT_EQ(study.planners()[0].displayName, "RRTConnect");
    EXPECT_EQ(study.planners()[0].configs.at(0).settings,
              queryValue(file, "SELECT settings FROM plannerConfigs WHERE id = 1"));

    ASSERT_NE(study.runAttribute("time"), nullptr);
    EXPECT_EQ(study.runAttribute("time")->kind, AttributeKind::Real);
    EXPECT_EQ(study.runAttribute("solved")->kind, AttributeKind::Boolean);
    EXPECT_EQ(study.runAttribute("node_id")->kind, AttributeKind::Integer);
    EXPECT_EQ(study.runAttribute("best_cost")->label, "best cost");
    const Attribute* status = study.runAttribute("status");
    ASSERT_EQ(status->kind, AttributeKind::Enum);
    EXPECT_EQ(status->enumLabels.at(6), "Exact solution");
    EXPECT_EQ(study.runAttribute("termination")->enumLabels.at(1), "hard timeout");
    EXPECT_TRUE(study.hasTermination());
    EXPECT_EQ(study.timeAttribute()->column, "time");
    ASSERT_EQ(study.progressAttributes().size(), 1u);
    EXPECT_EQ(study.progressAttributes()[0].column, "best_cost");

    const auto groups = study.runGroups({"time", "solved", "status", "best_cost"});
    ASSERT_EQ(groups.size(), 2u);
    const RunGroup& connect = groupOf(groups, study, "RRTConnect");
    EXPECT_EQ(connect.runs, 3u);
    EXPECT_EQ(connect.attributes[0].values, (std::vector<double>{0.25, 0.5, 1.5}));
    EXPECT_EQ(connect.attributes[0].missing, 0u);
    EXPECT_EQ(countOf(connect.attributes[1].counts, "true"), 2u);
    EXPECT_EQ(countOf(connect.attributes[1].counts, "false"), 1u);
    EXPECT_EQ(countOf(connect.attributes[2].counts, "Exact solution"), 2u);
    EXPECT_EQ(countOf(connect.attributes[2].counts, "Timeout"), 1u);
    EXPECT_EQ(connect.attributes[3].missing, 3u);  // RRTConnect has no best cost
    EXPECT_EQ(countOf(connect.endings, "completed"), 2u);
    EXPECT_EQ(countOf(connect.endings, "hard timeout"), 1u);
    const RunGroup& star = groupOf(groups, study, "RRTstar");
    EXPECT_EQ(star.attributes[3].values, (std::vector<double>{2.5, 3.5}));
    EXPECT_EQ(countOf(star.endings, "completed"), 2u);

    const auto times = study.runTimes();
    ASSERT_EQ(times.size(), 2u);
    const auto& connectTimes = study.planners()[times[0].planner].displayName == "RRTConnect"
                                   ? times[0].runs
                                   : times[1].runs;
    ASSERT_EQ(connectTimes.size(), 3u);  // in run id order, each time with its solved
    EXPECT_EQ(connectTimes[0].time, 0.25);
    EXPECT_TRUE(connectTimes[0].solved);
    EXPECT_EQ(connectTimes[2].time, 1.5);
    EXPECT_FALSE(connectTimes[2].solved);

    // The solved runs' values, the unsolved ones counted apart.
    const auto solved = study.solvedRuns({"time", "best_cost"});
    ASSERT_EQ(solved.size(), 2u);
    const SolvedRuns& connectSolved =
        study.planners()[solved[0].planner].displayName == "RRTConnect" ? solved[0] : solved[1];
    EXPECT_EQ(connectSolved.solved, 2u);
    EXPECT_EQ(connectSolved.unsolved, 1u);
    EXPECT_EQ(connectSolved.unknown, 0u);
    EXPECT_EQ(connectSolved.ofSolved.at(0).values, (std::vector<double>{0.25, 0.5}));
    EXPECT_EQ(connectSolved.ofSolved.at(1).missing, 2u);
    const SolvedRuns& starSolved = &connectSolved == &solved[0] ? solved[1] : solved[0];
    EXPECT_EQ(starSolved.ofSolved.at(1).values, (std::vector<double>{2.5, 3.5}));
    EXPECT_THROW(study.solvedRuns({"no_such_column"}), StudyError);

    ASSERT_EQ(study.nodes().size(), 2u);
    EXPECT_EQ(study.nodes()[0].cpuModel, "Test CPU 9000");
    EXPECT_EQ(study.nodes()[0].cores, 4);
    EXPECT_EQ(study.nodes()[0].schedulerJobId, "77");
    EXPECT_EQ(study.nodes()[1].isolation, "pid namespace");
    const auto byNode = study.byNode("time");
    ASSERT_EQ(byNode.size(), 3u);  // RRTConnect on node1 and node2, RRT* on node1
    EXPECT_EQ(byNode[1].nodeId, study.nodes()[1].id);
    EXPECT_EQ(byNode[1].values.values, (std::vector<double>{0.5, 1.5}));

    const auto abnormal = study.abnormalRuns(10);
    ASSERT_EQ(abnormal.total, 1u);
    EXPECT_EQ(abnormal.first.at(0).ending, "hard timeout");
    EXPECT_EQ(abnormal.first.at(0).status, "Timeout");
    EXPECT_EQ(abnormal.first.at(0).console, "still planning\n");
    EXPECT_EQ(abnormal.first.at(0).nodeId, study.nodes()[1].id);
    EXPECT_EQ(study.abnormalRuns(0).first.size(), 0u);

    std::vector<ProgressSample> samples;
    study.forEachProgressSample({"best_cost"},
                                [&](const ProgressSample& sample) { samples.push_back(sample); });
    ASSERT_EQ(samples.size(), 4u);
    EXPECT_EQ(samples[0].time, 0.1);
    EXPECT_FALSE(samples[0].values.at(0));  // inf: no solution yet
    EXPECT_EQ(samples[1].values.at(0), 3.5);
    EXPECT_EQ(samples[3].values.at(0), 2.5);
    EXPECT_EQ(study.planners()[samples[3].planner].displayName, "RRTstar");

    ASSERT_EQ(study.jobValues().size(), 1u);
    EXPECT_EQ(study.jobValues()[0].second, "complete");
}

TEST(StudyReader, ReadsARunningJobsDatabaseWithoutBlockingItsWriter) {
    const ScratchDir scratch;
    const auto file = scratch.path() / "running.db";
    auto store = ResultStore::create(file);
    const auto experiment = store.addExperiment(test::mazeExperimentRow("node1"));
    const auto planner = store.plannerConfigId({"geometric_RRTConnect", {}});
    store.addRun(experiment, planner, makeRun(runProperties("0.25", "1", "6", "0", 1)));

    const Study study = Study::open(file);  // holds its snapshot while the job goes on
    store.addRun(experiment, planner, makeRun(runProperties("0.5", "1", "6", "0", 1)));
    EXPECT_EQ(study.runGroups({}).at(0).runs, 1u);
    EXPECT_EQ(Study::open(file).runGroups({}).at(0).runs, 2u);
    EXPECT_EQ(queryValue(file, "PRAGMA journal_mode"), "wal");
}

using Names = std::vector<std::string>;

// A read-only SQLite connection to a WAL database makes its -wal and -shm and cannot remove
// them; a Study leaves the folder and the database as it found them.
TEST(StudyReader, LeavesNothingBesideAFinishedDatabase) {
    const ScratchDir scratch;
    const auto file = benchDatabase(scratch);
    ASSERT_EQ(queryValue(file, "PRAGMA journal_mode"), "wal");
    ASSERT_EQ(filesIn(scratch.path()), Names{"bench.db"});
    const std::string before = test::readFile(file);
    {
        const Study study = Study::open(file);
        EXPECT_EQ(study.runGroups({}).size(), 2u);
        EXPECT_EQ(filesIn(scratch.path()), (Names{"bench.db", "bench.db-shm", "bench.db-wal"}));
    }
    EXPECT_EQ(filesIn(scratch.path()), Names{"bench.db"});
    EXPECT_EQ(test::readFile(file), before);
}

// The job ends while a reader holds its snapshot, so its writer cannot remove its -wal: the
// reader, closing last, does, and the database holds every run the writer committed.
TEST(StudyReader, AReaderThatOutlivesTheWriterLeavesNothingBesideTheDatabase) {
    const ScratchDir scratch;
    const auto file = scratch.path() / "running.db";
    std::optional<Study> study;
    {
        auto store = ResultStore::create(file);
        const auto experiment = store.addExperiment(test::mazeExperimentRow("node1"));
        const auto planner = store.plannerConfigId({"geometric_RRTConnect", {}});
        store.addRun(experiment, planner, makeRun(runProperties("0.25", "1", "6", "0", 1)));
        study.emplace(Study::open(file));
        store.addRun(experiment, planner, makeRun(runProperties("0.5", "1", "6", "0", 1)));
    }
    EXPECT_EQ(filesIn(scratch.path()), (Names{"running.db", "running.db-shm", "running.db-wal"}));
    EXPECT_EQ(study->runGroups({}).at(0).runs, 1u);
    study.reset();
    EXPECT_EQ(filesIn(scratch.path()), Names{"running.db"});
    EXPECT_EQ(Study::open(file).runGroups({}).at(0).runs, 2u);
    EXPECT_EQ(filesIn(scratch.path()), Names{"running.db"});
}

// maze_se2_example.log, read by hand: RRTConnect solved 1 of 2 (times 0.000390128 and
// 0.300412), RRT* solved 1 of 2 (best cost 2.356878 and inf), num_obstacles 10, RRT*'s first
// run has three progress samples, its second only inf ones.
void expectTheMazeExample(const Study& study) {
    ASSERT_EQ(study.experiments().size(), 1u);
    const Experiment& experiment = study.experiments()[0];
    EXPECT_EQ(experiment.name, "maze_se2");
    EXPECT_EQ(experiment.hostname, "node017");
    EXPECT_EQ(experiment.timeLimit, 0.3);
    EXPECT_EQ(experiment.runCount, 2);
    ASSERT_EQ(study.experimentParameters().size(), 1u);
    EXPECT_EQ(study.experimentParameters()[0].column, "num_obstacles");
    EXPECT_EQ(study.experimentParameters()[0].kind, AttributeKind::Integer);
    EXPECT_EQ(experiment.parameters.at(0), "10");
    EXPECT_FALSE(study.hasTermination());
    EXPECT_EQ(study.endings(), (std::vector<std::string>{"completed", "crash", "not recorded"}));

    const auto groups = study.runGroups({"time", "solved", "best_cost", "status"});
    ASSERT_EQ(groups.size(), 2u);
    const RunGroup& connect = groupOf(groups, study, "RRTConnect");
    EXPECT_EQ(connect.attributes[0].values, (std::vector<double>{0.000390128, 0.300412}));
    EXPECT_EQ(countOf(connect.attributes[1].counts, "true"), 1u);
    EXPECT_EQ(countOf(connect.attributes[3].counts, "Timeout"), 1u);
    EXPECT_EQ(countOf(connect.endings, "completed"), 2u);
    const RunGroup& star = groupOf(groups, study, "RRTstar");
    EXPECT_EQ(star.attributes[2].values, (std::vector<double>{2.356878}));
    EXPECT_EQ(star.attributes[2].missing, 1u);
    EXPECT_EQ(countOf(star.attributes[3].counts, "Approximate solution"), 1u);

    std::size_t present = 0, absent = 0;
    study.forEachProgressSample({"best_cost"}, [&](const ProgressSample& sample) {
        ++(sample.values.at(0) ? present : absent);
    });
    EXPECT_EQ(present, 3u);
    EXPECT_EQ(absent, 3u);
    EXPECT_EQ(study.abnormalRuns(10).total, 0u);
    EXPECT_TRUE(study.nodes().empty());
}

TEST(StudyReader, ReadsAnImportedOmplLog) {
    const ScratchDir scratch;
    const auto file = scratch.path() / "imported.db";
    {
        auto store = ResultStore::create(file);
        importLog(store, testData("maze_se2_example.log"));
    }
    expectTheMazeExample(Study::open(file));
}

TEST(StudyReader, ReadsTheDatabaseOfOmplBenchmarkStatistics) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    const ScratchDir scratch;
    const auto file =
        test::scriptDatabase("script.db", {testData("maze_se2_example.log")}, scratch);
    const Study study = Study::open(file);
    expectTheMazeExample(study);
    EXPECT_EQ(study.experiments()[0].version, queryValue(file, "SELECT version FROM experiments"));
}

// moveit_benchmark.log by hand: kitchen, RRTkConfigDefault 3 runs (solved 1, 0, 1; total_time
// 0.104471, 5.0018539428710938, 0.088849999999999998), PRMkConfigDefault 2 runs.
TEST(StudyReader, ReadsAnImportedMoveItLog) {
    const ScratchDir scratch;
    const auto file = scratch.path() / "moveit.db";
    {
        auto store = ResultStore::create(file);
        importLog(store, testData("moveit_benchmark.log"));
    }
    const Study study = Study::open(file);
    ASSERT_EQ(study.experiments().size(), 1u);
    EXPECT_EQ(study.experiments()[0].name, "kitchen");
    ASSERT_NE(study.timeAttribute(), nullptr);
    EXPECT_EQ(study.timeAttribute()->column, "total_time");
    EXPECT_EQ(study.planners()[0].displayName, "OMPL_RRTkConfigDefault");
    const auto groups = study.runGroups({"total_time", "solved"});
    ASSERT_EQ(groups.size(), 2u);
    EXPECT_EQ(groups[0].runs, 3u);
    EXPECT_EQ(groups[0].attributes[0].values,
              (std::vector<double>{0.088849999999999998, 0.104471, 5.0018539428710938}));
    EXPECT_EQ(countOf(groups[0].attributes[1].counts, "false"), 1u);
    EXPECT_EQ(countOf(groups[0].endings, "not recorded"), 3u);  // MoveIt records no status
    EXPECT_EQ(groups[1].runs, 2u);

    // Kaplan-Meier reads runTimes: total_time, in run id order, each with its solved.
    const auto times = study.runTimes();
    ASSERT_EQ(times.size(), 2u);
    const auto rrt = std::find_if(times.begin(), times.end(), [&](const RunTimes& t) {
        return study.planners()[t.planner].displayName == "OMPL_RRTkConfigDefault";
    });
    ASSERT_NE(rrt, times.end());
    ASSERT_EQ(rrt->runs.size(), 3u);
    EXPECT_EQ(rrt->runs[0].time, 0.104471);
    EXPECT_TRUE(rrt->runs[0].solved);
    EXPECT_EQ(rrt->runs[1].time, 5.0018539428710938);
    EXPECT_FALSE(rrt->runs[1].solved);
    EXPECT_EQ(rrt->runs[2].time, 0.088849999999999998);
    EXPECT_TRUE(rrt->runs[2].solved);
}

TEST(StudyReader, ReadsAMergedDatabaseOfBenchMpiRunsAndALog) {
    const ScratchDir scratch;
    const auto file = scratch.path() / "merged.db";
    {
        auto merged = ResultStore::create(file);
        mergeDatabase(merged, benchDatabase(scratch));
        importLog(merged, testData("maze_se2_example.log"));
    }
    const Study study = Study::open(file);
    ASSERT_EQ(study.experiments().size(), 2u);
    EXPECT_EQ(study.planners().size(), 2u);  // the log's configurations share the names
    EXPECT_EQ(study.planners()[0].configs.size(), 2u);
    const auto groups = study.runGroups({"time"});
    ASSERT_EQ(groups.size(), 4u);
    // The log's runs have no termination: their endings come from status.
    const RunGroup& logged = groups[2];
    EXPECT_EQ(study.experiments()[logged.experiment].name, "maze_se2");
    EXPECT_EQ(countOf(logged.endings, "completed"), 2u);
    EXPECT_EQ(study.abnormalRuns(10).total, 1u);
    EXPECT_EQ(std::to_string(study.runGroups({}).size()),
              queryValue(file,
                         "SELECT COUNT(*) FROM (SELECT DISTINCT experimentid, plannerid "
                         "FROM runs)"));
}

TEST(StudyReader, ACrashedRunOfALogIsAnAbnormalEnding) {
    const ScratchDir scratch;
    const auto file = scratch.path() / "crash.db";
    {
        auto store = ResultStore::create(file);
        importLog(store, testData("maze_se2_example.log"));
    }
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(
        sqlite3_exec(db, "UPDATE runs SET status = 7 WHERE id = 2", nullptr, nullptr, nullptr),
        SQLITE_OK);
    sqlite3_close(db);
    const Study study = Study::open(file);
    const auto abnormal = study.abnormalRuns(10);
    ASSERT_EQ(abnormal.total, 1u);
    EXPECT_EQ(abnormal.first[0].runId, 2);
    EXPECT_EQ(abnormal.first[0].ending, "crash");
    EXPECT_EQ(abnormal.first[0].status, "Crash");
    EXPECT_EQ(countOf(study.runGroups({}).at(0).endings, "crash"), 1u);
}

void expectStudyError(const std::filesystem::path& file, const std::string& message) {
    try {
        Study::open(file);
        ADD_FAILURE() << "no error for " << file;
    } catch (const StudyError& e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ": " + message);
    }
}

TEST(StudyReader, ADatabaseItCannotReadIsAnErrorNamingTheFile) {
    const ScratchDir scratch;
    expectStudyError(scratch.path() / "absent.db", "no such file");
    expectStudyError(scratch.write("text.db", std::string(4096, 'x')), "not an SQLite database");
    const auto other = scratch.path() / "other.db";
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE experiments (id INTEGER)", nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
    expectStudyError(other,
                     "not a database of OMPL's benchmark schema: it has no plannerConfigs table");
    const ScratchDir scratch2;
    const auto file = benchDatabase(scratch2);
    try {
        Study::open(file).runGroups({"no_such_column"});
        ADD_FAILURE();
    } catch (const StudyError& e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ": runs has no column \"no_such_column\"");
    }
}

}  // namespace
}  // namespace bench_mpi
