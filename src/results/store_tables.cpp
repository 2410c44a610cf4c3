#include "store_tables.hpp"

#include <sqlite3.h>

#include <algorithm>

#include "bench_mpi/results.hpp"
#include "property_column.hpp"
#include "schema.hpp"

namespace bench_mpi::results {

sqlite::Statement& StoreTables::statement(const std::string& sql) {
    auto found = statements_.find(sql);
    if (found == statements_.end())
        found = statements_.emplace(sql, sqlite::Statement(db_, sql)).first;
    return found->second.restartUnbound();
}

std::map<std::string, sqlite::TableColumn>& StoreTables::columns(const std::string& table) {
    auto found = columnsByTable_.find(table);
    if (found == columnsByTable_.end()) {
        found = columnsByTable_.emplace(table, std::map<std::string, sqlite::TableColumn>()).first;
        for (auto& column : sqlite::tableColumns(db_, table))
            found->second.emplace(columnKey(column.name), std::move(column));
    }
    return found->second;
}

const std::string* StoreTables::findColumn(const std::string& table, const std::string& column) {
    const auto& known = columns(table);
    const auto found = known.find(columnKey(column));
    return found == known.end() ? nullptr : &found->second.name;
}

const std::string& StoreTables::findOrAddColumn(const std::string& table, const std::string& column,
                                                const std::string& type) {
    auto& known = columns(table);
    const auto key = columnKey(column);
    auto found = known.find(key);
    if (found == known.end()) {
        // The type goes into the SQL as it is: it must be one plain word.
        if (!type.empty() && !isColumnType(type))
            throw StoreError(std::string(sqlite3_db_filename(db_, "main")) +
                             ": cannot add column " + column + " to " + table + ": type '" + type +
                             "' is not one plain word that is not an SQL keyword");
        sqlite::execute(db_, "ALTER TABLE " + sqlite::quotedIdentifier(table) + " ADD COLUMN " +
                                 sqlite::quotedIdentifier(column) +
                                 (type.empty() ? "" : " " + type));
        found = known.emplace(key, sqlite::TableColumn{column, type}).first;
    }
    return found->second.name;
}

const std::string& StoreTables::declaredType(const std::string& table, const std::string& column) {
    return columns(table).at(columnKey(column)).declaredType;
}

std::int64_t StoreTables::findOrAddPlannerConfig(const std::string& name,
                                                 const std::optional<std::string>& settings) {
    auto& find = statement("SELECT id FROM plannerConfigs WHERE name = ? AND settings IS ?");
    find.bind(1, name).bind(2, settings);
    if (find.step()) {
        const auto id = find.columnInt(0);
        find.restartUnbound();
        return id;
    }
    statement("INSERT INTO plannerConfigs (name, settings) VALUES (?, ?)")
        .bind(1, name)
        .bind(2, settings)
        .run();
    return sqlite3_last_insert_rowid(db_);
}

bool StoreTables::hasEnum(const std::string& name) {
    auto& find = statement("SELECT 1 FROM enums WHERE name = ?");
    find.bind(1, name);
    const bool found = find.step();
    find.restartUnbound();
    return found;
}

void StoreTables::addEnum(const std::string& name, const std::vector<std::string>& descriptions) {
    if (hasEnum(name)) return;
    auto& insert = statement("INSERT INTO enums VALUES (?, ?, ?)");
    for (std::size_t value = 0; value < descriptions.size(); ++value)
        insert.restartUnbound()
            .bind(1, name)
            .bind(2, static_cast<std::int64_t>(value))
            .bind(3, descriptions[value])
            .run();
}

std::int64_t StoreTables::insertExperiment(const ExperimentRow& row) {
    const auto& fixed = experimentValueColumns();
    std::vector<const ExperimentProperty*> properties;
    for (const auto& property : row.properties) properties.push_back(&property);
    std::sort(properties.begin(), properties.end(),
              [](const auto* a, const auto* b) { return a->name < b->name; });
    std::set<std::string> keys;
    auto columns = fixed;
    for (const auto* property : properties) {
        const auto key = columnKey(property->name);
        if (key == "id" || std::find(fixed.begin(), fixed.end(), key) != fixed.end())
            throw RecordError(std::string(sqlite3_db_filename(db_, "main")) +
                              ": an experiment property cannot be named " + property->name +
                              ", a column of every experiment");
        if (!keys.insert(key).second)
            throw RecordError(std::string(sqlite3_db_filename(db_, "main")) +
                              ": two experiment properties name column " + property->name);
        columns.push_back(findOrAddColumn("experiments", property->name, property->type));
    }
    auto& insert = statement(insertSql("INSERT", "experiments", columns));
    bindExperimentFields(insert, row);
    int index = static_cast<int>(fixed.size());
    for (const auto* property : properties) insert.bind(++index, property->value);
    insert.run();
    return sqlite3_last_insert_rowid(db_);
}

std::int64_t StoreTables::findOrAddNode(const NodeRecord& node) {
    auto& find = statement(
        "SELECT id FROM bench_nodes WHERE hostname = ? AND cpuinfo = ? AND scheduler_job_id = ?");
    find.bind(1, node.hostname).bind(2, node.cpuInfo).bind(3, node.schedulerJobId);
    if (find.step()) {
        const auto id = find.columnInt(0);
        find.restartUnbound();
        return id;
    }
    statement(
        "INSERT INTO bench_nodes (hostname, cpuinfo, cores, memory_bytes, os, ompl_version, "
        "bench_mpi_version, scheduler_job_id, isolation) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)")
        .bindAll(node.hostname, node.cpuInfo, static_cast<std::int64_t>(node.cores),
                 static_cast<std::int64_t>(node.memoryBytes), node.os, node.omplVersion,
                 node.benchMpiVersion, node.schedulerJobId, node.isolation)
        .run();
    return sqlite3_last_insert_rowid(db_);
}

void StoreTables::recordPlannerProperty(std::int64_t experimentId, std::int64_t plannerId,
                                        const std::string& kind, const std::string& name) {
    auto key = std::make_tuple(experimentId, plannerId, kind, name);
    if (recordedNames_.count(key)) return;
    statement("INSERT OR IGNORE INTO bench_planner_properties VALUES (?, ?, ?, ?)")
        .bind(1, experimentId)
        .bind(2, plannerId)
        .bind(3, kind)
        .bind(4, name)
        .run();
    recordedNames_.insert(std::move(key));
}

void StoreTables::forget() {
    columnsByTable_.clear();
    recordedNames_.clear();
}

void bindExperimentFields(sqlite::Statement& statement, const ExperimentRow& row) {
    statement.bindAll(row.name, row.totalTime, row.timeLimit, row.memoryLimit, row.runCount,
                      row.version, row.hostname, row.cpuInfo, row.date, row.seed, row.setup);
}

std::string insertSql(const std::string& verb, const std::string& table,
                      const std::vector<std::string>& columns) {
    std::string names, placeholders;
    for (const auto& column : columns) {
        names += (names.empty() ? "" : ", ") + sqlite::quotedIdentifier(column);
        placeholders += placeholders.empty() ? "?" : ", ?";
    }
    return verb + " INTO " + sqlite::quotedIdentifier(table) + " (" + names + ") VALUES (" +
           placeholders + ")";
}

}  // namespace bench_mpi::results
