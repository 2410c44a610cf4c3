#include "bench_mpi/results.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "disk_reserve.hpp"
#include "property_column.hpp"
#include "run_rows.hpp"
#include "schema.hpp"
#include "store_tables.hpp"
#include "stored_values.hpp"
#include "writer_lock.hpp"

namespace bench_mpi {

namespace {

// SQLite's connection settings of every store.
void setConnectionOptions(sqlite3* db) {
    sqlite::useWriteAheadLog(db);
    sqlite::execute(db, "PRAGMA foreign_keys=ON");
}

double realOrNan(const sqlite::Statement& row, int column) {
    return row.columnType(column) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN()
                                                 : row.columnDouble(column);
}

void refuseExisting(const std::filesystem::path& file) {
    std::error_code ignored;
    if (std::filesystem::exists(file, ignored))
        throw StoreError("database " + file.string() +
                         " already exists; bench_mpi never overwrites a database");
}

// Where create() makes a database: a hidden file beside it, renamed to the database's name once
// it holds its tables and first rows, so that the database appears complete or not at all.
// A rename survives a power loss once the folder holding it is synced, as SQLite syncs a
// journal's folder (docs/durability.md). Best effort: the database is whole either way, and a
// file system that cannot sync a folder (EINVAL) keeps the rename as it can.
void syncFolderOf(const std::filesystem::path& file) {
    const std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
    const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    fsync(fd);
    close(fd);
}

std::filesystem::path unfinishedFile(const std::filesystem::path& file) {
    return file.parent_path() / ("." + file.filename().string() + ".creating");
}

// The journal files SQLite keeps beside a database. Those of a database that is gone would be
// applied to the next file of its name.
void removeJournals(const std::filesystem::path& file) {
    std::error_code ignored;
    for (const char* suffix : {"-journal", "-wal", "-shm"})
        std::filesystem::remove(file.string() + suffix, ignored);
}

void removeUnfinished(const std::filesystem::path& unfinished) {
    std::error_code ignored;
    std::filesystem::remove(unfinished, ignored);
    removeJournals(unfinished);
}

// A file with no table at all: what a creation killed before its tables were committed left
// (bench_mpi made them in place before it made them under a hidden name), or an empty file.
bool hasNoTables(sqlite3* db) {
    sqlite::Statement count(db, "SELECT COUNT(*) FROM sqlite_master");
    return count.step() && count.columnInt(0) == 0;
}

}  // namespace

ResultStore::ResultStore(std::filesystem::path file, sqlite::Database database,
                         std::unique_ptr<results::WriterLock> lock)
    : file_(std::move(file)),
      lock_(std::move(lock)),
      reserve_(std::make_unique<results::DiskReserve>(file_.parent_path())),
      database_(std::move(database)),
      tables_(std::make_unique<results::StoreTables>(db())) {}

ResultStore::ResultStore(ResultStore&&) noexcept = default;

ResultStore& ResultStore::operator=(ResultStore&& other) noexcept {
    std::swap(file_, other.file_);
    std::swap(lock_, other.lock_);
    std::swap(reserve_, other.reserve_);
    std::swap(database_, other.database_);
    std::swap(tables_, other.tables_);
    return *this;
}

ResultStore::~ResultStore() = default;

ResultStore ResultStore::create(const std::filesystem::path& file,
                                const std::function<void(ResultStore&)>& firstRows) {
    refuseExisting(file);
    auto lock = std::make_unique<results::WriterLock>(file);
    refuseExisting(file);  // another create() may have made it between our check and our lock
    // With the lock ours, an unfinished file is what a create() killed before its rename left.
    const std::filesystem::path unfinished = unfinishedFile(file);
    removeUnfinished(unfinished);
    try {
        {
            // In a rollback journal, so that each commit is in the file itself when it is renamed.
            ResultStore building(
                unfinished, sqlite::Database::open(unfinished, sqlite::Database::Access::Create),
                nullptr);
            sqlite::execute(building.db(), "PRAGMA foreign_keys=ON");
            sqlite::Transaction transaction(building.db());
            results::createMissingTables(building.db());
            transaction.commit();
            if (firstRows) firstRows(building);
        }
        removeJournals(file);
        std::error_code error;
        std::filesystem::rename(unfinished, file, error);
        if (error)
            throw StoreError("cannot rename " + unfinished.string() + ": " + error.message());
        syncFolderOf(file);
    } catch (const std::exception& e) {
        removeUnfinished(unfinished);
        throw StoreError("cannot create database " + file.string() + ": " + e.what());
    }
    auto database = sqlite::Database::open(file, sqlite::Database::Access::ReadWrite);
    setConnectionOptions(database.handle());
    return ResultStore(file, std::move(database), std::move(lock));
}

ResultStore ResultStore::open(const std::filesystem::path& file) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
        throw StoreError("database " + file.string() + " does not exist" +
                         (std::filesystem::exists(file, error) ? " (not a regular file)" : ""));
    auto lock = std::make_unique<results::WriterLock>(file);
    auto database = sqlite::Database::open(file, sqlite::Database::Access::ReadWrite);
    try {
        // The first read is where SQLite learns whether the file is a database at all.
        if (hasNoTables(database.handle()))
            throw StoreError("database " + file.string() +
                             " has no tables, so it holds no results (an empty file, or one "
                             "left by an older bench_mpi killed while creating it): remove it "
                             "to start afresh");
        if (!sqlite::hasTable(database.handle(), "experiments"))
            throw StoreError("database " + file.string() +
                             " is not one of OMPL's benchmark schema: it has no experiments table");
        setConnectionOptions(database.handle());
        sqlite::Transaction transaction(database.handle());
        results::createMissingTables(database.handle());
        transaction.commit();
    } catch (const StoreError&) {
        if (database.lastErrorCode() == SQLITE_NOTADB)
            throw StoreError("database " + file.string() + " is not an SQLite database");
        throw;
    }
    return ResultStore(file, std::move(database), std::move(lock));
}

