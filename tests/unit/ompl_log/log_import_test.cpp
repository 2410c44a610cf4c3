// ResultStore::importLog: a log from anywhere gives the rows ompl_benchmark_statistics 1.5.2
// makes of it (compared table by table, row by row, ids included), and a malformed log gives
// its file and line and leaves the database as it was.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "store_test_tools.hpp"

namespace bench_mpi {
namespace {

using test::queryRows;
using test::queryValue;
using test::ScratchDir;
using test::testData;
using Rows = std::vector<std::vector<std::string>>;
using Paths = std::vector<std::filesystem::path>;

// Imports the logs into a new store, one importLog each; returns the database.
std::filesystem::path importInto(const std::string& name, const Paths& logs,
                                 const ScratchDir& scratch) {
    const auto database = scratch.path() / name;
    auto store = ResultStore::create(database);
    for (const auto& log : logs) importLog(store, log);
    return database;
}

// Our import of the logs against the script's, table by table (`options`: e.g. --moveit).
void expectImportedAsTheScriptImports(const Paths& logs, const std::string& options = "") {
    ScratchDir scratch;
    const auto ours = importInto("ours.db", logs, scratch);
    const auto theirs = test::scriptDatabase("theirs.db", logs, scratch, options);
    EXPECT_EQ(test::differencesFrom(ours, theirs), std::vector<std::string>{});
}

// Logs written by OMPL's own Benchmark class (tests/integration/ompl_benchmark_log.cpp), made
// once for all tests: one plain, one with experiment properties.
class OmplBenchmarkLogs : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        folder_ = std::make_unique<ScratchDir>();
        for (const auto& [name, option] :
             {std::make_pair("plain.log", ""),
              std::make_pair("with_properties.log", " --experiment-properties")}) {
            const auto log = folder_->path() / name;
            const auto result = test::runCommand(
                "'" BENCH_MPI_OMPL_BENCHMARK_LOG "' '" + log.string() + "'" + option, *folder_);
            if (result.exitStatus != 0)
                throw std::runtime_error("ompl_benchmark_log failed: " + result.output);
            logs_.push_back(log);
        }
    }
    static void TearDownTestSuite() {
        logs_.clear();
        folder_.reset();
    }
    static const std::filesystem::path& plainLog() { return logs_[0]; }
    static const std::filesystem::path& logWithProperties() { return logs_[1]; }

  private:
    static std::unique_ptr<ScratchDir> folder_;
    static Paths logs_;
};
std::unique_ptr<ScratchDir> OmplBenchmarkLogs::folder_;
Paths OmplBenchmarkLogs::logs_;

TEST(LogImport, TheExampleLogGivesTheScriptsRows) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    expectImportedAsTheScriptImports({testData("maze_se2_example.log")});
}

TEST(LogImport, SaysWhatItImported) {
    ScratchDir scratch;
    auto store = ResultStore::create(scratch.path() / "ours.db");
    const auto imported = importLog(store, testData("maze_se2_example.log"));
    EXPECT_EQ(imported.experimentName, "maze_se2");
    EXPECT_EQ(imported.runs, 4u);
    EXPECT_EQ(queryValue(store.file(), "SELECT id FROM experiments"),
              std::to_string(imported.experimentId));
}

TEST_F(OmplBenchmarkLogs, EachGivesTheScriptsRows) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    for (const auto& log : {plainLog(), logWithProperties()}) {
        SCOPED_TRACE(log);
        expectImportedAsTheScriptImports({log});
        // The comparison the project uses for its own logs agrees.
        ScratchDir scratch;
        const auto ours = importInto("ours.db", {log}, scratch);
        const auto check = test::runRoundTripCheck(ours, {log}, scratch);
        EXPECT_EQ(check.exitStatus, 0) << check.output;
    }
}

