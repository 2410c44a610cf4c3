#include "bench_mpi/results.hpp"

#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "log_text.hpp"
#include "property_column.hpp"
#include "schema.hpp"
#include "sqlite_statement.hpp"

namespace bench_mpi {

using detail::columnKey;
using detail::quoted;
using detail::Statement;
using detail::Transaction;

namespace {

// Columns a property may not name: the fixed keys, and the rowid aliases the log writer orders by.
const std::set<std::string> reservedRunColumns = {"id",    "experimentid", "plannerid",
                                                  "rowid", "oid",          "_rowid_"};
const std::set<std::string> reservedProgressColumns = {"runid", "rowid", "oid", "_rowid_"};

// What the log makes of the experiment's fields (see log_text.hpp); the store keeps exactly
// that, so that the database and its log agree.
ExperimentRow storedExperiment(const ExperimentRow& row) {
    ExperimentRow stored = row;
    stored.name = detail::oneWordField(row.name, "NO_NAME");  // OMPL's name for an unnamed one
    std::string version = row.version;
    if (version.rfind("OMPL ", 0) == 0) version.erase(0, 5);
    // The log's first line is "OMPL version <v>"; the reader stores "OMPL " + its last word.
    stored.version = "OMPL " + detail::oneWordField(version, "version");
    stored.hostname = detail::oneWordField(row.hostname, "UNKNOWN");
    stored.cpuInfo = detail::blockField(row.cpuInfo);
    stored.date = detail::dateField(row.date);
    stored.seed = detail::oneWordField(row.seed, "0");
    stored.setup = detail::blockField(row.setup);
    return stored;
}

void bindExperiment(Statement& statement, const ExperimentRow& row) {
    statement.bind(1, row.name)
        .bind(2, row.totalTime)
        .bind(3, row.timeLimit)
        .bind(4, row.memoryLimit)
        .bind(5, static_cast<std::int64_t>(row.runCount))
        .bind(6, row.version)
        .bind(7, row.hostname)
        .bind(8, row.cpuInfo)
        .bind(9, row.date)
        .bind(10, row.seed)
        .bind(11, row.setup);
}

// Maps each property name to its column before anything is written, so that a bad name
// stores nothing.
std::vector<detail::PropertyColumn> mapProperties(const std::vector<const std::string*>& names,
                                                  const std::set<std::string>& reserved,
                                                  const std::filesystem::path& file) {
    std::vector<detail::PropertyColumn> mapped;
    std::map<std::string, const std::string*> byColumn;
    for (const auto* name : names) {
        try {
            auto property = detail::propertyColumn(*name);
            const auto key = columnKey(property.column);
            if (reserved.count(key))
                throw std::invalid_argument("property '" + *name + "' would overwrite column " +
                                            property.column);
            const auto [other, isNew] = byColumn.emplace(key, name);
            if (!isNew)
                throw std::invalid_argument("properties '" + *other->second + "' and '" + *name +
                                            "' of one run name the same column " + property.column);
            mapped.push_back(std::move(property));
        } catch (const std::invalid_argument& error) {
            throw StoreError(file.string() + ": " + error.what());
        }
    }
    return mapped;
}

// Adds the columns a run needs and returns each property's column as the table spells it.
std::vector<std::string> ensureColumns(sqlite3* db, const std::string& table,
                                       std::map<std::string, std::string>& known,
                                       const std::vector<detail::PropertyColumn>& properties) {
    std::vector<std::string> columns;
    for (const auto& property : properties) {
        const auto key = columnKey(property.column);
        auto found = known.find(key);
        if (found == known.end()) {
            detail::execute(db, "ALTER TABLE " + quoted(table) + " ADD COLUMN " +
                                    quoted(property.column) + " " + property.type);
            found = known.emplace(key, property.column).first;
        }
        columns.push_back(found->second);
    }
    return columns;
}

std::string insertSql(const std::string& verb, const std::string& table,
                      const std::vector<std::string>& columns) {
    std::string names, placeholders;
    for (const auto& column : columns) {
        names += (names.empty() ? "" : ", ") + quoted(column);
        placeholders += placeholders.empty() ? "?" : ", ?";
    }
    return verb + " INTO " + quoted(table) + " (" + names + ") VALUES (" + placeholders + ")";
}

void initializeDatabase(sqlite3* db) {
    sqlite3_busy_timeout(db, 10000);
    {
        Statement journal(db, "PRAGMA journal_mode=WAL");
        if (!journal.step() || journal.columnText(0) != "wal")
            detail::throwStoreError(db, "cannot switch to WAL journaling");
    }
    // In WAL mode, NORMAL loses no committed transaction when the process dies (only an OS
    // crash or power loss can lose the last ones), and it spares an fsync per run.
    detail::execute(db, "PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON");
    Transaction transaction(db);
    detail::createSchema(db);
    transaction.commit();
}

}  // namespace

// What the store remembers between runs so that a run costs only its inserts: the columns of
// runs and progress (by columnKey, spelled as in the table), the property names already in
// bench_planner_properties, and prepared statements by SQL text. After a failed write it is
// dropped and reloaded from the database, which is the truth.
struct ResultStore::Cache {
    bool loaded = false;
    std::map<std::string, std::string> runColumns;
    std::map<std::string, std::string> progressColumns;
    std::set<std::tuple<std::int64_t, std::int64_t, std::string, std::string>> recordedNames;
    std::unordered_map<std::string, Statement> statements;

