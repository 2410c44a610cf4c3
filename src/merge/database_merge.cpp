// mergeDatabase: every row of another database of OMPL's schema added to a store, with new
// ids. Experiments, runs and progress rows keep every column (the columns this database lacks
// are added with their declared types); run and progress values are stored as a run's are
// (stored_values.hpp); planner configurations are shared by name and settings, and machines
// (bench_nodes) as nodeId() shares them; runs get ids after this database's, shifted by one
// offset, so that progress, console and planner-property rows follow them without a table of
// ids.

#include <map>
#include <memory>

#include <sqlite3.h>

#include "bench_mpi/merge.hpp"
#include "results/property_column.hpp"
#include "results/schema.hpp"
#include "results/store_access.hpp"
#include "results/stored_values.hpp"

namespace bench_mpi {

namespace {

// The columns of a table copied from the other database: their names there and here.
struct CopiedColumns {
    std::vector<std::string> theirs;
    std::vector<std::string> ours;

    std::string theirList() const {
        std::string list;
        for (const auto& column : theirs) list += ", " + sqlite::quotedIdentifier(column);
        return list;
    }
};

class DatabaseMerge {
  public:
    DatabaseMerge(results::StoreTables& tables, sqlite3* source, std::string sourceName)
        : tables_(tables), source_(source), sourceName_(std::move(sourceName)) {}

    MergedDatabase run() {
        // Columns first, all of them, in their table order.
        const auto experimentColumns = copiedColumns("experiments", {"id"});
        const auto runColumns = copiedColumns("runs", {"id", "experimentid", "plannerid"});
        const auto progressColumns = copiedColumns("progress", {"runid"});

        copyEnums();
        copyExperiments(experimentColumns);
        sqlite::Statement configs(source_, "SELECT id, name, settings FROM plannerConfigs");
        while (configs.step())
            planners_[configs.columnInt(0)] = tables_.findOrAddPlannerConfig(
                configs.columnText(1), configs.columnType(2) == SQLITE_NULL
                                           ? std::nullopt
                                           : std::optional<std::string>(configs.columnText(2)));
        copyNodes();
        copyRuns(runColumns);
        copyProgress(progressColumns);
        copyBenchRows();
        return merged_;
    }

  private:
    CopiedColumns copiedColumns(const std::string& table, const std::set<std::string>& keys) {
        CopiedColumns columns;
        for (const auto& column : sqlite::tableColumns(source_, table)) {
            if (keys.count(results::columnKey(column.name))) continue;
            columns.theirs.push_back(column.name);
            columns.ours.push_back(
                tables_.findOrAddColumn(table, column.name, column.declaredType));
        }
        return columns;
    }

    bool sourceHas(const std::string& table) const { return sqlite::hasTable(source_, table); }

    // As the script does with a log's enum lines: an enum's rows are added only if this
    // database has no enum of that name.
    void copyEnums() {
        sqlite::Statement enums(source_,
                                "SELECT name, value, description FROM enums ORDER BY rowid");
        std::map<std::string, bool> known;  // by name: whether this database had it before
        while (enums.step()) {
            const auto name = enums.columnText(0);
            auto found = known.find(name);
            if (found == known.end()) found = known.emplace(name, tables_.hasEnum(name)).first;
            if (found->second) continue;
            tables_.statement("INSERT INTO enums VALUES (?, ?, ?)")
                .bind(1, enums.columnValue(0))
                .bind(2, enums.columnValue(1))
                .bind(3, enums.columnValue(2))
                .run();
        }
    }

    void copyExperiments(const CopiedColumns& columns) {
        sqlite::Statement select(
            source_, "SELECT id" + columns.theirList() + " FROM experiments ORDER BY id");
        auto& insert = tables_.statement(results::insertSql("INSERT", "experiments", columns.ours));
        while (select.step()) {
            insert.restartUnbound();
            for (std::size_t i = 0; i < columns.ours.size(); ++i)
                insert.bind(static_cast<int>(i) + 1, select.columnValue(static_cast<int>(i) + 1));
            insert.run();
            experiments_[select.columnInt(0)] = sqlite3_last_insert_rowid(tables_.db());
            ++merged_.experiments;
        }
    }