std::vector<StoredExperiment> ResultStore::experiments() const {
    const auto propertyColumns = results::experimentPropertyColumns(db());
    std::string columns = "id";
    for (const auto& column : results::experimentValueColumns()) columns += ", " + column;
    for (const auto& column : propertyColumns)
        columns += ", " + sqlite::quotedIdentifier(column.name);
    sqlite::Statement select(db(), "SELECT " + columns + " FROM experiments ORDER BY id");
    std::vector<StoredExperiment> experiments;
    while (select.step()) {
        StoredExperiment& stored = experiments.emplace_back();
        stored.id = select.columnInt(0);
        stored.row.name = select.columnText(1);
        stored.row.totalTime = realOrNan(select, 2);
        stored.row.timeLimit = realOrNan(select, 3);
        stored.row.memoryLimit = realOrNan(select, 4);
        stored.row.runCount = select.columnInt(5);
        stored.row.version = select.columnText(6);
        stored.row.hostname = select.columnText(7);
        if (!select.isNull(8)) stored.row.cpuInfo = select.columnText(8);
        stored.row.date = select.columnText(9);
        stored.row.seed = select.columnText(10);
        stored.row.setup = select.columnText(11);
        for (std::size_t i = 0; i < propertyColumns.size(); ++i) {
            const int column = 12 + static_cast<int>(i);
            if (select.isNull(column)) continue;
            stored.row.properties.push_back({propertyColumns[i].name,
                                             propertyColumns[i].declaredType,
                                             select.columnText(column)});
        }
    }
    return experiments;
}

