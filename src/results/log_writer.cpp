// ResultStore::writeLog: one experiment as an OMPL 1.5.2 log (spec 1.2), written so that
// ompl_benchmark_statistics reads back exactly the rows of this database.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include "bench_mpi/results.hpp"
#include "log_text.hpp"
#include "property_column.hpp"
#include "schema.hpp"
#include "sqlite_statement.hpp"

namespace bench_mpi {

using detail::quoted;
using detail::Statement;

namespace {

std::string shortestReal(double value) {
    char buffer[64];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}

// A number the reader parses with Python's float() (time limit, memory limit, total time).
// float() rounds correctly and accepts "inf" and "nan", so the shortest form is exact; NULL is
// a NaN the database could not hold.
std::string preambleNumber(const Statement& row, int column) {
    switch (row.columnType(column)) {
        case SQLITE_NULL:
            return "nan";
        case SQLITE_INTEGER:
            return std::to_string(row.columnInt(column));
        default:
            return shortestReal(row.columnDouble(column));
    }
}

// Formats a stored value so that the reader, binding the text into a column of the same type,
// stores the same value: integers in decimal, text verbatim, NULL as nothing, reals as the
// shortest text that SQLite converts back to the same double. SQLite 3.40's text-to-real
// conversion is not correctly rounded, so for about one double in 10^4 with 16-17 significant
// digits the shortest form reads back one ulp off; 17 digits then always reads back exactly
// (checked on three million random doubles above 1e-280).
class StoredValueText {
  public:
    explicit StoredValueText(sqlite3* db) : readReal_(db, "SELECT CAST(? AS REAL)") {}

    std::string operator()(const Statement& row, int column) {
        switch (row.columnType(column)) {
            case SQLITE_NULL:
                return {};
            case SQLITE_INTEGER:
                return std::to_string(row.columnInt(column));
            case SQLITE_FLOAT:
                return real(row.columnDouble(column));
            default:
                return row.columnText(column);
        }
    }

  private:
    std::string real(double value) {
        // "inf" reads back as NULL; an overflowing literal reads back as infinity.
        if (std::isinf(value)) return value > 0 ? "1e999" : "-1e999";
        auto text = shortestReal(value);
        readReal_.reset().bind(1, text);
        readReal_.step();
        const bool exact = readReal_.columnDouble(0) == value;
        readReal_.reset();
        if (exact) return text;
        char buffer[64];
        const auto end =
            std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific, 16)
                .ptr;
        return std::string(buffer, end);
    }

    Statement readReal_;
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
    std::map<std::string, detail::TableColumn> tableByKey;
    for (auto& column : detail::tableColumns(db, table))
        tableByKey.emplace(detail::columnKey(column.name), column);

