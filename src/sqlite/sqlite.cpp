#include "bench_mpi/sqlite.hpp"

#include <sqlite3.h>

#include <utility>

namespace bench_mpi::sqlite {

void throwStoreError(sqlite3* db, const std::string& what) {
    const char* file = sqlite3_db_filename(db, "main");
    throw StoreError(std::string(file && *file ? file : "(database)") + ": " + what + ": " +
                     sqlite3_errmsg(db));
}

std::string quotedIdentifier(const std::string& identifier) {
    std::string text = "\"";
    for (char c : identifier) {
        if (c == '"') text += '"';
        text += c;
    }
    return text + "\"";
}

void execute(sqlite3* db, const std::string& sql) {
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK)
        throwStoreError(db, "cannot execute " + sql);
}

Database Database::open(const std::filesystem::path& file, Access access) {
    // A reader opens read-write too (SQLite falls back to read-only for a write-protected file)
    // and forbids itself every write: the last connection to close a WAL database removes its
    // -wal and -shm files, which a read-only connection cannot, and so would leave them behind.
    const int flags = access == Access::Create ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE
                                               : SQLITE_OPEN_READWRITE;
    sqlite3* db = nullptr;
    const int rc = sqlite3_open_v2(file.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
    Database opened(db);
    if (rc != SQLITE_OK)
        throw StoreError(std::string(access == Access::Create ? "cannot create" : "cannot open") +
                         " database " + file.string() + ": " +
                         (db ? sqlite3_errmsg(db) : sqlite3_errstr(rc)));
    if (access == Access::ReadOnly) execute(db, "PRAGMA query_only=ON");
    sqlite3_busy_timeout(db, 10000);
    return opened;
}

Database Database::inMemory() {
    sqlite3* db = nullptr;
    const int rc = sqlite3_open_v2(
        ":memory:", &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
    Database opened(db);
    if (rc != SQLITE_OK)
        throw StoreError(std::string("cannot open an in-memory database: ") +
                         (db ? sqlite3_errmsg(db) : sqlite3_errstr(rc)));
    return opened;
}

Database::Database(Database&& other) noexcept : db_(std::exchange(other.db_, nullptr)) {}

Database& Database::operator=(Database&& other) noexcept {
    std::swap(db_, other.db_);
    return *this;
}

Database::~Database() { sqlite3_close_v2(db_); }

int Database::lastErrorCode() const { return sqlite3_errcode(db_); }

void Statement::Finalize::operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }

Statement::Statement(sqlite3* db, const std::string& sql) : db_(db) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), static_cast<int>(sql.size()), &statement, nullptr) !=
        SQLITE_OK)
        throwStoreError(db, "cannot prepare " + sql);
    statement_.reset(statement);
}

Statement& Statement::restartUnbound() {
    sqlite3_reset(statement_.get());
    sqlite3_clear_bindings(statement_.get());
    return *this;
}

Statement& Statement::restart() {
    sqlite3_reset(statement_.get());
    return *this;
}

Statement& Statement::bind(int index, const std::string& text) {
    if (sqlite3_bind_text(statement_.get(), index, text.data(), static_cast<int>(text.size()),
                          SQLITE_TRANSIENT) != SQLITE_OK)
        throwStoreError(db_, "cannot bind a value");
    return *this;
}

Statement& Statement::bind(int index, const std::optional<std::string>& text) {
    if (text) return bind(index, *text);
    if (sqlite3_bind_null(statement_.get(), index) != SQLITE_OK)
        throwStoreError(db_, "cannot bind NULL");
    return *this;
}

Statement& Statement::bindView(int index, std::optional<std::string_view> text) {
    const int rc = text ? sqlite3_bind_text(statement_.get(), index, text->data(),
                                            static_cast<int>(text->size()), SQLITE_STATIC)
                        : sqlite3_bind_null(statement_.get(), index);
    if (rc != SQLITE_OK) throwStoreError(db_, "cannot bind a value");
    return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
    if (sqlite3_bind_int64(statement_.get(), index, value) != SQLITE_OK)
        throwStoreError(db_, "cannot bind an integer");
    return *this;
}

