#pragma once
// The writes that every way of adding results shares (a run from a worker, a log, another
// database), and what the store's connection remembers between them so that a run costs only
// its inserts: the tables' columns, the property names already recorded, prepared statements.
// Every method works inside the caller's transaction; after a rollback the caller calls
// forget(), since the database is the truth.

#include <sqlite3.h>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "bench_mpi/records.hpp"
#include "bench_mpi/results.hpp"
#include "bench_mpi/sqlite.hpp"
#include "schema.hpp"

namespace bench_mpi::results {

class StoreTables {
  public:
    explicit StoreTables(sqlite3* db) : db_(db) {}

    sqlite3* db() const { return db_; }

    // A statement prepared once per SQL text and kept for the store's life, restarted and unbound.
    sqlite::Statement& statement(const std::string& sql);

    // The column of `table` that `column` names, as the table spells it (SQLite compares names
    // without regard to ASCII case), or nullptr.
    const std::string* findColumn(const std::string& table, const std::string& column);
    // The same, adding the column with declared type `type` if the table lacks it. Throws
    // StoreError for a type that is not empty or a column type (property_column.hpp).
    const std::string& findOrAddColumn(const std::string& table, const std::string& column,
                                       const std::string& type);

    // The plannerConfigs id of this name and settings text, inserting the row if there is none:
    // a row with both equal is reused, as ompl_benchmark_statistics does (settings NULL only in
    // databases others made).
    std::int64_t findOrAddPlannerConfig(const std::string& name,
                                        const std::optional<std::string>& settings);

    // Adds the rows of an enum (values 0, 1, ... in order) unless the database has an enum of
    // that name already, as ompl_benchmark_statistics adds a log's enum lines.
    void addEnum(const std::string& name, const std::vector<std::string>& descriptions);
    bool hasEnum(const std::string& name);

    // Inserts an experiments row as it is (the caller made its fields stored values: the live
    // store by storedExperiment, the log reader by reading them as the script reads them),
    // adding its properties' columns the table lacks first, in sorted order, as
    // ompl_benchmark_statistics adds them. Returns its id. Throws RecordError for a property
    // that names id or a fixed column, or two that name one column.
    std::int64_t insertExperiment(const ExperimentRow& row);

    // The bench_nodes id of this machine, inserting the row if there is none: a row with the
    // same hostname, cpuinfo and scheduler job id is reused.
    std::int64_t findOrAddNode(const NodeRecord& node);

    // Records in bench_planner_properties that a planner configuration used this run or
    // progress property (`kind` "run" or "progress") in an experiment.
    void recordPlannerProperty(std::int64_t experimentId, std::int64_t plannerId,
                               const std::string& kind, const std::string& name);

    // The declared type of a column findOrAddColumn() or findColumn() found.
    const std::string& declaredType(const std::string& table, const std::string& column);

    void forget();

  private:
    std::map<std::string, sqlite::TableColumn>& columns(const std::string& table);

    sqlite3* db_;
    std::unordered_map<std::string, sqlite::Statement> statements_;
    // By table, then by columnKey: the column as the table spells it, and its declared type.
    // Loaded when first used.
    std::map<std::string, std::map<std::string, sqlite::TableColumn>> columnsByTable_;
    std::set<std::tuple<std::int64_t, std::int64_t, std::string, std::string>> recordedNames_;
};

// One large addition (a log, another database): `add()` in one transaction with the rollback
// journal (sqlite::RollbackJournal), the views rebuilt before it commits. Returns what add()
// returns. After a failure the cache is forgotten: the rollback undid columns it holds.
template <class Add>
auto addInBulk(StoreTables& tables, Add add) {
    const sqlite::RollbackJournal journal(tables.db());
    try {
        sqlite::Transaction transaction(tables.db());
        auto added = add();
        rebuildOmplViews(tables.db());
        transaction.commit();
        return added;
    } catch (...) {
        tables.forget();
        throw;
    }
}

// The fixed fields of an experiments row (all but id), bound as parameters 1 to 11 in table
// order (experimentValueColumns).
void bindExperimentFields(sqlite::Statement& statement, const ExperimentRow& row);

// "<verb> INTO table (c1, c2) VALUES (?, ?)" with every identifier quoted.
std::string insertSql(const std::string& verb, const std::string& table,
                      const std::vector<std::string>& columns);

}  // namespace bench_mpi::results
