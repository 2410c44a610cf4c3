#pragma once
// What the store tests share: an experiments row, a database file of each test's own, and a new
// store there.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bench_mpi/results.hpp"
#include "store_test_tools.hpp"

namespace bench_mpi::test {

// An experiments row of `name` on node1: 3 runs per planner, 1 s and 1000 MB per run.
inline ExperimentRow experimentRow(const std::string& name) {
    ExperimentRow row;
    row.name = name;
    row.totalTime = 2.5;
    row.timeLimit = 1;
    row.memoryLimit = 1000;
    row.runCount = 3;
    row.version = "OMPL 1.5.2";
    row.hostname = "node1";
    row.cpuInfo = "cpu\n";
    row.date = "2024-01-31 14:05:09";
    row.seed = "42";
    row.setup = "setup\n";
    return row;
}

// A test's database file, in a scratch folder of its own.
class StoreFile : public ::testing::Test {
  protected:
    ScratchDir scratch;
    const std::filesystem::path file = scratch.path() / "results.db";
};

// A new store there.
class NewStore : public StoreFile {
  protected:
    ResultStore store = ResultStore::create(file);
};

// Its suite has tests in store_test.cpp and store_open_test.cpp.
class ResultStoreExperiments : public NewStore {};

}  // namespace bench_mpi::test