    void copyNodes() {
        if (!sourceHas("bench_nodes")) return;
        // Databases of bench_mpi 0.1.0 before the isolation column have none.
        sqlite::Statement hasIsolation(
            source_,
            "SELECT COUNT(*) FROM pragma_table_info('bench_nodes') WHERE name "
            "= 'isolation'");
        const bool isolationKnown = hasIsolation.step() && hasIsolation.columnInt(0) > 0;
        sqlite::Statement nodes(
            source_, std::string("SELECT id, hostname, cpuinfo, cores, memory_bytes, os, "
                                 "ompl_version, bench_mpi_version, scheduler_job_id, ") +
                         (isolationKnown ? "isolation" : "NULL") + " FROM bench_nodes");
        while (nodes.step()) {
            NodeRecord node;
            node.hostname = nodes.columnText(1);
            node.cpuInfo = nodes.columnText(2);
            node.cores = static_cast<unsigned>(nodes.columnInt(3));
            node.memoryBytes = static_cast<std::uint64_t>(nodes.columnInt(4));
            node.os = nodes.columnText(5);
            node.omplVersion = nodes.columnText(6);
            node.benchMpiVersion = nodes.columnText(7);
            node.schedulerJobId = nodes.columnText(8);
            node.isolation = nodes.columnText(9);
            nodes_[nodes.columnInt(0)] = tables_.findOrAddNode(node);
        }
        if (!sourceHas("bench_workers")) return;
        sqlite::Statement workers(source_, "SELECT rank, nodeid, pid, joined FROM bench_workers");
        while (workers.step())
            bindMapped(tables_.statement("INSERT INTO bench_workers VALUES (?, ?, ?, ?)")
                           .bind(1, workers.columnValue(0)),
                       2, workers, 1, nodes_, "bench_nodes")
                .bind(3, workers.columnValue(2))
                .bind(4, workers.columnValue(3))
                .run();
    }

    // Binds the id here of the id in `row`'s column `column` (NULL stays NULL).
    sqlite::Statement& bindMapped(sqlite::Statement& statement, int index,
                                  const sqlite::Statement& row, int column,
                                  const std::map<std::int64_t, std::int64_t>& ids,
                                  const std::string& table) {
        if (row.columnType(column) == SQLITE_NULL)
            return statement.bind(index, std::optional<std::string>());
        const auto found = ids.find(row.columnInt(column));
        if (found == ids.end())
            throw StoreError(sourceName_ + ": a row refers to id " +
                             std::to_string(row.columnInt(column)) + " of " + table +
                             ", which has no such row");
        return statement.bind(index, found->second);
    }

    std::int64_t nextRunId() {
        sqlite::Statement next(
            tables_.db(),
            "SELECT max(COALESCE((SELECT seq FROM sqlite_sequence WHERE name = 'runs'), "
            "0), COALESCE((SELECT max(id) FROM runs), 0)) + 1");
        next.step();
        return next.columnInt(0);
    }

    void copyRuns(const CopiedColumns& columns) {
        sqlite::Statement first(source_, "SELECT min(id) FROM runs");
        first.step();
        if (first.columnType(0) == SQLITE_NULL) return;
        runIdOffset_ = nextRunId() - first.columnInt(0);
        first.restartUnbound();

        // A run's node_id names a bench_nodes row, which has a new id here (NULL if the other
        // database has no such row: nothing here could say which machine it was).
        int nodeColumn = -1;
        for (std::size_t i = 0; i < columns.theirs.size(); ++i)
            if (results::columnKey(columns.theirs[i]) == "node_id")
                nodeColumn = static_cast<int>(i);

        auto ours = columns.ours;
        ours.insert(ours.begin(), {"id", "experimentid", "plannerid"});
        auto& insert = tables_.statement(results::insertSql("INSERT", "runs", ours));
        sqlite::Statement runs(source_, "SELECT id, experimentid, plannerid" + columns.theirList() +
                                            " FROM runs ORDER BY id");
        while (runs.step()) {
            insert.restartUnbound().bind(1, runs.columnInt(0) + runIdOffset_);
            bindMapped(insert, 2, runs, 1, experiments_, "experiments");
            bindMapped(insert, 3, runs, 2, planners_, "plannerConfigs");
            for (int i = 0; i < static_cast<int>(columns.theirs.size()); ++i) {
                if (i != nodeColumn) {
                    results::bindStored(insert, i + 4, runs, i + 3, results::storedRunValue);
                } else if (runs.columnType(i + 3) != SQLITE_NULL) {
                    const auto node = nodes_.find(runs.columnInt(i + 3));
                    if (node != nodes_.end()) insert.bind(i + 4, node->second);
                }
            }
            insert.run();
            ++merged_.runs;
        }
    }

    // A run id of the other database, here.
    sqlite::Statement& bindRunId(sqlite::Statement& statement, int index,
                                 const sqlite::Statement& row, int column) {
        if (row.columnType(column) == SQLITE_NULL)
            return statement.bind(index, std::optional<std::string>());
        return statement.bind(index, row.columnInt(column) + runIdOffset_);
    }