std::vector<std::string> ResultStore::propertiesDifferingFrom(
    std::int64_t experimentId, const std::vector<ExperimentProperty>& properties) const {
    // `value` stored in the experiment's `column`: SQLite applies the column's affinity to a
    // text it compares with, as to a text it stores.
    const auto holds = [&](const std::string& column, const std::optional<std::string>& value) {
        sqlite::Statement same(db(), "SELECT " + sqlite::quotedIdentifier(column) +
                                         " IS ? FROM experiments WHERE id = ?");
        same.bind(1, value).bind(2, experimentId);
        return same.step() && same.columnInt(0) == 1;
    };
    std::vector<std::string> differing;
    std::set<std::string> compared;  // column keys
    for (const auto& property : properties) {
        compared.insert(results::columnKey(property.name));
        const auto value = results::experimentPropertyField(property.value);
        const std::string* column = tables_->findColumn("experiments", property.name);
        if (column ? !holds(*column, value) : value.has_value()) differing.push_back(property.name);
    }
    for (const auto& column : results::experimentPropertyColumns(db()))
        if (!compared.count(results::columnKey(column.name)) && !holds(column.name, std::nullopt))
            differing.push_back(column.name);
    return differing;
}

void ResultStore::forEachStoredTaskId(const std::function<void(std::uint64_t)>& visit) const {
    const std::string* column = tables_->findColumn("runs", "task_id");
    if (!column) return;
    sqlite::Statement select(db(), "SELECT " + sqlite::quotedIdentifier(*column) +
                                       " FROM runs WHERE " + sqlite::quotedIdentifier(*column) +
                                       " IS NOT NULL");
    while (select.step()) visit(static_cast<std::uint64_t>(select.columnInt(0)));
}

std::vector<std::uint64_t> ResultStore::storedTaskIds() const {
    std::vector<std::uint64_t> ids;
    forEachStoredTaskId([&](std::uint64_t id) { ids.push_back(id); });
    return ids;
}

std::vector<ExperimentNode> ResultStore::nodesOfExperiment(std::int64_t experimentId) const {
    std::vector<ExperimentNode> nodes;
    const std::string* column = tables_->findColumn("runs", "node_id");
    if (!column) return nodes;
    // In the order of their lowest worker rank (the order mpirun places ranks on hosts), not
    // of their ids, which follow the order in which the workers happened to announce.
    sqlite::Statement select(
        db(), "SELECT id, hostname, cpuinfo FROM bench_nodes n WHERE id IN (SELECT " +
                  sqlite::quotedIdentifier(*column) +
                  " FROM runs WHERE experimentid = ?) ORDER BY (SELECT MIN(rank) "
                  "FROM bench_workers w WHERE w.nodeid = n.id), id");
    select.bind(1, experimentId);
    while (select.step())
        nodes.push_back({select.columnInt(0), select.columnText(1), select.columnText(2)});
    return nodes;
}

std::int64_t ResultStore::addExperiment(const ExperimentRow& row) {
    try {
        sqlite::Transaction transaction(db());
        // The enums of the runs bench_mpi records: OMPL's status and the termination reason.
        // Added with the first experiment rather than with the database, so that a database
        // made only to import logs holds exactly the enums of its logs.
        tables_->addEnum("status", plannerStatusNames());
        tables_->addEnum("termination", terminationNames());
        const auto id = tables_->insertExperiment(results::storedExperiment(row));
        transaction.commit();
        return id;
    } catch (...) {
        tables_->forget();  // the rollback undid columns the cache holds
        throw;
    }
}

void ResultStore::updateExperiment(std::int64_t experimentId, const ExperimentRow& row) {
    auto& update = tables_->statement(
        "UPDATE experiments SET name = ?, totaltime = ?, timelimit = ?, memorylimit = ?, "
        "runcount = ?, version = ?, hostname = ?, cpuinfo = ?, date = ?, seed = ?, setup = ? "
        "WHERE id = ?");
    results::bindExperimentFields(update, results::storedExperiment(row));
    update.bind(12, experimentId).run();
    if (sqlite3_changes(db()) == 0)
        throw StoreError(file_.string() + ": no experiment with id " +
                         std::to_string(experimentId));
}

std::int64_t ResultStore::plannerConfigId(const PlannerRecord& planner) {
    const PlannerRecord stored = results::storedPlanner(planner);
    sqlite::Transaction transaction(db());
    const auto id = tables_->findOrAddPlannerConfig(stored.name, stored.settings());
    transaction.commit();
    return id;
}

