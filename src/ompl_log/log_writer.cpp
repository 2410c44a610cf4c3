// writeLog: one experiment as an OMPL 1.5.2 log (spec 1.2), written so that
// ompl_benchmark_statistics reads back exactly the rows of this database.

#include <sqlite3.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "bench_mpi/ompl_log.hpp"
#include "insert_thread.hpp"
#include "log_grammar.hpp"
#include "results/log_text.hpp"
#include "results/property_column.hpp"
#include "results/schema.hpp"
#include "results/store_access.hpp"
#include "results/stored_values.hpp"

namespace bench_mpi::ompl_log {
namespace {

std::string shortestReal(double value) {
    char buffer[64];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}

// A number the reader parses with Python's float() (time limit, memory limit, total time).
// float() rounds correctly and accepts "inf" and "nan", so the shortest form is exact; NULL is
// a NaN the database could not hold.
std::string preambleNumber(const sqlite::Statement& row, int column) {
    switch (row.columnType(column)) {
        case SQLITE_NULL:
            return "nan";
        case SQLITE_INTEGER:
            return std::to_string(row.columnInt(column));
        default:
            return shortestReal(row.columnDouble(column));
    }
}

// A real to be written into a piece of log text.
struct PendingReal {
    std::size_t offset = 0;  // in the text
    double value = 0;
};

// Stored reals are written as the shortest text that SQLite converts back to the same double.
// SQLite 3.40's text-to-real conversion is not correctly rounded, so for about one double in
// 10^4 with 16-17 significant digits the shortest form reads back one ulp off; 17 digits then
// always reads back exactly (checked on three million random doubles above 1e-280). SQLite
// itself says how it reads each text back, kBatch texts to a statement (one statement per
// value made the writer slower than the reader).
class RealTexts {
  public:
    explicit RealTexts(sqlite3* db) : db_(db) {}

    // `text` with the text of each of `reals` (in order) inserted at its offset.
    std::string insertedInto(const std::string& text, const std::vector<PendingReal>& reals) {
        std::string result;
        result.reserve(text.size() + reals.size() * kDigits / 2);
        std::size_t copied = 0;
        for (std::size_t first = 0; first < reals.size(); first += kBatch) {
            const std::size_t count = std::min(kBatch, reals.size() - first);
            sqlite::Statement& statement = readBack(count);
            char shortest[kBatch][kDigits];
            std::size_t lengths[kBatch];
            for (std::size_t i = 0; i < count; ++i) {
                const auto end =
                    std::to_chars(shortest[i], shortest[i] + kDigits, reals[first + i].value).ptr;
                lengths[i] = static_cast<std::size_t>(end - shortest[i]);
                statement.bindView(static_cast<int>(i) + 1,
                                   std::string_view(shortest[i], lengths[i]));
            }
            statement.step();
            for (std::size_t i = 0; i < count; ++i) {
                const PendingReal& real = reals[first + i];
                result.append(text, copied, real.offset - copied);
                copied = real.offset;
                if (statement.columnDouble(static_cast<int>(i)) == real.value) {
                    result.append(shortest[i], lengths[i]);
                    continue;
                }
                char exact[kDigits];
                const auto end = std::to_chars(exact, exact + kDigits, real.value,
                                               std::chars_format::scientific, 16)
                                     .ptr;
                result.append(exact, end);
            }
            statement.restart();
        }
        return result.append(text, copied, std::string::npos);
    }

  private:
    static constexpr std::size_t kBatch = 64;
    static constexpr std::size_t kDigits = 32;  // room for any double's text

    // The statement that reads `count` texts as reals.
    sqlite::Statement& readBack(std::size_t count) {
        if (statements_.size() < count) statements_.resize(count);
        auto& statement = statements_[count - 1];
        if (!statement) {
            std::string sql = "SELECT CAST(?1 AS REAL)";
            for (std::size_t i = 2; i <= count; ++i)
                sql += ", CAST(?" + std::to_string(i) + " AS REAL)";
            statement = std::make_unique<sqlite::Statement>(db_, sql);
        }
        return *statement;
    }

