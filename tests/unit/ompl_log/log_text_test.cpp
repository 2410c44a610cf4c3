// The exact text of a log written from a small store.

#include <gtest/gtest.h>

#include <sstream>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/results.hpp"
#include "store_test_tools.hpp"

namespace bench_mpi {
namespace {

using test::makeRun;

TEST(LogText, WritesTheOmplLogTextExactly) {
    test::ScratchDir scratch;
    auto store = ResultStore::create(scratch.path() / "results.db");
    ExperimentRow row = test::mazeExperimentRow("node1");
    row.totalTime = 1.5;  // times that are not whole seconds
    row.timeLimit = 0.3;
    row.cpuInfo = "Architecture: x86_64";  // the log adds the missing final newline
    const auto experiment = store.addExperiment(row);
    const auto connect = store.plannerConfigId({"geometric_RRTConnect", {{"range", "0.5"}}});
    const auto star =
        store.plannerConfigId({"geometric_RRTstar", {{"range", "0.25"}, {"goal_bias", "0.05"}}});
    const std::vector<std::string> progressNames = {"best cost REAL", "iterations INTEGER",
                                                    "time REAL"};
    // Stored out of task order: the log lists runs by task id.
    store.addRun(experiment, star,
                 makeRun({{"task id INTEGER", "2"},
                          {"time REAL", "0.25"},
                          {"solved BOOLEAN", "1"},
                          {"best cost REAL", "3.5"}},
                         progressNames, {{"inf", "10", "0.1"}, {"3.5", "20", "0.2"}}));
    store.addRun(experiment, star,
                 makeRun({{"task id INTEGER", "1"}, {"time REAL", "0.3"}, {"solved BOOLEAN", "0"}},
                         progressNames, {}));
    store.addRun(experiment, connect,
                 makeRun({{"task id INTEGER", "0"}, {"time REAL", "0.01"}, {"status ENUM", "6"}}));

    std::ostringstream log;
    writeLog(store, experiment, log);
    EXPECT_EQ(log.str(), R"(OMPL version 1.5.2
Experiment maze
0 experiment properties
Running on node1
Starting at 2024-01-31 14:05:09
<<<|
setup
|>>>
<<<|
Architecture: x86_64
|>>>
11 is the random seed
0.3 seconds per run
1000 MB per run
3 runs per planner
1.5 seconds spent to collect the data
2 enum type
status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|Exact solution|Crash|Unknown status
termination|completed|hard timeout|memory limit|signal|exception|exit without result|measurement timeout|malformed result|sandbox failure
2 planners
geometric_RRTConnect
1 common properties
range = 0.5
3 properties for each run
status ENUM
task id INTEGER
time REAL
1 runs
6; 0; 0.01; 
.
geometric_RRTstar
2 common properties
goal_bias = 0.05
range = 0.25
4 properties for each run
best cost REAL
solved BOOLEAN
task id INTEGER
time REAL
2 runs
; 0; 1; 0.3; 
3.5; 1; 2; 0.25; 
3 progress properties for each run
best cost REAL
iterations INTEGER
time REAL
2 runs

,10,0.1,;3.5,20,0.2,;
.
)");
}

}  // namespace
}  // namespace bench_mpi