std::int64_t ResultStore::addRun(std::int64_t experimentId, std::int64_t plannerId,
                                 const RunRecord& run) {
    // Every name is mapped before anything is written, so that a bad name stores nothing.
    auto runProperties = results::PropertyList::forRuns();
    auto progressProperties = results::PropertyList::forProgress();
    try {
        for (const auto& entry : run.properties) runProperties.add(entry.first);
        for (const auto& name : run.progressNames) progressProperties.add(name);
    } catch (const std::invalid_argument& error) {
        throw RecordError(file_.string() + ": " + error.what());
    }
    for (const auto& sample : run.progress)
        if (sample.size() != run.progressNames.size())
            throw RecordError(file_.string() + ": a progress sample has " +
                              std::to_string(sample.size()) + " values for " +
                              std::to_string(run.progressNames.size()) + " progress properties");

    try {
        sqlite::Transaction transaction(db());
        // Each value's text, where one must change (see storedRunValue); sized once, so that
        // the prepared values' views stay valid.
        std::vector<std::string> rewritten(run.properties.size());
        std::vector<results::BoundValue> values;
        results::RunRows runRows(*tables_, experimentId, plannerId, runProperties);
        for (const auto& entry : run.properties)
            values.push_back(
                runRows.prepare(values.size(), entry.second, rewritten[values.size()]));
        const auto runId = runRows.insert(1, values.data());
        if (!run.progressNames.empty()) {
            // The columns exist even before the first sample, as the log header will name them.
            results::ProgressRows progressRows(*tables_, experimentId, plannerId,
                                               progressProperties);
            rewritten.assign(run.progress.size() * run.progressNames.size(), std::string());
            values.clear();
            for (const auto& sample : run.progress)
                for (std::size_t i = 0; i < sample.size(); ++i)
                    values.push_back(progressRows.prepare(i, sample[i], rewritten[values.size()]));
            progressRows.insert(runId, run.progress.size(), values.data());
        }
        if (!run.consoleTail.empty())
            tables_->statement("INSERT INTO bench_console (runid, output) VALUES (?, ?)")
                .bind(1, runId)
                .bind(2, run.consoleTail)
                .run();
        transaction.commit();
        return runId;
    } catch (...) {
        tables_->forget();  // the rollback undid columns and names the cache holds
        throw;
    }
}

std::int64_t ResultStore::nodeId(const NodeRecord& node) {
    sqlite::Transaction transaction(db());
    const auto id = tables_->findOrAddNode(node);
    transaction.commit();
    return id;
}

void ResultStore::addWorker(int rank, std::int64_t nodeId, long pid) {
    tables_
        ->statement(
            "INSERT INTO bench_workers (rank, nodeid, pid, joined) "
            "VALUES (?, ?, ?, datetime('now', 'localtime'))")
        .bind(1, static_cast<std::int64_t>(rank))
        .bind(2, nodeId)
        .bind(3, static_cast<std::int64_t>(pid))
        .run();
}

void ResultStore::rebuildViews() {
    sqlite::Transaction transaction(db());
    results::rebuildOmplViews(db());
    transaction.commit();
}

void ResultStore::setJobValue(const std::string& key, const std::string& value) {
    tables_->statement("INSERT OR REPLACE INTO bench_job (key, value) VALUES (?, ?)")
        .bind(1, key)
        .bind(2, value)
        .run();
}

void ResultStore::eraseJobValue(const std::string& key) {
    tables_->statement("DELETE FROM bench_job WHERE key = ?").bind(1, key).run();
}

void ResultStore::releaseDiskReserve() {
    if (reserve_) reserve_->release();
}

std::optional<std::string> ResultStore::jobValue(const std::string& key) const {
    sqlite::Statement find(db(), "SELECT value FROM bench_job WHERE key = ?");
    find.bind(1, key);
    if (!find.step()) return std::nullopt;
    return find.columnText(0);
}

}  // namespace bench_mpi
