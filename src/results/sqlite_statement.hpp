#pragma once
// Thin RAII over the SQLite C API for the result store. Every failure becomes a StoreError
// that names the database file and carries SQLite's own message.

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace bench_mpi::detail {

// Throws StoreError("<file>: <what>: <sqlite message>").
[[noreturn]] void throwStoreError(sqlite3* db, const std::string& what);

// An SQL identifier in double quotes, inner quotes doubled: property names come from planners.
std::string quoted(const std::string& identifier);

// Runs SQL that returns no rows (one or more statements).
void execute(sqlite3* db, const std::string& sql);

class Statement {
  public:
    Statement(sqlite3* db, const std::string& sql);

    // Binding starts over: the previous run's state and bindings are dropped.
    Statement& reset();
    // The previous run's state is dropped, its bindings kept: for a caller that binds every
    // parameter again.
    Statement& rewind();
    Statement& bind(int index, const std::string& text);                 // 1-based, bound as TEXT
    Statement& bind(int index, const std::optional<std::string>& text);  // nullopt: NULL
    // Not copied: the text must stay as it is until the statement has run. nullopt: NULL.
    Statement& bindView(int index, std::optional<std::string_view> text);
    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, double value);
    // A value read by another statement (columnValue), with its type kept exactly.
    Statement& bind(int index, sqlite3_value* value);

    // Advances to the next row: true if there is one. Throws on error.
    bool step();
    // Steps to completion (for statements that return no rows).
    void run();

    int columnType(int index) const;  // SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_NULL
    std::int64_t columnInt(int index) const;
    double columnDouble(int index) const;
    std::string columnText(int index) const;  // "" for NULL
    // The same without a copy, valid until the statement steps or resets.
    std::string_view columnView(int index) const;
    // The value itself, valid until the statement steps or resets.
    sqlite3_value* columnValue(int index) const;

  private:
    struct Finalize {
        void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
    };
    sqlite3* db_;
    std::unique_ptr<sqlite3_stmt, Finalize> statement_;
};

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

}  // namespace bench_mpi::detail
