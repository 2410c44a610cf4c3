#pragma once
// OMPL's benchmark log, both ways: an experiment of a store written as the log OMPL 1.5.2's
// Benchmark writes, and any OMPL-format log read into a store as ompl_benchmark_statistics
// 1.5.2 reads it. Writer and reader share one description of the log's lines
// (src/ompl_log/log_grammar.hpp), and the values read go through the store's own rules, so a
// log written from a store reads back as the same rows.

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include "bench_mpi/results.hpp"

namespace bench_mpi {

// A malformed OMPL log: what() is "file:line: what is wrong".
class LogError : public StoreError {
  public:
    using StoreError::StoreError;
};

// Writes the experiment as one OMPL 1.5.2 log: planner blocks in plannerConfigs order, runs
// in task order, the real OMPL version on the first line.
void writeLog(const ResultStore& store, std::int64_t experimentId, std::ostream& out);

// What importLog added.
struct ImportedLog {
    std::int64_t experimentId = 0;
    std::string experimentName;
    std::uint64_t runs = 0;
};

// Adds one OMPL-format log (OMPL's Benchmark, OMPL.app, MoveIt's variant of the preamble) in
// one transaction: the rows ompl_benchmark_statistics 1.5.2 would make of it, experiment
// properties included, then rebuilds the views. A malformed log throws LogError naming the
// file and line, and nothing of it is stored. Memory does not grow with the log's size.
// MoveIt's preamble ("Goal name" where OMPL's setup block is) is recognised by itself, without
// the script's --moveit.
ImportedLog importLog(ResultStore& store, const std::filesystem::path& log);

}  // namespace bench_mpi
