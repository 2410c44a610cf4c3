#pragma once
// Inserting the runs (and progress samples) of one planner configuration in one experiment
// that all have the same properties: one run a worker sent, or a planner block of a log. The
// columns are added, the names recorded in bench_planner_properties and the INSERTs prepared
// once; each row then costs its bindings. Inside the caller's transaction.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "property_column.hpp"
#include "store_tables.hpp"
#include "stored_values.hpp"

namespace bench_mpi::results {

// A value ready to be bound: NULL, an integer, or text.
struct BoundValue {
    enum class Kind : unsigned char { Null, Integer, Text };
    Kind kind = Kind::Null;
    std::int64_t integer = 0;
    std::string_view text;
};

// The INSERTs of 1 to maxRows rows into some columns of a table, each prepared when first used:
// one statement per few rows, not one per row, is what makes a log's many rows cheap.
class MultiRowInsert {
  public:
    MultiRowInsert(StoreTables& tables, std::string verb, std::string table,
                   std::vector<std::string> columns, std::size_t maxRows);
    // A value of column `column` as the log has it (nullopt: NULL). A canonical integer is
    // bound as a number where the column's affinity stores the two alike, which spares SQLite
    // converting the text; anything else as the text the script binds.
    BoundValue prepare(std::size_t column, std::optional<std::string_view> value) const;
    // Inserts `rows` rows: each is `keys` (the first columns), then its values, which follow
    // the previous row's.
    void insert(std::size_t rows, const std::vector<std::int64_t>& keys, const BoundValue* values);

  private:
    sqlite::Statement& statement(std::size_t rows);  // restarted, for `rows` rows

    StoreTables& tables_;
    std::string verb_, table_;
    std::vector<std::string> columns_;
    std::vector<bool> integersAsNumbers_;  // per column: its affinity is not BLOB
    std::vector<sqlite::Statement*> byRows_;
    std::vector<BoundValue> statementValues_;  // one statement's, keys included
};

// The rows of one planner configuration's properties in one experiment, in a table after its
// key columns. prepare() may run on another thread than insert(): it reads only what the
// constructor set.
class PropertyRows {
  public:
    // Property `property`'s value as the log has it, through the table's rule ('', nan and
    // inf are NULL; see storedRunValue, storedProgressValue); its text may be in `rewritten`.
    BoundValue prepare(std::size_t property, std::string_view value, std::string& rewritten) const;

  protected:
    // What tells the tables apart: their key columns, their values' rule, the name their
    // properties are recorded by in bench_planner_properties.
    struct Table {
        const char* verb;
        const char* name;
        std::vector<std::string> keys;
        StoredText rule;
        const char* kind;
        std::size_t rowsPerInsert;
    };
    PropertyRows(StoreTables& tables, const Table& table, std::int64_t experimentId,
                 std::int64_t plannerId, const PropertyList& properties);

    MultiRowInsert insert_;

  private:
    std::size_t keyCount_;
    StoredText rule_;
};

class RunRows : public PropertyRows {
  public:
    // Runs inserted per statement (27 parameters each for OMPL's 25 properties, far below
    // SQLite's limit of 32766).
    static constexpr std::size_t runsPerInsert = 32;

    RunRows(StoreTables& tables, std::int64_t experimentId, std::int64_t plannerId,
            const PropertyList& properties);
    // `count` runs of prepared values, one value per property in the list's order, one run
    // after the other. Returns the runs.id of the first: the others follow it (AUTOINCREMENT,
    // in one transaction).
    std::int64_t insert(std::size_t count, const BoundValue* values);

  private:
    sqlite3* db_;
    std::int64_t experimentId_, plannerId_;
};

class ProgressRows : public PropertyRows {
  public:
    static constexpr std::size_t samplesPerInsert = 64;

    ProgressRows(StoreTables& tables, std::int64_t experimentId, std::int64_t plannerId,
                 const PropertyList& properties);
    // `samples` samples of one run: one prepared value per property for each sample, one
    // sample after the other. A sample whose time the run already has is skipped, as the
    // script skips it.
    void insert(std::int64_t runId, std::size_t samples, const BoundValue* values);
};

}  // namespace bench_mpi::results