    sqlite3* db_;
    std::vector<std::unique_ptr<sqlite::Statement>> statements_;  // [n - 1] reads n texts
};

// The log's text, gathered in a buffer, in which stored values are written so that the reader,
// binding the text into a column of the same type, stores the same value: integers in
// decimal, text verbatim, NULL as nothing, reals as the shortest text that reads back exactly
// (RealTexts). Each full buffer goes to a thread of its own, which writes its reals into it
// (asking SQLite on a connection of its own) and writes the text out, while this one reads on:
// the two take two cores instead of one after the other.
class LogOutput {
  public:
    LogOutput(sqlite3* db, std::ostream& out)
        : out_(out), realTexts_(db), writerRealTexts_(writerDatabase_.handle()) {}

    LogOutput& operator<<(std::string_view text) {
        buffer_.append(text);
        return *this;
    }
    LogOutput& operator<<(char c) {
        buffer_.push_back(c);
        return *this;
    }
    template <class Integer, std::enable_if_t<std::is_integral_v<Integer>, int> = 0>
    LogOutput& operator<<(Integer value) {
        char text[24];
        buffer_.append(text, std::to_chars(text, text + sizeof text, value).ptr);
        return *this;
    }

    // A line of the log's grammar with its value.
    template <class Value>
    void write(const LogLine& line, const Value& value) {
        *this << line.before << value << line.after << '\n';
    }

    // Column `column` of `row`, as the reader stores it back. Read as one sqlite3_value: each
    // sqlite3_column_* call takes the connection's mutex, a value's accessors do not (safe, as
    // no other thread uses the connection meanwhile).
    void value(const sqlite::Statement& row, int column) {
        sqlite3_value* stored = row.columnValue(column);
        switch (sqlite3_value_type(stored)) {
            case SQLITE_NULL:
                break;
            case SQLITE_INTEGER:
                *this << sqlite3_value_int64(stored);
                break;
            case SQLITE_FLOAT:
                real(sqlite3_value_double(stored));
                break;
            default: {
                const auto* text = reinterpret_cast<const char*>(sqlite3_value_text(stored));
                if (text)
                    buffer_.append(text, static_cast<std::size_t>(sqlite3_value_bytes(stored)));
            }
        }
        if (!holding_ && buffer_.size() >= kFlushBytes) flush();
    }

    // The text value() writes, for a caller that looks at it before it writes it.
    std::string valueText(const sqlite::Statement& row, int column) {
        flush();
        value(row, column);
        std::string text = realTexts_.insertedInto(buffer_, reals_);
        buffer_.clear();
        reals_.clear();
        return text;
    }

    // While a mark is held, nothing is written, so that undo() can take back what was appended
    // after it.
    struct Mark {
        std::size_t bytes = 0;
        std::size_t reals = 0;
    };
    Mark mark() {
        holding_ = true;
        return {buffer_.size(), reals_.size()};
    }
    void undo(const Mark& mark) {
        buffer_.resize(mark.bytes);
        reals_.resize(mark.reals);
    }
    void release() {
        holding_ = false;
        if (buffer_.size() >= kFlushBytes) flush();
    }

    // Writes everything appended so far; rethrows what the writing thread threw.
    void finish() {
        flush();
        writer_.idle();
    }

  private:
    static constexpr std::size_t kFlushBytes = 1 << 20;

    void real(double value) {
        // "inf" reads back as NULL; an overflowing literal reads back as infinity.
        if (std::isinf(value)) {
            buffer_.append(value > 0 ? "1e999" : "-1e999");
            return;
        }
        reals_.push_back({buffer_.size(), value});  // its text is the writing thread's work
    }

    // Hands the buffer to the writing thread; the buffer starts over.
    void flush() {
        if (buffer_.empty() && reals_.empty()) return;
        writer_.post([this, text = std::move(buffer_), reals = std::move(reals_)] {
            const std::string written = writerRealTexts_.insertedInto(text, reals);
            out_.write(written.data(), static_cast<std::streamsize>(written.size()));
        });
        buffer_ = std::string();
        buffer_.reserve(kFlushBytes + kFlushBytes / 8);
        reals_ = std::vector<PendingReal>();
    }

