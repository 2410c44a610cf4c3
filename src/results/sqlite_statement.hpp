#pragma once
// Thin RAII over the SQLite C API for the result store. Every failure becomes a StoreError
// that names the database file and carries SQLite's own message.

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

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
    Statement& bind(int index, const std::string& text);                 // 1-based, bound as TEXT
    Statement& bind(int index, const std::optional<std::string>& text);  // nullopt: NULL
    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, double value);

    // Advances to the next row: true if there is one. Throws on error.
    bool step();
    // Steps to completion (for statements that return no rows).
    void run();

    int columnType(int index) const;  // SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_NULL
    std::int64_t columnInt(int index) const;
    double columnDouble(int index) const;
    std::string columnText(int index) const;  // "" for NULL

  private:
    struct Finalize {
        void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
    };
    sqlite3* db_;
    std::unique_ptr<sqlite3_stmt, Finalize> statement_;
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
