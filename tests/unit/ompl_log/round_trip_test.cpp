// A store's logs, read by OMPL's own ompl_benchmark_statistics, give back the store's database
// value for value (checked by ompl_roundtrip_check).

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "store_test_tools.hpp"

namespace bench_mpi {
namespace {

using test::makeRun;

ExperimentRow experimentRow(const std::string& name, const std::string& setup) {
    ExperimentRow row;
    row.name = name;
    row.timeLimit = 0.3;
    row.memoryLimit = 4096;
    row.runCount = 2;
    row.version = "OMPL 1.5.2";
    row.hostname = "node017";
    row.cpuInfo = "Architecture:  x86_64\nModel name:    AMD EPYC";
    row.date = "2024-01-31 14:05:09";
    row.seed = "11020422980286146";
    row.setup = setup;
    return row;
}

PropertyMap solvedRun(const std::string& time, const std::string& length) {
    return {{"approx goal distance REAL", "inf"},
            {"approximate solution BOOLEAN", "0"},
            {"graph states INTEGER", "23"},
            {"memory REAL", "9.75391"},
            {"simplification time REAL", "8.7646e-05"},
            {"solution length REAL", length},
            {"solved BOOLEAN", "1"},
            {"status ENUM", "6"},
            {"time REAL", time},
            {"valid segment fraction REAL", "0.512195"}};
}

// Two experiments, three planner configurations (one used by two instances and by both
// experiments), runs that lack properties, nan/inf/-inf, values the log must not split,
// reals that SQLite reads back only from 17 digits, and progress with a repeated time.
struct Study {
    std::vector<std::int64_t> experiments;
};

Study storeStudy(ResultStore& store) {
    Study study;
    auto first = experimentRow("maze_se2", "Properties of the state space\n  - dimension: 3\n");
    first.totalTime = 0;
    // A job's experiment parameters; the second experiment lacks some and adds one.
    first.properties = {{"goal_theta", "REAL", "1.5708"},
                        {"num_obstacles", "INTEGER", "3"},
                        {"world", "STRING", "alpha-1.0.dae"},
                        {"label", "STRING", "two\nlines "}};
    study.experiments.push_back(store.addExperiment(first));
    first.totalTime = 1.71463;  // known at the end, as the master knows it
    store.updateExperiment(study.experiments[0], first);
    auto secondMaze =
        experimentRow("second maze", "no final newline\n|>>> and a line like a block end");
    secondMaze.properties = {{"goal_theta", "REAL", "0"}, {"passage_width", "REAL", "0.25"}};
    study.experiments.push_back(store.addExperiment(secondMaze));

    const PlannerRecord connect{"geometric_RRTConnect",
                                {{"intermediate_states", "0"}, {"range", "0.879845"}}};
    const auto connectFirstInstance = store.plannerConfigId(connect);
    const auto connectSecondInstance = store.plannerConfigId(connect);
    const auto star = store.plannerConfigId(
        {"geometric_RRTstar", {{"longest_valid_segment_fraction", "0.01"}, {"range", "0.5"}}});
    const auto bitStar = store.plannerConfigId({"geometric_kBITstar", {}});

    const auto maze = study.experiments[0];
    store.addRun(maze, connectFirstInstance, makeRun(solvedRun("0.000390128", "0.1234567891234")));
    auto unsolved = makeRun({{"approx goal distance REAL", "inf"},
                             {"graph states INTEGER", "12345678901234567"},  // beyond 2^53
                             {"memory REAL", "13.6914"},
                             {"solved BOOLEAN", "0"},
                             {"status ENUM", "4"},
                             {"time REAL", "0.300412"},
                             {"valid segment fraction REAL", "nan"},
                             {"solution clearance REAL", "-inf"},
                             {"solution difference REAL", "1e999"},  // a real infinity
                             {"termination STRING", "killed; out of memory\nafter 3 s"}});
    store.addRun(maze, connectSecondInstance, unsolved);

    const std::vector<std::string> progressNames = {"best cost REAL", "iterations INTEGER",
                                                    "time REAL"};
    auto starRun = makeRun(solvedRun("0.334243", "2.35688"), progressNames,
                           {{"2.621879", "1738", "0.100079"},
                            {"2.541188", "2759", "0.20034"},
                            {"2.5", "2800", "0.20034"},  // same time: skipped, like the script
                            {"2.505728", "3720", "0.300471"}});
    starRun.properties["best cost REAL"] = "2.356878";
    starRun.properties["iterations INTEGER"] = "3975";
    // 17 significant digits whose shortest form SQLite 3.40 reads back one ulp off.
    starRun.properties["solution clearance REAL"] = "0.06395635317900179";
    store.addRun(maze, star, starRun);
    store.addRun(
        maze, star,
        makeRun({{"best cost REAL", "inf"},
                 {"solved BOOLEAN", "0"},
                 {"status ENUM", "4"},
                 {"time REAL", "0.3"}},
                progressNames, {{"inf", "3663", "0.100095"}, {"inf", "6057", "0.200407"}}));

    const auto second = study.experiments[1];
    store.addRun(second, connectFirstInstance, makeRun(solvedRun("0.0012", "3.0")));
    store.addRun(second, bitStar,
                 makeRun({{"solved BOOLEAN", "1"}, {"status ENUM", "6"}, {"time REAL", "0.29"}},
                         {"best cost DOUBLE", "current free states INTEGER", "time REAL"},
                         {{"1,5", "100", "0.1"}, {"1.25", "200", "0.2"}}));
    // A planner that finished before its first progress sample.
    store.addRun(second, star,
                 makeRun({{"solved BOOLEAN", "1"}, {"status ENUM", "6"}, {"time REAL", "0.01"}},
                         progressNames, {}));
    store.rebuildViews();
    return study;
}

std::vector<std::filesystem::path> writeLogs(const ResultStore& store, const Study& study,
                                             const test::ScratchDir& scratch) {
    std::vector<std::filesystem::path> logs;
    for (auto experiment : study.experiments) {
        logs.push_back(scratch.path() / ("experiment" + std::to_string(experiment) + ".log"));
        std::ofstream out(logs.back());
        writeLog(store, experiment, out);
    }
    return logs;
}

TEST(LogRoundTrip, TheScriptReadsTheLogsBackIntoTheSameDatabase) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    test::ScratchDir scratch;
    const auto file = scratch.path() / "results.db";
    auto store = ResultStore::create(file);
    const auto logs = writeLogs(store, storeStudy(store), scratch);

