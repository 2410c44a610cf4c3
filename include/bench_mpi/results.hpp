#pragma once
// The result database and the OMPL log written from it. The database has exactly the tables
// and views ompl_benchmark_statistics 1.5.2 creates (spec section 2); bench_mpi's additions
// only add (tables prefixed bench_, extra run properties). Every run is committed the moment
// it is stored. SQL identifiers are always quoted: property names come from planners.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_mpi/records.hpp"

struct sqlite3;

namespace bench_mpi {

// A database that cannot be created, opened or written.
class StoreError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The fixed columns of one experiments row (spec section 2.2), in table order.
struct ExperimentRow {
    std::string name;
    double totalTime = 0;    // seconds
    double timeLimit = 0;    // seconds per run
    double memoryLimit = 0;  // MB per run
    int runCount = 0;
    std::string version;  // "OMPL 1.5.2"
    std::string hostname;
    std::string cpuInfo;
    std::string date;  // "YYYY-MM-DD HH:MM:SS", local time
    std::string seed;
    std::string setup;  // ends with '\n'
};

class ResultStore {
  public:
    // Creates a new database with OMPL's schema. Throws StoreError if `file` already exists
    // (a database is never silently overwritten) or cannot be created.
    static ResultStore create(const std::filesystem::path& file);

    ResultStore(ResultStore&&) noexcept;
    ResultStore& operator=(ResultStore&&) noexcept;
    ~ResultStore();

    std::int64_t addExperiment(const ExperimentRow& row);
    void updateExperiment(std::int64_t experimentId, const ExperimentRow& row);

    // The plannerConfigs id of this configuration: an existing row with the same name and
    // settings is reused, as ompl_benchmark_statistics does.
    std::int64_t plannerConfigId(const PlannerRecord& planner);

    // Stores one run and its progress samples in one transaction, committed before return.
    // Returns the runs.id.
    std::int64_t addRun(std::int64_t experimentId, std::int64_t plannerId, const RunRecord& run);

    // The bench_nodes id of this machine: a row with the same hostname, cpuinfo and
    // scheduler job id is reused.
    std::int64_t nodeId(const NodeRecord& node);
    // A worker rank and its process, on a node (bench_workers).
    void addWorker(int rank, std::int64_t nodeId, long pid);

    // Rebuilds the two views of ompl_benchmark_statistics.
    void rebuildViews();

    // Writes the experiment as one OMPL 1.5.2 log: planner blocks in plannerConfigs order,
    // runs in task order, the real OMPL version on the first line.
    void writeLog(std::int64_t experimentId, std::ostream& out) const;

    // Job-level facts (job file hash, seed, versions) in the bench_job table.
    void setJobValue(const std::string& key, const std::string& value);
    std::optional<std::string> jobValue(const std::string& key) const;

    const std::filesystem::path& file() const { return file_; }

  private:
    ResultStore(std::filesystem::path file, sqlite3* db);
    std::filesystem::path file_;
    sqlite3* db_ = nullptr;
    struct Cache;  // known columns and prepared statements (result_store.cpp)
    std::unique_ptr<Cache> cache_;
};

}  // namespace bench_mpi
