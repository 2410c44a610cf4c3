#pragma once
// SQLite as bench_mpi uses it: a connection that closes itself, statements, transactions and
// the journal settings of every result database. Every failure is a StoreError naming the
// database file and carrying SQLite's own message. The result store (results.hpp) is built on
// it; so is any tool that only reads a database.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;
struct sqlite3_value;

namespace bench_mpi {

// A database that cannot be created, opened, read or written.
class StoreError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

namespace sqlite {

// Throws StoreError("<file>: <what>: <sqlite message>").
[[noreturn]] void throwStoreError(sqlite3* db, const std::string& what);

// An SQL identifier in double quotes, inner quotes doubled: property names come from planners.
std::string quotedIdentifier(const std::string& identifier);

// Runs SQL that returns no rows (one or more statements).
void execute(sqlite3* db, const std::string& sql);

// One connection, closed when it goes. Used by one thread at a time (SQLite's own locking of
// the connection on every call is left out).
class Database {
  public:
    enum class Access { ReadOnly, ReadWrite, Create };

    // Throws StoreError("cannot open database <file>: <why>"), "cannot create ..." for Create.
    // Opening does not read the file: the first statement finds out whether it is a database.
    // A statement waits up to 10 s for another connection's lock before it fails.
    static Database open(const std::filesystem::path& file, Access access);
    // A private database in memory.
    static Database inMemory();

    Database(Database&& other) noexcept;
    Database& operator=(Database&& other) noexcept;
    ~Database();

    sqlite3* handle() const { return db_; }
    // SQLite's code of the last failure (SQLITE_NOTADB: the file is not a database).
    int lastErrorCode() const;

  private:
    explicit Database(sqlite3* db) : db_(db) {}
    sqlite3* db_ = nullptr;
};

class Statement {
  public:
    Statement(sqlite3* db, const std::string& sql);

    // Ready to run again from the start, every parameter unbound (NULL).
    Statement& restartUnbound();
    // Ready to run again from the start, the parameters kept: for a caller that binds every
    // parameter again.
    Statement& restart();
    Statement& bind(int index, const std::string& text);                 // 1-based, bound as TEXT
    Statement& bind(int index, const std::optional<std::string>& text);  // nullopt: NULL
    // Not copied: the text must stay as it is until the statement has run. nullopt: NULL.
    Statement& bindView(int index, std::optional<std::string_view> text);
    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, double value);
    // A value read by another statement (columnValue), with its type kept exactly.
    Statement& bind(int index, sqlite3_value* value);
    // Binds each value to the next parameter, from the first.
    template <class... Values>
    Statement& bindAll(const Values&... values) {
        int index = 0;
        (bind(++index, values), ...);
        return *this;
    }

    // Advances to the next row: true if there is one. Throws on error.
    bool step();
    // Steps to completion (for statements that return no rows).
    void run();

    // The columns of the rows it returns: how many, and their names (0-based).
    int columnCount() const;
    std::string columnName(int index) const;

    int columnType(int index) const;  // SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_NULL
    bool isNull(int index) const;
    std::int64_t columnInt(int index) const;
    double columnDouble(int index) const;
    std::string columnText(int index) const;  // "" for NULL
    // The same without a copy, valid until the statement steps or restarts.
    std::string_view columnView(int index) const;
    // The value itself, valid until the statement steps or restarts.
    sqlite3_value* columnValue(int index) const;

  private:
    struct Finalize {
        void operator()(sqlite3_stmt* statement) const;
    };
    sqlite3* db_;
    std::unique_ptr<sqlite3_stmt, Finalize> statement_;
};

// True if the database has a table of that name.
bool hasTable(sqlite3* db, const std::string& table);

struct TableColumn {
    std::string name;
    std::string declaredType;
};
// PRAGMA table_info, in table order.
std::vector<TableColumn> tableColumns(sqlite3* db, const std::string& table);

// The journal of every store: WAL, so that a reader never waits and a killed writer loses no
// committed transaction, with synchronous=NORMAL, which in WAL mode loses none when a process
// dies (only an OS crash or power loss can lose the last ones) and spares an fsync per run.
void useWriteAheadLog(sqlite3* db);

// For one large transaction of mostly new pages (an import, a merge): WAL would write every
// page twice (to the log, then the checkpoint into the database) and sync it twice; the
// rollback journal writes it once, as ompl_benchmark_statistics does. While it lives, the
// connection uses journal_mode=DELETE with synchronous=FULL (the script's own settings; still
// safe against a kill or a power loss at any instant), if no other connection has the database
// open; else it stays in WAL. Back to WAL when it goes.
class RollbackJournal {
  public:
    explicit RollbackJournal(sqlite3* db);
    RollbackJournal(const RollbackJournal&) = delete;
    RollbackJournal& operator=(const RollbackJournal&) = delete;
    ~RollbackJournal();

  private:
    sqlite3* db_;
    bool switched_ = false;
};

// One read transaction for many statements (BEGIN on construction, ended when it goes): each
// statement on its own would take and drop SQLite's read lock and check the WAL again.
class ReadTransaction {
  public:
    explicit ReadTransaction(sqlite3* db);
    ReadTransaction(const ReadTransaction&) = delete;
    ReadTransaction& operator=(const ReadTransaction&) = delete;
    ~ReadTransaction();

  private:
    sqlite3* db_;
};

// BEGIN IMMEDIATE on construction; rolls back unless commit() succeeded.
class Transaction {
  public:
    explicit Transaction(sqlite3* db);
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    ~Transaction();
    void commit();

  private:
    sqlite3* db_;
    bool open_ = true;
};

}  // namespace sqlite
}  // namespace bench_mpi