TEST_F(OmplBenchmarkLogs, ExperimentPropertiesBecomeColumnsNamedAsTheScriptNamesThem) {
    ScratchDir scratch;
    const auto ours = importInto("ours.db", {logWithProperties()}, scratch);
    EXPECT_EQ(
        queryRows(ours, "SELECT name, type FROM pragma_table_info('experiments') WHERE cid >= 12"),
        (Rows{{"numobstacles", "INTEGER"}, {"obstacle_radius", "REAL"}, {"world", "STRING"}}));
    EXPECT_EQ(queryRows(ours,
                        "SELECT typeof(numobstacles), numobstacles, obstacle_radius, world "
                        "FROM experiments"),
              (Rows{{"integer", "1", "0.3", "disc"}}));
    // Progress properties were sampled, and run j of a planner has progress line j.
    EXPECT_EQ(queryValue(ours,
                         "SELECT COUNT(DISTINCT runid) FROM progress JOIN runs ON runs.id = runid "
                         "JOIN plannerConfigs p ON p.id = plannerid WHERE p.name = "
                         "'geometric_RRTstar'"),
              "3");
}

TEST_F(OmplBenchmarkLogs, TwoLogsInOneDatabaseShareTheirPlannerConfigs) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    expectImportedAsTheScriptImports({plainLog(), logWithProperties()});
    ScratchDir scratch;
    const auto ours = importInto("ours.db", {plainLog(), logWithProperties()}, scratch);
    EXPECT_EQ(queryValue(ours, "SELECT COUNT(*) FROM plannerConfigs"), "3");
    EXPECT_EQ(queryValue(ours, "SELECT COUNT(DISTINCT experimentid) FROM runs"), "2");
}

TEST_F(OmplBenchmarkLogs, AnImportedExperimentIsWrittenBackAsTheSameRows) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    ScratchDir scratch;
    const auto ours = scratch.path() / "ours.db";
    auto store = ResultStore::create(ours);
    const auto imported = importLog(store, logWithProperties());
    const auto written = scratch.path() / "written.log";
    {
        std::ofstream out(written);
        writeLog(store, imported.experimentId, out);
    }
    EXPECT_NE(test::readFile(written).find("\n3 experiment properties\nnumobstacles INTEGER = 1\n"
                                           "obstacle_radius REAL = 0.3\nworld STRING = disc\n"),
              std::string::npos)
        << test::readFile(written);
    const auto check = test::runRoundTripCheck(ours, {written}, scratch);
    EXPECT_EQ(check.exitStatus, 0) << check.output;
    // The experiment-property columns hold the same values in the script's database.
    const auto theirs = test::scriptDatabase("theirs.db", {written}, scratch);
    const std::string properties = "SELECT numobstacles, obstacle_radius, world FROM experiments";
    EXPECT_EQ(test::typedRows(theirs, properties), test::typedRows(ours, properties));
}

TEST(LogImport, MoveItsPreambleIsRecognisedWithoutBeingToldSo) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    // The script needs --moveit, and then builds views on MoveIt's total_time: so do we.
    expectImportedAsTheScriptImports({testData("moveit_benchmark.log")}, "--moveit");
}

TEST(LogImport, TheScriptsQuirksAreKept) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    // No version line, name and host as their last words, a repeated experiment property,
    // words after the block markers, a missing CPU block and run count, float() and int()
    // spellings, values after the last "; ", -inf and -nan kept, a duplicate progress time,
    // a run without samples, an unchecked '.', one config for two blocks, text after the end.
    expectImportedAsTheScriptImports({testData("script_quirks.log")});

    ScratchDir scratch;
    const auto ours = importInto("ours.db", {testData("script_quirks.log")}, scratch);
    EXPECT_EQ(queryRows(ours,
                        "SELECT name, hostname, version, runcount, timelimit, memorylimit, "
                        "cpuinfo, date, numobstacles FROM experiments"),
              (Rows{{"maze", "rack-3", "OMPL 0.0.0", "-1", "1.0", "1000.0", "NULL",
                     "2024-01-31 14:05:09 +0100", "12"}}));
}

TEST(LogImport, LineBreaksAreReadAsPythonReadsThem) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    ScratchDir scratch;
    auto text = test::readFile(testData("script_quirks.log"));
    std::string crlf;
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    expectImportedAsTheScriptImports({scratch.write("crlf.log", crlf)});
}