    Statement names(db,
                    "SELECT name FROM bench_planner_properties WHERE experimentid = ? AND "
                    "plannerid = ? AND kind = ? ORDER BY name");
    names.bind(1, experimentId).bind(2, plannerId).bind(3, kind);
    std::map<std::string, LogColumn> byKey;
    while (names.step()) {
        const auto name = names.columnText(0);
        try {
            const auto property = detail::propertyColumn(name);
            const auto key = detail::columnKey(property.column);
            if (byKey.count(key)) continue;
            const auto& column = tableByKey.at(key);
            byKey.emplace(
                key, LogColumn{detail::logPropertyName(property, column.name, column.declaredType),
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
    for (const auto& column : columns) list += ", " + quoted(column.tableColumn);
    return list;
}

void writeHeader(std::ostream& out, const std::vector<LogColumn>& columns) {
    for (const auto& column : columns) out << column.header << '\n';
}

// The experiment's values of the columns after the fixed ones (from the experiment properties
// of an imported log or a merged database), as "name TYPE = value" lines sorted by name, as
// OMPL writes them. A column the reader would not map back to itself (a space or '-' in its
// name, no plain type word) is left out, as is a value the line cannot carry (NULL, or empty:
// the reader strips the line).
void writeExperimentProperties(sqlite3* db, std::int64_t experimentId, StoredValueText& text,
                               std::ostream& out) {
    std::map<std::string, std::string> typeByName;
    const auto& fixed = detail::experimentValueColumns();
    for (auto& column : detail::tableColumns(db, "experiments")) {
        const auto key = detail::columnKey(column.name);
        if (key == "id" || std::find(fixed.begin(), fixed.end(), key) != fixed.end() ||
            column.name.find_first_of(" -") != std::string::npos ||
            !detail::isColumnType(column.declaredType))
            continue;
        typeByName.emplace(column.name, column.declaredType);
    }
    std::vector<std::string> lines;
    for (const auto& [name, type] : typeByName) {
        Statement value(db, "SELECT " + quoted(name) + " FROM experiments WHERE id = ?");
        value.bind(1, experimentId).step();
        const auto valueText = detail::oneLineField(text(value, 0));
        if (!valueText.empty()) lines.push_back(name + " " + type + " = " + valueText);
    }
    out << lines.size() << " experiment properties\n";
    for (const auto& line : lines) out << line << '\n';
}

void writeEnums(sqlite3* db, std::ostream& out) {
    Statement names(db, "SELECT DISTINCT name FROM enums ORDER BY name <> 'status', name");
    std::vector<std::string> enumNames;
    while (names.step()) enumNames.push_back(names.columnText(0));
    out << enumNames.size() << " enum type\n";
    Statement values(db, "SELECT description FROM enums WHERE name = ? ORDER BY value");
    for (const auto& name : enumNames) {
        out << name;
        values.reset().bind(1, name);
        while (values.step()) out << '|' << values.columnText(0);
        out << '\n';
    }
}

// The settings text is each "key = value\n" followed by ';' (PlannerRecord::settings()).
void writeCommonProperties(const std::string& settings, std::ostream& out) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    for (auto end = settings.find("\n;"); end != std::string::npos;
         start = end + 2, end = settings.find("\n;", start))
        lines.push_back(settings.substr(start, end - start));
    if (start < settings.size()) lines.push_back(settings.substr(start));
    out << lines.size() << " common properties\n";
    for (const auto& line : lines) out << line << '\n';
}

void writePlannerBlock(sqlite3* db, std::int64_t experimentId, std::int64_t plannerId,
                       const std::string& runOrder, StoredValueText& text, std::ostream& out) {
    Statement config(db, "SELECT name, settings FROM plannerConfigs WHERE id = ?");
    config.bind(1, plannerId);
    if (!config.step())
        detail::throwStoreError(db, "no planner config " + std::to_string(plannerId));
    out << config.columnText(0) << '\n';
    writeCommonProperties(config.columnText(1), out);
    config.reset();

    const auto runColumns = plannerColumns(db, experimentId, plannerId, "run", "runs");
    out << runColumns.size() << " properties for each run\n";
    writeHeader(out, runColumns);
    Statement count(db, "SELECT COUNT(*) FROM runs WHERE experimentid = ? AND plannerid = ?");
    count.bind(1, experimentId).bind(2, plannerId).step();
    out << count.columnInt(0) << " runs\n";
    count.reset();

    Statement runs(db, "SELECT id" + selectColumns(runColumns) +
                           " FROM runs WHERE experimentid = ? AND plannerid = ? ORDER BY " +
                           runOrder);
    runs.bind(1, experimentId).bind(2, plannerId);
    std::vector<std::int64_t> runIds;
    while (runs.step()) {
        runIds.push_back(runs.columnInt(0));
        for (std::size_t i = 0; i < runColumns.size(); ++i)
            out << text(runs, static_cast<int>(i) + 1) << "; ";
        out << '\n';
    }

    const auto progressColumns =
        plannerColumns(db, experimentId, plannerId, "progress", "progress");
    if (!progressColumns.empty()) {
        out << progressColumns.size() << " progress properties for each run\n";
        writeHeader(out, progressColumns);
        out << runIds.size() << " runs\n";
        auto list = selectColumns(progressColumns);
        list.erase(0, 2);  // no id column to follow
        Statement samples(db, "SELECT " + list + " FROM progress WHERE runid = ? ORDER BY rowid");
        for (auto runId : runIds) {
            samples.reset().bind(1, runId);
            while (samples.step()) {
                for (std::size_t i = 0; i < progressColumns.size(); ++i)
                    out << text(samples, static_cast<int>(i)) << ',';
                out << ';';
            }
            out << '\n';
        }
    }
    out << ".\n";
}

}  // namespace

void ResultStore::writeLog(std::int64_t experimentId, std::ostream& out) const {
    Statement experiment(db_,
                         "SELECT name, totaltime, timelimit, memorylimit, runcount, version, "
                         "hostname, cpuinfo, date, seed, setup FROM experiments WHERE id = ?");
    experiment.bind(1, experimentId);
    if (!experiment.step())
        throw StoreError(file_.string() + ": no experiment with id " +
                         std::to_string(experimentId));
    StoredValueText text(db_);

    // The store keeps these fields as the log needs them (see storedExperiment), and the
    // version as "OMPL <v>", which the reader rebuilds from "OMPL version <v>".
    auto version = experiment.columnText(5);
    if (version.rfind("OMPL ", 0) == 0) version.erase(0, 5);
    out << "OMPL version " << version << '\n';
    out << "Experiment " << experiment.columnText(0) << '\n';
    writeExperimentProperties(db_, experimentId, text, out);
    out << "Running on " << experiment.columnText(6) << '\n';
    out << "Starting at " << text(experiment, 8) << '\n';
    out << "<<<|\n" << experiment.columnText(10) << "|>>>\n";
    out << "<<<|\n" << experiment.columnText(7) << "|>>>\n";
    out << experiment.columnText(9) << " is the random seed\n";
    out << preambleNumber(experiment, 2) << " seconds per run\n";
    out << preambleNumber(experiment, 3) << " MB per run\n";
    out << experiment.columnInt(4) << " runs per planner\n";
    out << preambleNumber(experiment, 1) << " seconds spent to collect the data\n";
    experiment.reset();
    writeEnums(db_, out);

    // Runs in task order when bench_mpi recorded task ids, else in the order they arrived.
    std::string runOrder = "id";
    for (const auto& column : detail::tableColumns(db_, "runs"))
        if (detail::columnKey(column.name) == "task_id") runOrder = quoted(column.name) + ", id";

    Statement planners(
        db_, "SELECT DISTINCT plannerid FROM runs WHERE experimentid = ? ORDER BY plannerid");
    planners.bind(1, experimentId);
    std::vector<std::int64_t> plannerIds;
    while (planners.step()) plannerIds.push_back(planners.columnInt(0));
    out << plannerIds.size() << " planners\n";
    for (auto plannerId : plannerIds)
        writePlannerBlock(db_, experimentId, plannerId, runOrder, text, out);

    if (!out)
        throw StoreError(file_.string() + ": cannot write the log of experiment " +
                         std::to_string(experimentId));
}

}  // namespace bench_mpi
