#include "run_rows.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>

#include "stored_values.hpp"

namespace bench_mpi::results {

namespace {

// Each property's column (added if the table lacks it) after `keys`; the property names are
// recorded for the planner as `kind`.
std::vector<std::string> insertColumns(StoreTables& tables, const std::string& table,
                                       std::vector<std::string> keys, std::int64_t experimentId,
                                       std::int64_t plannerId, const std::string& kind,
                                       const PropertyList& properties) {
    for (std::size_t i = 0; i < properties.size(); ++i) {
        const auto& property = properties.columns()[i];
        keys.push_back(tables.findOrAddColumn(table, property.column, property.type));
        tables.recordPlannerProperty(experimentId, plannerId, kind, properties.names()[i]);
    }
    return keys;
}

// SQLite's affinity rules (datatype3.html, 3.1): BLOB only for a type naming no INT, CHAR, CLOB
// or TEXT and naming BLOB or nothing. A column of any other affinity stores the integer 12
// and the text '12' alike; BLOB keeps the text.
bool hasBlobAffinity(std::string type) {
    for (char& c : type) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const auto names = [&type](const char* word) { return type.find(word) != std::string::npos; };
    if (names("INT") || names("CHAR") || names("CLOB") || names("TEXT")) return false;
    return type.empty() || names("BLOB");
}

// "0", or at most 18 digits not starting with 0, after an optional '-': the texts SQLite reads
// as exactly that integer (so not "007", "-0", "+1" or " 1").
std::optional<std::int64_t> canonicalInteger(std::string_view text) {
    const bool negative = !text.empty() && text[0] == '-';
    if (negative) text.remove_prefix(1);
    if (text.empty() || text.size() > 18 || (text[0] == '0' && (text.size() > 1 || negative)))
        return std::nullopt;
    std::int64_t value = 0;
    for (const char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        value = value * 10 + (c - '0');
    }
    return negative ? -value : value;
}

}  // namespace

MultiRowInsert::MultiRowInsert(StoreTables& tables, std::string verb, std::string table,
                               std::vector<std::string> columns, std::size_t maxRows)
    : tables_(tables),
      verb_(std::move(verb)),
      table_(std::move(table)),
      columns_(std::move(columns)),
      byRows_(maxRows + 1, nullptr) {
    for (const auto& column : columns_)
        integersAsNumbers_.push_back(!hasBlobAffinity(tables_.declaredType(table_, column)));
}

sqlite::Statement& MultiRowInsert::statement(std::size_t rows) {
    if (!byRows_[rows]) {
        // Rows of one VALUES list are inserted in order, each on its own.
        std::string sql = insertSql(verb_, table_, columns_);
        const auto row = sql.substr(sql.rfind(" ("));
        for (std::size_t i = 1; i < rows; ++i) sql += "," + row;
        byRows_[rows] = &tables_.statement(sql);
    }
    return byRows_[rows]->restart();
}

BoundValue MultiRowInsert::prepare(std::size_t column,
                                   std::optional<std::string_view> value) const {
    BoundValue bound;
    if (!value) return bound;
    if (integersAsNumbers_[column])
        if (const auto integer = canonicalInteger(*value)) {
            bound.kind = BoundValue::Kind::Integer;
            bound.integer = *integer;
            return bound;
        }
    bound.kind = BoundValue::Kind::Text;
    bound.text = *value;
    return bound;
}

void MultiRowInsert::insert(std::size_t rows, const std::vector<std::int64_t>& keys,
                            const BoundValue* values) {
    const std::size_t width = columns_.size() - keys.size();  // values per row
    for (std::size_t first = 0; first < rows; first += byRows_.size() - 1) {
        const std::size_t count = std::min(byRows_.size() - 1, rows - first);
        statementValues_.clear();
        for (std::size_t row = first; row < first + count; ++row) {
            for (const auto key : keys)
                statementValues_.push_back({BoundValue::Kind::Integer, key, {}});
            statementValues_.insert(statementValues_.end(), values + row * width,
                                    values + (row + 1) * width);
        }
        auto& insert = statement(count);
        int parameter = 0;
        for (const auto& value : statementValues_) {
            ++parameter;
            switch (value.kind) {
                case BoundValue::Kind::Null:
                    insert.bindView(parameter, std::nullopt);
                    break;
                case BoundValue::Kind::Integer:
                    insert.bind(parameter, value.integer);
                    break;
                case BoundValue::Kind::Text:
                    insert.bindView(parameter, value.text);
                    break;
            }
        }
        insert.run();
    }
}

PropertyRows::PropertyRows(StoreTables& tables, const Table& table, std::int64_t experimentId,
                           std::int64_t plannerId, const PropertyList& properties)
    : insert_(tables, table.verb, table.name,
              insertColumns(tables, table.name, table.keys, experimentId, plannerId, table.kind,
                            properties),
              table.rowsPerInsert),
      keyCount_(table.keys.size()),
      rule_(table.rule) {}

BoundValue PropertyRows::prepare(std::size_t property, std::string_view value,
                                 std::string& rewritten) const {
    return insert_.prepare(property + keyCount_, rule_(value, rewritten));
}

RunRows::RunRows(StoreTables& tables, std::int64_t experimentId, std::int64_t plannerId,
                 const PropertyList& properties)
    : PropertyRows(
          tables,
          {"INSERT", "runs", {"experimentid", "plannerid"}, storedRunValue, "run", runsPerInsert},
          experimentId, plannerId, properties),
      db_(tables.db()),
      experimentId_(experimentId),
      plannerId_(plannerId) {}

std::int64_t RunRows::insert(std::size_t count, const BoundValue* values) {
    insert_.insert(count, {experimentId_, plannerId_}, values);
    return sqlite3_last_insert_rowid(db_) - static_cast<std::int64_t>(count) + 1;
}

// A repeated (runid, time) is skipped, as the script skips it: the primary key is the only
// constraint of progress that OR IGNORE can meet.
ProgressRows::ProgressRows(StoreTables& tables, std::int64_t experimentId, std::int64_t plannerId,
                           const PropertyList& properties)
    : PropertyRows(tables,
                   {"INSERT OR IGNORE",
                    "progress",
                    {"runid"},
                    storedProgressValue,
                    "progress",
                    samplesPerInsert},
                   experimentId, plannerId, properties) {}

void ProgressRows::insert(std::int64_t runId, std::size_t samples, const BoundValue* values) {
    insert_.insert(samples, {runId}, values);
}

}  // namespace bench_mpi::results