TEST(LogImport, AnEnumIsAddedOnlyIfTheDatabaseHasNoneOfThatName) {
    BENCH_MPI_REQUIRE_STATISTICS_SCRIPT();
    // The example log's status enum has 9 values, the quirks log's 2: the first one stays.
    expectImportedAsTheScriptImports(
        {testData("maze_se2_example.log"), testData("script_quirks.log")});
    ScratchDir scratch;
    const auto ours = importInto(
        "ours.db", {testData("maze_se2_example.log"), testData("script_quirks.log")}, scratch);
    EXPECT_EQ(queryValue(ours, "SELECT COUNT(*) FROM enums WHERE name = 'status'"), "9");
}

TEST(LogImport, PropertiesNamedLikeSqlKeywordsAreQuoted) {
    ScratchDir scratch;
    const auto ours = importInto("ours.db", {testData("keyword_properties.log")}, scratch);
    EXPECT_EQ(queryRows(ours, "SELECT \"group\", \"order\", time FROM runs"),
              (Rows{{"7", "8", "0.5"}}));
    EXPECT_EQ(queryRows(ours, "SELECT \"select\", time FROM progress"), (Rows{{"9", "0.25"}}));
    EXPECT_EQ(queryValue(ours, "SELECT \"where\" FROM experiments"), "3");
    // The script's unquoted SQL cannot take them: a deliberate difference.
    if (std::filesystem::exists(test::statisticsScript)) {
        EXPECT_THROW(
            test::scriptDatabase("theirs.db", {testData("keyword_properties.log")}, scratch),
            std::runtime_error);
    }
}

TEST(LogImport, AMissingLogIsALogError) {
    ScratchDir scratch;
    auto store = ResultStore::create(scratch.path() / "ours.db");
    const auto log = scratch.path() / "missing.log";
    try {
        importLog(store, log);
        FAIL() << "a missing log was imported";
    } catch (const LogError& error) {
        EXPECT_EQ(std::string(error.what()),
                  log.string() + ": cannot open the log: No such file or directory");
    }
}

// A malformed variant of the example log (tests/data/maze_se2_example.log): its lines (1-based)
// edited.
struct MalformedLog {
    std::string what;
    std::vector<std::pair<std::size_t, std::string>> replacedLines;  // "" removes the line
    std::size_t keptLines;                                           // 0: all
    std::size_t errorLine;
    std::string message;
};

std::string malformedText(const MalformedLog& malformed) {
    std::istringstream in(test::readFile(testData("maze_se2_example.log")));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    for (const auto& [number, text] : malformed.replacedLines) lines[number - 1] = text;
    std::string text;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (malformed.keptLines != 0 && i >= malformed.keptLines) break;
        const bool removed =
            std::any_of(malformed.replacedLines.begin(), malformed.replacedLines.end(),
                        [&](const auto& replaced) {
                            return replaced.first == i + 1 && replaced.second.empty();
                        });
        if (!removed) text += lines[i] + "\n";
    }
    return text;
}