    const auto check = test::runRoundTripCheck(file, logs, scratch);
    EXPECT_EQ(check.exitStatus, 0) << check.output;
    EXPECT_NE(
        check.output.find("identical: 2 experiments, 3 planner configs, 7 runs, 7 progress rows"),
        std::string::npos)
        << check.output;
    // The experiments' parameters are the logs' experiment properties, column for column.
    EXPECT_NE(test::readFile(logs[0]).find("\n4 experiment properties\ngoal_theta REAL = 1.5708\n"
                                           "label STRING = two lines\nnum_obstacles INTEGER = 3\n"
                                           "world STRING = alpha-1.0.dae\nRunning on "),
              std::string::npos)
        << test::readFile(logs[0]);
    const auto theirs = test::scriptDatabase("theirs.db", logs, scratch);
    const std::string columns =
        "SELECT cid, name, type FROM pragma_table_info('experiments') WHERE cid >= 12";
    EXPECT_EQ(test::typedRows(theirs, columns), test::typedRows(file, columns));
    const std::string values =
        "SELECT goal_theta, label, num_obstacles, world, passage_width FROM experiments";
    EXPECT_EQ(test::typedRows(theirs, values), test::typedRows(file, values));
}

TEST(LogRoundTrip, TheCheckerReportsAChangedValue) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    test::ScratchDir scratch;
    const auto file = scratch.path() / "results.db";
    auto store = ResultStore::create(file);
    const auto logs = writeLogs(store, storeStudy(store), scratch);

    std::string text;
    {
        std::ifstream in(logs[0]);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const auto at = text.find("0.000390128; ");
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, 11, "0.000390129");
    const auto property = text.find("num_obstacles INTEGER = 3\n");
    ASSERT_NE(property, std::string::npos) << text;
    text.replace(property, 25, "num_obstacles INTEGER = 4");
    std::ofstream(logs[0]) << text;

    const auto check = test::runRoundTripCheck(file, logs, scratch);
    EXPECT_EQ(check.exitStatus, 1) << check.output;
    EXPECT_NE(check.output.find("run only in ours (maze_se2 / geometric_RRTConnect"),
              std::string::npos)
        << check.output;
    EXPECT_NE(check.output.find("time=r:0.000390129"), std::string::npos) << check.output;
    EXPECT_NE(check.output.find("experiment maze_se2 num_obstacles: ours i:3, logs i:4"),
              std::string::npos)
        << check.output;
}

}  // namespace
}  // namespace bench_mpi