    Statement& statement(sqlite3* db, const std::string& sql) {
        auto found = statements.find(sql);
        if (found == statements.end()) found = statements.emplace(sql, Statement(db, sql)).first;
        return found->second.reset();
    }

    void load(sqlite3* db) {
        if (loaded) return;
        for (const auto& column : detail::tableColumns(db, "runs"))
            runColumns[columnKey(column.name)] = column.name;
        for (const auto& column : detail::tableColumns(db, "progress"))
            progressColumns[columnKey(column.name)] = column.name;
        loaded = true;
    }

    void forgetSchema() {
        loaded = false;
        runColumns.clear();
        progressColumns.clear();
        recordedNames.clear();
    }
};

ResultStore::ResultStore(std::filesystem::path file, sqlite3* db)
    : file_(std::move(file)), db_(db), cache_(std::make_unique<Cache>()) {}

ResultStore::ResultStore(ResultStore&& other) noexcept
    : file_(std::move(other.file_)),
      db_(std::exchange(other.db_, nullptr)),
      cache_(std::move(other.cache_)) {}

ResultStore& ResultStore::operator=(ResultStore&& other) noexcept {
    std::swap(file_, other.file_);
    std::swap(db_, other.db_);
    std::swap(cache_, other.cache_);
    return *this;
}

ResultStore::~ResultStore() {
    cache_.reset();  // its statements must be finalized before the connection closes
    if (db_) sqlite3_close_v2(db_);
}

ResultStore ResultStore::create(const std::filesystem::path& file) {
    std::error_code ignored;
    if (std::filesystem::exists(file, ignored))
        throw StoreError("database " + file.string() +
                         " already exists; bench_mpi never overwrites a database");
    sqlite3* db = nullptr;
    const int rc =
        sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    if (rc != SQLITE_OK) {
        const std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
        sqlite3_close_v2(db);
        throw StoreError("cannot create database " + file.string() + ": " + message);
    }
    try {
        initializeDatabase(db);
    } catch (const StoreError&) {
        // A half-made database would make the next attempt fail with "already exists".
        sqlite3_close_v2(db);
        for (const char* suffix : {"", "-wal", "-shm"})
            std::filesystem::remove(file.string() + suffix, ignored);
        throw;
    }
    return ResultStore(file, db);
}

std::int64_t ResultStore::addExperiment(const ExperimentRow& row) {
    auto& insert = cache_->statement(
        db_,
        "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, "
        "hostname, cpuinfo, date, seed, setup) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    bindExperiment(insert, storedExperiment(row));
    insert.run();
    return sqlite3_last_insert_rowid(db_);
}

void ResultStore::updateExperiment(std::int64_t experimentId, const ExperimentRow& row) {
    auto& update = cache_->statement(
        db_,
        "UPDATE experiments SET name = ?, totaltime = ?, timelimit = ?, memorylimit = ?, "
        "runcount = ?, version = ?, hostname = ?, cpuinfo = ?, date = ?, seed = ?, setup = ? "
        "WHERE id = ?");
    bindExperiment(update, storedExperiment(row));
    update.bind(12, experimentId).run();
    if (sqlite3_changes(db_) == 0)
        throw StoreError(file_.string() + ": no experiment with id " +
                         std::to_string(experimentId));
}

std::int64_t ResultStore::plannerConfigId(const PlannerRecord& planner) {
    // A line break would split the name or a common property across log lines.
    PlannerRecord stored{detail::oneLineField(planner.name), {}};
    for (const auto& [key, value] : planner.commonProperties)
        stored.commonProperties[detail::oneLineField(key)] = detail::oneLineField(value);
    const auto settings = stored.settings();

    Transaction transaction(db_);
    auto& find =
        cache_->statement(db_, "SELECT id FROM plannerConfigs WHERE name = ? AND settings = ?");
    find.bind(1, stored.name).bind(2, settings);
    std::int64_t id = 0;
    if (find.step()) {
        id = find.columnInt(0);
        find.reset();
    } else {
        cache_->statement(db_, "INSERT INTO plannerConfigs (name, settings) VALUES (?, ?)")
            .bind(1, stored.name)
            .bind(2, settings)
            .run();
        id = sqlite3_last_insert_rowid(db_);
    }
    transaction.commit();
    return id;
}

std::int64_t ResultStore::addRun(std::int64_t experimentId, std::int64_t plannerId,
                                 const RunRecord& run) {
    std::vector<const std::string*> runNames;
    for (const auto& entry : run.properties) runNames.push_back(&entry.first);
    const auto runProperties = mapProperties(runNames, reservedRunColumns, file_);
    std::vector<const std::string*> progressNames;
    for (const auto& name : run.progressNames) progressNames.push_back(&name);
    const auto progressProperties = mapProperties(progressNames, reservedProgressColumns, file_);
    for (const auto& sample : run.progress)
        if (sample.size() != run.progressNames.size())
            throw StoreError(file_.string() + ": a progress sample has " +
                             std::to_string(sample.size()) + " values for " +
                             std::to_string(run.progressNames.size()) + " progress properties");

    try {
        Transaction transaction(db_);
        cache_->load(db_);

        auto runColumns = ensureColumns(db_, "runs", cache_->runColumns, runProperties);
        runColumns.insert(runColumns.begin(), {"experimentid", "plannerid"});
        auto& insertRun = cache_->statement(db_, insertSql("INSERT", "runs", runColumns));
        insertRun.bind(1, experimentId).bind(2, plannerId);
        int index = 3;
        for (const auto& entry : run.properties)
            insertRun.bind(index++, detail::storedRunValue(entry.second));
        insertRun.run();
        const std::int64_t runId = sqlite3_last_insert_rowid(db_);

        if (!run.progressNames.empty()) {
            // The columns exist even before the first sample, as the log header will name them.
            auto progressColumns =
                ensureColumns(db_, "progress", cache_->progressColumns, progressProperties);
            progressColumns.insert(progressColumns.begin(), "runid");
            // A repeated (runid, time) is skipped, as the script skips it.
            auto& insertSample =
                cache_->statement(db_, insertSql("INSERT OR IGNORE", "progress", progressColumns));
            for (const auto& sample : run.progress) {
                insertSample.reset().bind(1, runId);
                for (std::size_t i = 0; i < sample.size(); ++i)
                    insertSample.bind(static_cast<int>(i) + 2,
                                      detail::storedProgressValue(sample[i]));
                insertSample.run();
            }
        }

        auto record = [&](const std::string& kind, const std::string& name) {
            auto key = std::make_tuple(experimentId, plannerId, kind, name);
            if (cache_->recordedNames.count(key)) return;
            cache_
                ->statement(db_,
                            "INSERT OR IGNORE INTO bench_planner_properties VALUES (?, ?, ?, ?)")
                .bind(1, experimentId)
                .bind(2, plannerId)
                .bind(3, kind)
                .bind(4, name)
                .run();
            cache_->recordedNames.insert(std::move(key));
        };
        for (const auto* name : runNames) record("run", *name);
        for (const auto* name : progressNames) record("progress", *name);
        if (!run.consoleTail.empty())
            cache_->statement(db_, "INSERT INTO bench_console (runid, output) VALUES (?, ?)")
                .bind(1, runId)
                .bind(2, run.consoleTail)
                .run();

        transaction.commit();
        return runId;
    } catch (...) {
        cache_->forgetSchema();  // the rollback undid columns and names the cache holds
        throw;
    }
}

std::int64_t ResultStore::nodeId(const NodeRecord& node) {
    Transaction transaction(db_);
    auto& find = cache_->statement(db_,
                                   "SELECT id FROM bench_nodes WHERE hostname = ? AND cpuinfo = ? "
                                   "AND scheduler_job_id = ?");
    find.bind(1, node.hostname).bind(2, node.cpuInfo).bind(3, node.schedulerJobId);
    std::int64_t id = 0;
    if (find.step()) {
        id = find.columnInt(0);
        find.reset();
    } else {
        cache_
            ->statement(db_,
                        "INSERT INTO bench_nodes (hostname, cpuinfo, cores, memory_bytes, os, "
                        "ompl_version, bench_mpi_version, scheduler_job_id) "
                        "VALUES (?, ?, ?, ?, ?, ?, ?, ?)")
            .bind(1, node.hostname)
            .bind(2, node.cpuInfo)
            .bind(3, static_cast<std::int64_t>(node.cores))
            .bind(4, static_cast<std::int64_t>(node.memoryBytes))
            .bind(5, node.os)
            .bind(6, node.omplVersion)
            .bind(7, node.benchMpiVersion)
            .bind(8, node.schedulerJobId)
            .run();
        id = sqlite3_last_insert_rowid(db_);
    }
    transaction.commit();
    return id;
}

void ResultStore::addWorker(int rank, std::int64_t nodeId, long pid) {
    cache_
        ->statement(db_,
                    "INSERT INTO bench_workers (rank, nodeid, pid, joined) "
                    "VALUES (?, ?, ?, datetime('now', 'localtime'))")
        .bind(1, static_cast<std::int64_t>(rank))
        .bind(2, nodeId)
        .bind(3, static_cast<std::int64_t>(pid))
        .run();
}

void ResultStore::rebuildViews() {
    Transaction transaction(db_);
    detail::rebuildOmplViews(db_);
    transaction.commit();
}

void ResultStore::setJobValue(const std::string& key, const std::string& value) {
    cache_->statement(db_, "INSERT OR REPLACE INTO bench_job (key, value) VALUES (?, ?)")
        .bind(1, key)
        .bind(2, value)
        .run();
}

std::optional<std::string> ResultStore::jobValue(const std::string& key) const {
    Statement find(db_, "SELECT value FROM bench_job WHERE key = ?");
    find.bind(1, key);
    if (!find.step()) return std::nullopt;
    return find.columnText(0);
}

}  // namespace bench_mpi