    void copyProgress(const CopiedColumns& columns) {
        auto ours = columns.ours;
        ours.insert(ours.begin(), "runid");
        auto& insert = tables_.statement(results::insertSql("INSERT", "progress", ours));
        sqlite::Statement samples(
            source_, "SELECT runid" + columns.theirList() + " FROM progress ORDER BY rowid");
        while (samples.step()) {
            bindRunId(insert.restartUnbound(), 1, samples, 0);
            for (int i = 0; i < static_cast<int>(columns.theirs.size()); ++i)
                results::bindStored(insert, i + 2, samples, i + 1, results::storedProgressValue);
            insert.run();
            ++merged_.progressRows;
        }
    }

    void copyBenchRows() {
        if (sourceHas("bench_console")) {
            sqlite::Statement console(source_, "SELECT runid, output FROM bench_console");
            while (console.step())
                bindRunId(tables_.statement("INSERT INTO bench_console VALUES (?, ?)"), 1, console,
                          0)
                    .bind(2, console.columnValue(1))
                    .run();
        }
        if (sourceHas("bench_planner_properties")) {
            sqlite::Statement properties(
                source_,
                "SELECT experimentid, plannerid, kind, name FROM bench_planner_properties");
            while (properties.step()) {
                auto& insert = tables_.statement(
                    "INSERT OR IGNORE INTO bench_planner_properties VALUES (?, ?, ?, ?)");
                bindMapped(insert, 1, properties, 0, experiments_, "experiments");
                bindMapped(insert, 2, properties, 1, planners_, "plannerConfigs");
                insert.bind(3, properties.columnValue(2)).bind(4, properties.columnValue(3)).run();
            }
        }
        // bench_job holds one job's key/values; the jobs of merged databases go to
        // bench_merged_jobs, each row naming the database it came from. A database that had
        // itself merged others passes their rows on as they are.
        const bool hasJob = sourceHas("bench_job"), hasMerged = sourceHas("bench_merged_jobs");
        if (!hasJob && !hasMerged) return;
        sqlite::execute(tables_.db(),
                        "CREATE TABLE IF NOT EXISTS bench_merged_jobs "
                        "(source TEXT, key TEXT, value TEXT)");
        auto& insert = tables_.statement("INSERT INTO bench_merged_jobs VALUES (?, ?, ?)");
        if (hasJob) {
            sqlite::Statement job(source_, "SELECT ?, key, value FROM bench_job ORDER BY key");
            job.bind(1, sourceName_);
            while (job.step())
                insert.restartUnbound()
                    .bind(1, job.columnValue(0))
                    .bind(2, job.columnValue(1))
                    .bind(3, job.columnValue(2))
                    .run();
        }
        if (hasMerged) {
            sqlite::Statement earlier(
                source_, "SELECT source, key, value FROM bench_merged_jobs ORDER BY rowid");
            while (earlier.step())
                insert.restartUnbound()
                    .bind(1, earlier.columnValue(0))
                    .bind(2, earlier.columnValue(1))
                    .bind(3, earlier.columnValue(2))
                    .run();
        }
    }

    results::StoreTables& tables_;
    sqlite3* source_;
    std::string sourceName_;
    std::map<std::int64_t, std::int64_t> experiments_, planners_, nodes_;  // their id -> ours
    std::int64_t runIdOffset_ = 0;
    MergedDatabase merged_;
};

}  // namespace

MergedDatabase mergeDatabase(ResultStore& store, const std::filesystem::path& other) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(other, error))
        throw StoreError("database " + other.string() + " does not exist");
    if (std::filesystem::equivalent(other, store.file(), error))
        throw StoreError("cannot merge database " + other.string() + " into itself");
    const auto database = sqlite::Database::open(other, sqlite::Database::Access::ReadOnly);
    sqlite3* source = database.handle();
    try {
        if (!sqlite::hasTable(source, "experiments"))
            throw StoreError("database " + other.string() +
                             " is not one of OMPL's benchmark schema: it has no experiments table");
    } catch (const StoreError&) {
        if (database.lastErrorCode() == SQLITE_NOTADB)
            throw StoreError("database " + other.string() + " is not an SQLite database");
        throw;
    }

    results::StoreTables& tables = results::StoreAccess::tables(store);
    return results::addInBulk(tables, [&] {
        sqlite::execute(source, "BEGIN");  // one snapshot of the other, if it is written
        return DatabaseMerge(tables, source, std::filesystem::absolute(other).string()).run();
    });
}

}  // namespace bench_mpi
