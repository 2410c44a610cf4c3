// The log writer: its ways to go fast keep the log's meaning (samples in the order they were
// stored, reals that SQLite reads back exactly, however many there are), property names as the
// store's columns spell them, and a log of an experiment without runs.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <sstream>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "store_test_tools.hpp"

namespace bench_mpi {
namespace {

using test::makeRun;

// A new store with one experiment and one planner configuration to add runs to.
class LogWriter : public ::testing::Test {
  protected:
    LogWriter() {
        ExperimentRow row;
        row.name = "e";
        row.version = "OMPL 1.5.2";
        experiment = store.addExperiment(row);
        planner = store.plannerConfigId({"geometric_RRTstar", {}});
    }
    std::string log() {
        std::ostringstream text;
        writeLog(store, experiment, text);
        return text.str();
    }

    test::ScratchDir scratch;
    ResultStore store = ResultStore::create(scratch.path() / "results.db");
    std::int64_t experiment = 0, planner = 0;
};

TEST_F(LogWriter, WritesProgressSamplesInTheOrderTheyWereStored) {
    const std::vector<std::string> names = {"best cost REAL", "time REAL"};
    store.addRun(experiment, planner,
                 makeRun({{"time REAL", "1"}}, names, {{"5", "0.1"}, {"4", "0.2"}}));
    // Not in time order: the log keeps the order of the database's rows.
    store.addRun(experiment, planner,
                 makeRun({{"time REAL", "1"}}, names, {{"3", "0.3"}, {"2", "0.1"}, {"1", "0.2"}}));
    const std::string text = log();
    EXPECT_NE(text.find("2 runs\n5,0.1,;4,0.2,;\n3,0.3,;2,0.1,;1,0.2,;\n.\n"), std::string::npos)
        << text;
}

// The reader makes a column of each property name as the script does, so a name is written
// as the store's column has it: one line for columns that differ in case only, spelled as the
// first, and names that are SQL keywords as they are.
TEST_F(LogWriter, WritesEachColumnsPropertyNameOnceAsTheColumnSpellsIt) {
    store.addRun(experiment, planner, makeRun({{"Path Length REAL", "1"}, {"order INTEGER", "3"}}));
    store.addRun(experiment, planner, makeRun({{"path length REAL", "2"}, {"select REAL", "1.5"}}));
    const std::string text = log();
    EXPECT_NE(text.find("\n3 properties for each run\nPath Length REAL\norder INTEGER\n"
                        "select REAL\n2 runs\n"),
              std::string::npos)
        << text;
}

TEST_F(LogWriter, WritesAValidLogForAnExperimentWithoutRuns) {
    EXPECT_NE(log().find("\n0 planners\n"), std::string::npos) << log();
    std::ostringstream other;
    EXPECT_THROW(writeLog(store, experiment + 1, other), StoreError);
}

// How SQLite reads a text into a REAL column.
class RealReader {
  public:
    RealReader() {
        sqlite3_open(":memory:", &db_);
        sqlite3_prepare_v2(db_, "SELECT CAST(? AS REAL)", -1, &cast_, nullptr);
    }
    ~RealReader() {
        sqlite3_finalize(cast_);
        sqlite3_close(db_);
    }
    double operator()(const std::string& text) {
        sqlite3_reset(cast_);
        sqlite3_bind_text(cast_, 1, text.c_str(), -1, SQLITE_TRANSIENT);
        sqlite3_step(cast_);
        return sqlite3_column_double(cast_, 0);
    }

  private:
    sqlite3* db_ = nullptr;
    sqlite3_stmt* cast_ = nullptr;
};

TEST_F(LogWriter, EveryRealReadsBackAsStored) {
    RealReader readBack;
    std::mt19937_64 random(7);
    std::uniform_int_distribution<std::uint64_t> bits;
    std::vector<double> values;
    for (int run = 0; run < 300; ++run) {  // 3000 reals: many batches of SQLite's read-back
        PropertyMap properties;
        for (int p = 0; p < 10; ++p) {
            double value = 0;
            do {
                const std::uint64_t word = bits(random);
                std::memcpy(&value, &word, sizeof value);
                // Below 1e-280 SQLite reads even 17 digits back inexactly (log_writer.cpp).
            } while (!(std::fabs(value) >= 1e-280 && std::fabs(value) <= 1e300));
            char text[32];
            std::snprintf(text, sizeof text, "%.17g", value);
            properties["p" + std::to_string(p) + " REAL"] = text;
            values.push_back(readBack(text));  // what the database holds
        }
        store.addRun(experiment, planner, makeRun(properties));
    }
    std::istringstream text(log());
    std::string line;
    while (std::getline(text, line) && line != "300 runs") {
    }
    std::size_t checked = 0;
    for (int run = 0; run < 300 && std::getline(text, line); ++run) {
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ';');) {
            if (field.find_first_not_of(' ') == std::string::npos) continue;
            const std::string text = field.substr(field.find_first_not_of(' '));
            ASSERT_EQ(readBack(text), values.at(checked)) << text;
            ++checked;
        }
    }
    EXPECT_EQ(checked, values.size());
}

}  // namespace
}  // namespace bench_mpi
