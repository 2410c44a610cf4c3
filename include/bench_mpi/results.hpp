#pragma once
// The live result database: the store a job writes as its runs arrive, and reads back when it
// resumes. The database has exactly the tables and views ompl_benchmark_statistics 1.5.2
// creates (spec section 2); bench_mpi's additions only add (tables prefixed bench_, extra run
// properties). Every run is committed the moment it is stored. SQL identifiers are always
// quoted: property names come from planners. OMPL logs written from a store and read into one
// are ompl_log.hpp; another database added to one is merge.hpp.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_mpi/records.hpp"
#include "bench_mpi/sqlite.hpp"  // StoreError, Database

struct sqlite3;

namespace bench_mpi {

namespace results {
class DiskReserve;
class StoreAccess;
class StoreTables;
class WriterLock;
}  // namespace results

// A record the store refuses for what it holds (a property name without a type word, a progress
// sample of the wrong size): the sender's fault, not the database's; nothing of it is stored.
class RecordError : public StoreError {
  public:
    using StoreError::StoreError;
};

// An experiment property (OMPL's word; a job's experiment parameter, docs/output.md): a column
// of experiments after the fixed ones, added by the first experiment that has it, whose type
// it keeps.
struct ExperimentProperty {
    std::string name;  // the column
    std::string type;  // its declared type, one plain word ("INTEGER", "REAL", "STRING", ...)
    // Text, which the column's affinity converts (as the script binds a log's value); nullopt
    // is NULL.
    std::optional<std::string> value;
};

// One experiments row (spec section 2.2): its fixed columns in table order, then its
// properties.
struct ExperimentRow {
    std::string name;
    double totalTime = 0;    // seconds
    double timeLimit = 0;    // seconds per run
    double memoryLimit = 0;  // MB per run
    std::int64_t runCount = 0;
    std::string version;  // "OMPL 1.5.2"
    std::string hostname;
    std::optional<std::string> cpuInfo;  // NULL only where a log has no CPU block
    std::string date;                    // "YYYY-MM-DD HH:MM:SS", local time
    std::string seed;
    std::string setup;  // ends with '\n'
    // Sorted by name or not; addExperiment adds their columns in sorted order, as the script.
    std::vector<ExperimentProperty> properties;
};

// A machine that ran runs of an experiment (bench_nodes).
struct ExperimentNode {
    std::int64_t id = 0;
    std::string hostname;
    std::string cpuInfo;
};

// An experiments row as stored, for a job that resumes: its properties are the columns after
// the fixed ones where it holds a value, each value as SQLite's text of it.
struct StoredExperiment {
    std::int64_t id = 0;
    ExperimentRow row;
};

class ResultStore {
  public:
    // Creates a new database with OMPL's schema and the rows `firstRows` adds to it, which
    // appear at once: the database is made under a hidden name in its folder (".<name>.creating")
    // and renamed to `file` when they are committed, so a process killed while creating it
    // leaves no database; the next create() removes what it left. Throws StoreError if `file`
    // already exists (a database is never silently overwritten) or cannot be created. The store
    // holds the database's writer lock (see open), from before the hidden file is made, for as
    // long as it lives.
    static ResultStore create(const std::filesystem::path& file,
                              const std::function<void(ResultStore&)>& firstRows = {});

    // Opens an existing database to add to it (resuming a job, importing logs, merging).
    // Takes the writer lock: a second bench_mpi writing the same database is refused with a
    // StoreError naming the process that holds it. Throws StoreError if the file is missing, has
    // no tables at all (an empty file: remove it) or is not a database of OMPL's schema.
    static ResultStore open(const std::filesystem::path& file);

    // The experiments rows, in id order.
    std::vector<StoredExperiment> experiments() const;
    // The task ids of every stored run (runs.task_id), for a job that resumes: each passed to
    // `visit` as it is read, or all of them at once.
    void forEachStoredTaskId(const std::function<void(std::uint64_t)>& visit) const;
    std::vector<std::uint64_t> storedTaskIds() const;
    // The machines that ran the experiment's runs, over every session that added to it, in
    // the order of their lowest worker rank.
    std::vector<ExperimentNode> nodesOfExperiment(std::int64_t experimentId) const;

    ResultStore(ResultStore&&) noexcept;
    ResultStore& operator=(ResultStore&&) noexcept;
    ~ResultStore();

    // Adds an experiments row, each field as the log's reader will read it back, the columns
    // of its properties where the table lacks them. Throws RecordError for a property that
    // names id or a fixed column, or two that name one column (SQLite's names ignore case).
    std::int64_t addExperiment(const ExperimentRow& row);
    // Changes the fixed columns; the experiment's properties stay as addExperiment stored them.
    void updateExperiment(std::int64_t experimentId, const ExperimentRow& row);
    // The names of the properties in which the experiment differs from `properties` stored by
    // addExperiment: a value stored otherwise (compared as SQLite compares a column with a
    // text, so "0.50" is the REAL 0.5), one it lacks, or one it holds that `properties` lacks.
    std::vector<std::string> propertiesDifferingFrom(
        std::int64_t experimentId, const std::vector<ExperimentProperty>& properties) const;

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

    // Job-level facts (job file hash, seed, versions) in the bench_job table.
    void setJobValue(const std::string& key, const std::string& value);
    std::optional<std::string> jobValue(const std::string& key) const;
    void eraseJobValue(const std::string& key);

    // Gives back the disk space the store holds in reserve while it is open (256 KB in its
    // folder, in a file no one sees), so that a last few small writes (marking the job stopped)
    // succeed on a disk that is full.
    void releaseDiskReserve();

    const std::filesystem::path& file() const { return file_; }

  private:
    // The log's writer and reader (ompl_log.hpp) and the merge (merge.hpp) add rows through the
    // store's own tables, in its transactions (src/results/store_access.hpp).
    friend class results::StoreAccess;

    ResultStore(std::filesystem::path file, sqlite::Database database,
                std::unique_ptr<results::WriterLock> lock);
    sqlite3* db() const { return database_.handle(); }

    std::filesystem::path file_;
    // Destroyed in reverse order: the statements before the connection, the lock last (the
    // next writer may start once the connection is closed).
    std::unique_ptr<results::WriterLock> lock_;
    std::unique_ptr<results::DiskReserve> reserve_;
    sqlite::Database database_;
    std::unique_ptr<results::StoreTables> tables_;  // columns and statements (store_tables.hpp)
};

}  // namespace bench_mpi