    std::ostream& out_;  // written only by writer_'s thread
    std::string buffer_;
    std::vector<PendingReal> reals_;  // the reals still to be written into buffer_, in order
    bool holding_ = false;
    RealTexts realTexts_;  // this thread's, on the store's connection
    // An in-memory database of the writer's own, for a thread that only asks SQLite to
    // convert: only that thread uses it (no connection mutex on every bind and column call).
    sqlite::Database writerDatabase_ = sqlite::Database::inMemory();
    RealTexts writerRealTexts_;
    InsertThread writer_;  // last: stopped before what it uses goes
};

// One property column of a planner block: the name the header lists and the table column.
struct LogColumn {
    std::string header;
    std::string tableColumn;
};

// The columns a planner used in an experiment (recorded in bench_planner_properties), one per
// table column even if several spellings of a name mapped to it, sorted by header name as
// OMPL sorts them.
std::vector<LogColumn> plannerColumns(sqlite3* db, std::int64_t experimentId,
                                      std::int64_t plannerId, const std::string& kind,
                                      const std::string& table) {
    std::map<std::string, sqlite::TableColumn> tableByKey;
    for (auto& column : sqlite::tableColumns(db, table))
        tableByKey.emplace(results::columnKey(column.name), column);

    sqlite::Statement names(db,
                            "SELECT name FROM bench_planner_properties WHERE experimentid = ? AND "
                            "plannerid = ? AND kind = ? ORDER BY name");
    names.bind(1, experimentId).bind(2, plannerId).bind(3, kind);
    std::map<std::string, LogColumn> byKey;
    while (names.step()) {
        const auto name = names.columnText(0);
        try {
            const auto property = results::propertyColumn(name);
            const auto key = results::columnKey(property.column);
            if (byKey.count(key)) continue;
            const auto& column = tableByKey.at(key);
            byKey.emplace(
                key, LogColumn{results::logPropertyName(property, column.name, column.declaredType),
                               column.name});
        } catch (const std::exception&) {
            throw StoreError(std::string(sqlite3_db_filename(db, "main")) + ": property '" + name +
                             "' of planner config " + std::to_string(plannerId) +
                             " has no column in " + table);
        }
    }
    std::vector<LogColumn> columns;
    for (auto& entry : byKey) columns.push_back(std::move(entry.second));
    std::sort(columns.begin(), columns.end(),
              [](const LogColumn& a, const LogColumn& b) { return a.header < b.header; });
    return columns;
}

std::string selectColumns(const std::vector<LogColumn>& columns) {
    std::string list;
    for (const auto& column : columns) list += ", " + sqlite::quotedIdentifier(column.tableColumn);
    return list;
}

void writeHeader(LogOutput& out, const std::vector<LogColumn>& columns) {
    for (const auto& column : columns) out << column.header << '\n';
}

// The experiment's values of the columns after the fixed ones (from the experiment properties
// of an imported log or a merged database), as "name TYPE = value" lines sorted by name, as
// OMPL writes them. A column the reader would not map back to itself (a space or '-' in its
// name, no plain type word) is left out, as is a value the line cannot carry (NULL, or empty:
// the reader strips the line).
void writeExperimentProperties(sqlite3* db, std::int64_t experimentId, LogOutput& out) {
    std::map<std::string, std::string> typeByName;
    for (auto& column : results::experimentPropertyColumns(db))
        if (column.name.find_first_of(" -") == std::string::npos &&
            results::isColumnType(column.declaredType))
            typeByName.emplace(column.name, column.declaredType);
    std::vector<std::string> lines;
    for (const auto& [name, type] : typeByName) {
        sqlite::Statement value(
            db, "SELECT " + sqlite::quotedIdentifier(name) + " FROM experiments WHERE id = ?");
        value.bind(1, experimentId).step();
        const auto valueText = results::oneLineField(out.valueText(value, 0));
        if (!valueText.empty()) lines.push_back(experimentPropertyLine(name, type, valueText));
    }
    out.write(line::experimentProperties, lines.size());
    for (const auto& line : lines) out << line << '\n';
}

void writeEnums(sqlite3* db, LogOutput& out) {
    sqlite::Statement names(db, "SELECT DISTINCT name FROM enums ORDER BY name <> 'status', name");
    std::vector<std::string> enumNames;
    while (names.step()) enumNames.push_back(names.columnText(0));
    out.write(line::enumCount, enumNames.size());
    sqlite::Statement values(db, "SELECT description FROM enums WHERE name = ? ORDER BY value");
    for (const auto& name : enumNames) {
        out << name;
        values.restartUnbound().bind(1, name);
        while (values.step()) out << line::enumSeparator << values.columnView(0);
        out << '\n';
    }
}

// The settings text is each "key = value\n" followed by ';' (PlannerRecord::settings()).
void writeCommonProperties(const std::string& settings, LogOutput& out) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    for (auto end = settings.find("\n;"); end != std::string::npos;
         start = end + 2, end = settings.find("\n;", start))
        lines.push_back(settings.substr(start, end - start));
    if (start < settings.size()) lines.push_back(settings.substr(start));
    out.write(line::commonProperties, lines.size());
    for (const auto& line : lines) out << line << '\n';
}

// The runs of one planner configuration in an experiment.
struct PlannerRuns {
    std::int64_t plannerId = 0;
    std::int64_t count = 0;
    std::int64_t firstRunId = 0, lastRunId = 0;  // bounds of their runs.id
};

void writeSample(const sqlite::Statement& sample, std::size_t columns, LogOutput& out) {
    for (std::size_t i = 1; i <= columns; ++i) {
        out.value(sample, static_cast<int>(i));
        out << line::progressValueEnd;
    }
    out << line::progressSampleEnd;
}

// Each run's samples in the order they were stored (rowid). They are read through the progress
// table's index, in time order, which is nearly always the same; SQLite would otherwise sort
// each run's few rows in a temporary b-tree. A run whose samples are not stored in time order
// is written again in rowid order.
void writeProgress(sqlite3* db, const std::vector<std::int64_t>& runIds,
                   const std::vector<LogColumn>& columns, LogOutput& out) {
    const auto list = selectColumns(columns);
    sqlite::Statement inTimeOrder(db, "SELECT rowid" + list + " FROM progress WHERE runid = ?");
    sqlite::Statement inRowidOrder(
        db, "SELECT rowid" + list + " FROM progress WHERE runid = ? ORDER BY rowid");
    for (auto runId : runIds) {
        inTimeOrder.restart().bind(1, runId);
        const auto start = out.mark();
        std::int64_t previous = std::numeric_limits<std::int64_t>::min();
        bool stored = true;  // in time order
        while (stored && inTimeOrder.step()) {
            stored = inTimeOrder.columnInt(0) > previous;
            previous = inTimeOrder.columnInt(0);
            if (stored) writeSample(inTimeOrder, columns.size(), out);
        }
        if (!stored) {
            out.undo(start);
            inRowidOrder.restartUnbound().bind(1, runId);
            while (inRowidOrder.step()) writeSample(inRowidOrder, columns.size(), out);
        }
        out.release();
        out << '\n';
    }
}

void writePlannerBlock(sqlite3* db, std::int64_t experimentId, const PlannerRuns& planner,
                       const std::string& runOrder, LogOutput& out) {
    sqlite::Statement config(db, "SELECT name, settings FROM plannerConfigs WHERE id = ?");
    config.bind(1, planner.plannerId);
    if (!config.step())
        sqlite::throwStoreError(db, "no planner config " + std::to_string(planner.plannerId));
    out << config.columnText(0) << '\n';
    writeCommonProperties(config.columnText(1), out);
    config.restartUnbound();

    const auto runColumns = plannerColumns(db, experimentId, planner.plannerId, "run", "runs");
    out.write(line::runProperties, runColumns.size());
    writeHeader(out, runColumns);
    out.write(line::runs, planner.count);

    // The id bounds let SQLite read only the rows between them (all of them, if the planners'
    // runs are interleaved).
    sqlite::Statement runs(
        db, "SELECT id" + selectColumns(runColumns) +
                " FROM runs WHERE experimentid = ? AND plannerid = ? AND id BETWEEN ? "
                "AND ? ORDER BY " +
                runOrder);
    runs.bind(1, experimentId)
        .bind(2, planner.plannerId)
        .bind(3, planner.firstRunId)
        .bind(4, planner.lastRunId);
    std::vector<std::int64_t> runIds;
    while (runs.step()) {
        runIds.push_back(runs.columnInt(0));
        for (std::size_t i = 0; i < runColumns.size(); ++i) {
            out.value(runs, static_cast<int>(i) + 1);
            out << line::runValueEnd;
        }
        out << '\n';
    }

    const auto progressColumns =
        plannerColumns(db, experimentId, planner.plannerId, "progress", "progress");
    if (!progressColumns.empty()) {
        out.write(line::progressProperties, progressColumns.size());
        writeHeader(out, progressColumns);
        out.write(line::runs, runIds.size());
        writeProgress(db, runIds, progressColumns, out);
    }
    out << line::plannerEnd << '\n';
}

}  // namespace

}  // namespace bench_mpi::ompl_log