TEST(LogImport, AMalformedLogNamesItsLineAndStoresNothing) {
    const std::vector<MalformedLog> cases = {
        {"truncated",
         {},
         94,
         95,
         "the log ends where it should have '.' ending planner geometric_RRTstar"},
        {"a run value missing",
         {{61,
           "inf; ; ; 18218; 18220; 13.6914; ; ; ; ; ; ; ; ; ; ; ; ; 0; 4; 0.300412; 0.30832; "}},
         0,
         61,
         "run 2 of planner geometric_RRTConnect has 22 values for its 23 properties"},
        {"a run count too high",
         {{59, "3 runs"}},
         0,
         62,
         "run 3 of planner geometric_RRTConnect has 0 values for its 23 properties"},
        {"a count that is not a number",
         {{29, "two planners"}},
         29,
         29,
         "the number of planners 'two' is not an integer"},
        {"a negative count", {{64, "-2 common properties"}}, 0, 64, "a count cannot be negative"},
        {"a line missing",
         {{23, ""}},
         0,
         23,
         "expected '<t> seconds per run', found '1000 MB per run'"},
        {"a block never closed",
         {{17, ""}, {21, ""}},
         0,
         101,
         "no line starting with '|>>>' closes the block opened at line 7"},
        {"an experiment property without ' = '",
         {{4, "num_obstacles INTEGER 10"}},
         0,
         4,
         "an experiment property is 'name TYPE = value'"},
        {"a property without a type",
         {{40, "graphmotions"}},
         0,
         40,
         "needs a name and a type word"},
        {"a new column, then an error",
         {{91, "fresh column REAL"}, {94, "1; inf; 1"}},
         0,
         94,
         "run 2 of planner geometric_RRTstar has 2 values"},
        {"progress for a run that is not there",
         {{99, "3 runs"}, {102, "1,2,0.4,;\n."}},
         0,
         102,
         "progress line 3 of planner geometric_RRTstar has no run"},
        {"a progress sample short of a value",
         {{101, "inf,3663,;"}},
         0,
         101,
         "has 2 values for its 3 progress properties"},
        {"text that is not UTF-8", {{9, "  - dimension: \xff"}}, 0, 9, "not UTF-8"},
    };
    ScratchDir scratch;
    const auto database = scratch.path() / "ours.db";
    auto store = ResultStore::create(database);
    importLog(store, testData("maze_se2_example.log"));
    const auto before = test::databaseDump(database);
    for (const auto& malformed : cases) {
        SCOPED_TRACE(malformed.what);
        const auto log = scratch.write("malformed.log", malformedText(malformed));
        try {
            importLog(store, log);
            ADD_FAILURE() << "imported";
        } catch (const LogError& error) {
            const std::string message = error.what();
            const auto where = log.string() + ":" + std::to_string(malformed.errorLine) + ": ";
            EXPECT_EQ(message.substr(0, where.size()), where) << message;
            EXPECT_NE(message.find(malformed.message), std::string::npos) << message;
        }
        EXPECT_EQ(test::databaseDump(database), before);
    }
    // The store forgot the column the rollback took away: a good log adds it again.
    auto fresh = test::readFile(testData("maze_se2_example.log"));
    fresh.replace(fresh.find("valid segment fraction REAL\n2 runs\n0; 2.35"), 27,
                  "fresh column REAL");
    importLog(store, scratch.write("fresh.log", fresh));
    EXPECT_EQ(queryValue(database, "SELECT COUNT(fresh_column) FROM runs"), "2");
}

// Past the first few thousand runs, the inserts run behind the reading on a thread of their own:
// a bad line there still stores nothing, and the error still names it.
TEST(LogImport, ABadLineAfterThousandsOfRunsStoresNothingEither) {
    std::istringstream example(test::readFile(testData("maze_se2_example.log")));
    std::vector<std::string> lines;
    for (std::string line; std::getline(example, line);) lines.push_back(line);
    ASSERT_EQ(lines[58], "2 runs");  // of geometric_RRTConnect, its runs on lines 60 and 61
    std::string text;
    for (std::size_t i = 0; i < 58; ++i) text += lines[i] + "\n";
    text += "6000 runs\n";
    for (int run = 1; run <= 6000; ++run) text += (run == 5000 ? "0; " : lines[59]) + "\n";
    for (std::size_t i = 61; i < lines.size(); ++i) text += lines[i] + "\n";

    ScratchDir scratch;
    const auto database = scratch.path() / "ours.db";
    auto store = ResultStore::create(database);
    importLog(store, testData("maze_se2_example.log"));
    const auto before = test::databaseDump(database);
    const auto log = scratch.write("long.log", text);
    try {
        importLog(store, log);
        ADD_FAILURE() << "imported";
    } catch (const LogError& error) {
        EXPECT_EQ(std::string(error.what()),
                  log.string() +
                      ":5059: run 5000 of planner geometric_RRTConnect has 1 values for its 23 "
                      "properties (each value ends with '; ')");
    }
    EXPECT_EQ(test::databaseDump(database), before);
    // Without the bad line, all 6000 are there (next to the 2 + 2 runs of each other import).
    text.replace(text.find("\n0; \n") + 1, 3, lines[59]);
    importLog(store, scratch.write("good.log", text));
    EXPECT_EQ(queryValue(database, "SELECT COUNT(*) FROM runs"), std::to_string(4 + 6000 + 2));
}

}  // namespace
}  // namespace bench_mpi