Statement& Statement::bind(int index, double value) {
    if (sqlite3_bind_double(statement_.get(), index, value) != SQLITE_OK)
        throwStoreError(db_, "cannot bind a real");
    return *this;
}

Statement& Statement::bind(int index, sqlite3_value* value) {
    if (sqlite3_bind_value(statement_.get(), index, value) != SQLITE_OK)
        throwStoreError(db_, "cannot bind a value");
    return *this;
}

bool Statement::step() {
    const int rc = sqlite3_step(statement_.get());
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) {
        sqlite3_reset(statement_.get());
        return false;
    }
    // sqlite3_reset returns the error of the failed step, which keeps errmsg meaningful.
    sqlite3_reset(statement_.get());
    throwStoreError(db_, std::string("cannot run ") + sqlite3_sql(statement_.get()));
}

void Statement::run() {
    while (step()) {
    }
}

int Statement::columnCount() const { return sqlite3_column_count(statement_.get()); }

std::string Statement::columnName(int index) const {
    const char* name = sqlite3_column_name(statement_.get(), index);
    return name ? name : "";
}

int Statement::columnType(int index) const { return sqlite3_column_type(statement_.get(), index); }

bool Statement::isNull(int index) const { return columnType(index) == SQLITE_NULL; }

std::int64_t Statement::columnInt(int index) const {
    return sqlite3_column_int64(statement_.get(), index);
}

double Statement::columnDouble(int index) const {
    return sqlite3_column_double(statement_.get(), index);
}

std::string Statement::columnText(int index) const { return std::string(columnView(index)); }

std::string_view Statement::columnView(int index) const {
    const auto* text = sqlite3_column_text(statement_.get(), index);
    if (!text) return {};
    return std::string_view(
        reinterpret_cast<const char*>(text),
        static_cast<std::size_t>(sqlite3_column_bytes(statement_.get(), index)));
}

sqlite3_value* Statement::columnValue(int index) const {
    return sqlite3_column_value(statement_.get(), index);
}

namespace {

// Sets the journal mode; returns the mode the connection has after it (the old one if the
// change was refused).
std::string journalMode(sqlite3* db, const std::string& mode) {
    Statement journal(db, "PRAGMA journal_mode=" + mode);
    return journal.step() ? journal.columnText(0) : std::string();
}

}  // namespace

bool hasTable(sqlite3* db, const std::string& table) {
    Statement find(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
    find.bind(1, table);
    const bool found = find.step();
    find.restartUnbound();
    return found;
}

std::vector<TableColumn> tableColumns(sqlite3* db, const std::string& table) {
    Statement info(db, "PRAGMA table_info(" + quotedIdentifier(table) + ")");
    std::vector<TableColumn> columns;
    while (info.step()) columns.push_back({info.columnText(1), info.columnText(2)});
    return columns;
}

void useWriteAheadLog(sqlite3* db) {
    if (journalMode(db, "WAL") != "wal") throwStoreError(db, "cannot switch to WAL journaling");
    execute(db, "PRAGMA synchronous=NORMAL");
}

RollbackJournal::RollbackJournal(sqlite3* db) : db_(db) {
    switched_ = journalMode(db, "DELETE") == "delete";
    if (switched_) execute(db, "PRAGMA synchronous=FULL");
}

RollbackJournal::~RollbackJournal() {
    if (!switched_) return;
    // Should another connection hold the database now, the next open() returns it to WAL.
    sqlite3_exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL", nullptr, nullptr,
                 nullptr);
}

ReadTransaction::ReadTransaction(sqlite3* db) : db_(db) { execute(db, "BEGIN"); }

ReadTransaction::~ReadTransaction() { sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr); }

Transaction::Transaction(sqlite3* db) : db_(db) { execute(db, "BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
    if (open_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
    execute(db_, "COMMIT");
    open_ = false;
}

}  // namespace bench_mpi::sqlite