namespace bench_mpi {

void writeLog(const ResultStore& store, std::int64_t experimentId, std::ostream& stream) {
    using namespace ompl_log;
    sqlite3* const db = results::StoreAccess::db(store);
    const sqlite::ReadTransaction transaction(db);
    LogOutput out(db, stream);
    sqlite::Statement experiment(
        db,
        "SELECT name, totaltime, timelimit, memorylimit, runcount, version, "
        "hostname, cpuinfo, date, seed, setup FROM experiments WHERE id = ?");
    experiment.bind(1, experimentId);
    if (!experiment.step())
        throw StoreError(store.file().string() + ": no experiment with id " +
                         std::to_string(experimentId));

    // The store keeps these fields as the log needs them (see storedExperiment), and the
    // version as "OMPL <v>", which the reader rebuilds from "OMPL version <v>".
    auto version = experiment.columnView(5);
    if (version.substr(0, 5) == "OMPL ") version.remove_prefix(5);
    out.write(line::version, version);
    out.write(line::experiment, experiment.columnView(0));
    writeExperimentProperties(db, experimentId, out);
    out.write(line::host, experiment.columnView(6));
    out << line::date.before;
    out.value(experiment, 8);
    out << line::date.after << '\n';
    for (const int block : {10, 7})  // setup, then CPU
        out << line::blockStart << '\n' << experiment.columnView(block) << line::blockEnd << '\n';
    out.write(line::seed, experiment.columnView(9));
    out.write(line::timeLimit, preambleNumber(experiment, 2));
    out.write(line::memoryLimit, preambleNumber(experiment, 3));
    out.write(line::runCount, experiment.columnInt(4));
    out.write(line::totalTime, preambleNumber(experiment, 1));
    experiment.restartUnbound();
    writeEnums(db, out);

    // Runs in task order when bench_mpi recorded task ids, else in the order they arrived.
    std::string runOrder = "id";
    for (const auto& column : sqlite::tableColumns(db, "runs"))
        if (results::columnKey(column.name) == "task_id")
            runOrder = sqlite::quotedIdentifier(column.name) + ", id";

    // Every planner's count and id bounds in one pass over the runs.
    sqlite::Statement planners(
        db,
        "SELECT plannerid, COUNT(*), MIN(id), MAX(id) FROM runs WHERE experimentid "
        "= ? GROUP BY plannerid ORDER BY plannerid");
    planners.bind(1, experimentId);
    std::vector<PlannerRuns> plannerRuns;
    while (planners.step())
        plannerRuns.push_back({planners.columnInt(0), planners.columnInt(1), planners.columnInt(2),
                               planners.columnInt(3)});
    out.write(line::plannerCount, plannerRuns.size());
    for (const PlannerRuns& planner : plannerRuns)
        writePlannerBlock(db, experimentId, planner, runOrder, out);
    out.finish();
    if (!stream)
        throw StoreError(store.file().string() + ": cannot write the log of experiment " +
                         std::to_string(experimentId));
}

}  // namespace bench_mpi
