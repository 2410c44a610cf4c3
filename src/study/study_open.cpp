// Study::open: the connection, the small tables and the columns, read as Planner Arena reads
// them (columns by position, enums by column name).

#include <algorithm>
#include <cctype>
#include <utility>

#include "bench_mpi/study.hpp"
#include "study_data.hpp"

namespace bench_mpi {
namespace study {
namespace {

using sqlite::Statement;

// Planner Arena: experiments columns after the twelfth are parameters, runs columns after
// id, experimentid, plannerid are attributes, progress columns after runid, time likewise.
constexpr std::size_t kFixedExperimentColumns = 12;
constexpr std::size_t kFixedRunColumns = 3;
constexpr std::size_t kFixedProgressColumns = 2;

std::string upper(std::string text) {
    for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return text;
}

AttributeKind kindOf(const std::string& declaredType, bool hasEnumRows) {
    const std::string type = upper(declaredType);
    if (type.find("BOOL") != std::string::npos) return AttributeKind::Boolean;
    if (hasEnumRows || type == "ENUM") return AttributeKind::Enum;
    if (type.find("INT") != std::string::npos) return AttributeKind::Integer;
    for (const char* real : {"REAL", "DOUBLE", "FLOAT", "NUMERIC", "DECIMAL"})
        if (type.find(real) != std::string::npos) return AttributeKind::Real;
    return AttributeKind::Text;
}

using EnumLabels = std::vector<std::pair<std::string, std::vector<std::string>>>;

EnumLabels readEnums(sqlite3* db) {
    EnumLabels enums;
    if (!sqlite::hasTable(db, "enums")) return enums;
    Statement rows(db, "SELECT name, value, description FROM enums ORDER BY name, value");
    while (rows.step()) {
        const std::string name = rows.columnText(0);
        if (enums.empty() || enums.back().first != name) enums.push_back({name, {}});
        auto& labels = enums.back().second;
        const std::int64_t value = rows.columnInt(1);
        if (value < 0 || value > 1000) continue;  // not a label index anyone writes
        if (labels.size() <= static_cast<std::size_t>(value))
            labels.resize(static_cast<std::size_t>(value) + 1);
        labels[static_cast<std::size_t>(value)] = rows.columnText(2);
    }
    return enums;
}

std::string labelOf(const std::string& column) {
    std::string label = column;
    std::replace(label.begin(), label.end(), '_', ' ');
    return label;
}

std::vector<Attribute> attributesOf(const std::vector<sqlite::TableColumn>& columns,
                                    std::size_t fixed, const EnumLabels& enums) {
    std::vector<Attribute> attributes;
    for (std::size_t i = fixed; i < columns.size(); ++i) {
        const auto labels = std::find_if(enums.begin(), enums.end(), [&](const auto& entry) {
            return entry.first == columns[i].name;
        });
        Attribute attribute;
        attribute.column = columns[i].name;
        attribute.label = labelOf(columns[i].name);
        attribute.declaredType = columns[i].declaredType;
        attribute.kind = kindOf(columns[i].declaredType, labels != enums.end());
        if (labels != enums.end() && attribute.kind == AttributeKind::Enum)
            attribute.enumLabels = labels->second;
        const std::string& column = attribute.column;
        if (attribute.kind == AttributeKind::Real &&
            (column == "time" ||
             (column.size() > 5 && column.compare(column.size() - 5, 5, "_time") == 0)))
            attribute.unit = "s";
        attributes.push_back(std::move(attribute));
    }
    return attributes;
}

std::optional<std::string> optionalText(const Statement& row, int column) {
    if (row.columnType(column) == SQLITE_NULL) return std::nullopt;
    return row.columnText(column);
}

std::vector<Experiment> readExperiments(sqlite3* db, const std::vector<Attribute>& parameters) {
    const std::size_t parameterCount = parameters.size();
    Statement rows(db, "SELECT * FROM experiments ORDER BY id");
    std::vector<Experiment> experiments;
    while (rows.step()) {
        Experiment e;
        e.id = rows.columnInt(0);
        e.name = rows.columnText(1);
        e.totalTime = rows.columnDouble(2);
        e.timeLimit = rows.columnDouble(3);
        e.memoryLimit = rows.columnDouble(4);
        e.runCount = rows.columnInt(5);
        e.version = rows.columnText(6);
        e.hostname = rows.columnText(7);
        e.cpuInfo = rows.columnText(8);
        e.date = rows.columnText(9);
        e.seed = rows.columnText(10);
        e.setup = rows.columnText(11);
        for (std::size_t i = 0; i < parameterCount; ++i)
            e.parameters.push_back(
                optionalText(rows, static_cast<int>(kFixedExperimentColumns + i)));
        e.baseName = sweepBaseName(e, parameters);
        experiments.push_back(std::move(e));
    }
    return experiments;
}

std::vector<Planner> readPlanners(sqlite3* db,
                                  std::unordered_map<std::int64_t, std::size_t>& index) {
    Statement rows(db, "SELECT id, name, settings FROM plannerConfigs ORDER BY id");
    std::vector<Planner> planners;
    while (rows.step()) {
        const std::string name = rows.columnText(1);
        auto planner = std::find_if(planners.begin(), planners.end(),
                                    [&](const Planner& p) { return p.name == name; });
        if (planner == planners.end()) {
            planners.push_back(plannerOfName(name));
            planner = planners.end() - 1;
        }
        planner->configs.push_back({rows.columnInt(0), rows.columnText(2)});
        index[rows.columnInt(0)] = static_cast<std::size_t>(planner - planners.begin());
    }
    return planners;
}

// lscpu's "Model name:    Intel(R) ..." line.
std::string cpuModelOf(const std::string& lscpu) {
    const std::string key = "Model name:";
    for (std::size_t start = 0; start < lscpu.size();) {
        std::size_t end = lscpu.find('\n', start);
        if (end == std::string::npos) end = lscpu.size();
        const std::string line = lscpu.substr(start, end - start);
        const std::size_t at = line.find(key);
        if (at != std::string::npos) {
            const std::size_t value = line.find_first_not_of(" \t", at + key.size());
            return value == std::string::npos ? std::string() : line.substr(value);
        }
        start = end + 1;
    }
    return {};
}

std::vector<Node> readNodes(sqlite3* db) {
    std::vector<Node> nodes;
    if (!sqlite::hasTable(db, "bench_nodes")) return nodes;
    Statement rows(db,
                   "SELECT id, hostname, cpuinfo, cores, memory_bytes, os, ompl_version, "
                   "bench_mpi_version, scheduler_job_id, isolation FROM bench_nodes ORDER BY id");
    while (rows.step()) {
        Node node;
        node.id = rows.columnInt(0);
        node.hostname = rows.columnText(1);
        node.cpuInfo = rows.columnText(2);
        node.cpuModel = cpuModelOf(node.cpuInfo);
        node.cores = rows.columnInt(3);
        node.memoryBytes = rows.columnInt(4);
        node.os = rows.columnText(5);
        node.omplVersion = rows.columnText(6);
        node.benchMpiVersion = rows.columnText(7);
        node.schedulerJobId = rows.columnText(8);
        node.isolation = rows.columnText(9);
        nodes.push_back(std::move(node));
    }
    return nodes;
}

std::vector<std::pair<std::string, std::string>> readJobValues(sqlite3* db) {
    std::vector<std::pair<std::string, std::string>> values;
    if (!sqlite::hasTable(db, "bench_job")) return values;
    Statement rows(db, "SELECT key, value FROM bench_job ORDER BY key");
    while (rows.step()) values.emplace_back(rows.columnText(0), rows.columnText(1));
    return values;
}

// Endings: bench_mpi's termination labels where runs has the column, then what OMPL's status
// tells of the runs without one (imported or merged from logs).
void findEndings(StudyData& data) {
    data.termination = data.runAttribute("termination");
    data.status = data.runAttribute("status");
    if (data.termination) data.endings = data.termination->enumLabels;
    for (std::string& label : data.endings)
        if (label.empty()) label = "unknown";
    const auto completed = std::find(data.endings.begin(), data.endings.end(), "completed");
    data.completedEnding = static_cast<std::size_t>(completed - data.endings.begin());
    if (completed == data.endings.end()) data.endings.push_back("completed");
    data.endings.push_back("crash");
    data.crashEnding = data.endings.size() - 1;
    data.endings.push_back("not recorded");
    data.unrecordedEnding = data.endings.size() - 1;
    if (!data.status) return;
    const auto& labels = data.status->enumLabels;
    const auto crash = std::find(labels.begin(), labels.end(), "Crash");
    // Without enums rows, OMPL's own numbering (Crash is 7 in 1.5.2 and 2.0.2).
    data.crashStatus = crash != labels.end() ? crash - labels.begin() : 7;
}

}  // namespace

const Attribute* StudyData::runAttribute(const std::string& column) const {
    for (const Attribute& attribute : runAttributes)
        if (attribute.column == column) return &attribute;
    return nullptr;
}

std::size_t StudyData::endingOf(sqlite3_value* terminationValue, sqlite3_value* statusValue) const {
    if (terminationValue && sqlite3_value_type(terminationValue) == SQLITE_INTEGER) {
        const std::int64_t value = sqlite3_value_int64(terminationValue);
        if (value >= 0 && static_cast<std::size_t>(value) < termination->enumLabels.size())
            return static_cast<std::size_t>(value);
    }
    if (!statusValue || sqlite3_value_type(statusValue) != SQLITE_INTEGER) return unrecordedEnding;
    return sqlite3_value_int64(statusValue) == crashStatus ? crashEnding : completedEnding;
}

}  // namespace study

std::string plannerDisplayName(const std::string& name) {
    for (const std::string prefix : {"geometric_", "control_"})
        if (name.rfind(prefix, 0) == 0) return name.substr(prefix.size());
    return name;
}

Study Study::open(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::error_code error;
    if (!std::filesystem::exists(file, error)) throw StudyError(name + ": no such file");
    if (!std::filesystem::is_regular_file(file, error)) throw StudyError(name + ": not a file");
    auto data = std::make_unique<study::StudyData>();
    data->file = file;
    try {
        data->db.emplace(sqlite::Database::open(file, sqlite::Database::Access::ReadOnly));
    } catch (const StoreError& e) {
        throw StudyError(e.what());  // names the file
    }
    // Database waits for a rollback-journal database's writer to commit; WAL never blocks.
    sqlite3* db = data->connection();
    try {
        data->snapshot.emplace(db);
        for (const char* table : {"experiments", "plannerConfigs", "runs"})
            if (!sqlite::hasTable(db, table))
                throw StudyError(name + ": not a database of OMPL's benchmark schema: it has no " +
                                 table + " table");
        const auto experimentColumns = sqlite::tableColumns(db, "experiments");
        if (experimentColumns.size() < study::kFixedExperimentColumns)
            throw StudyError(name +
                             ": not a database of OMPL's benchmark schema: experiments has " +
                             std::to_string(experimentColumns.size()) + " columns, not 12");
        const auto runColumns = sqlite::tableColumns(db, "runs");
        if (runColumns.size() < study::kFixedRunColumns || runColumns[1].name != "experimentid" ||
            runColumns[2].name != "plannerid")
            throw StudyError(name +
                             ": not a database of OMPL's benchmark schema: runs does not start "
                             "with id, experimentid, plannerid");
        const study::EnumLabels enums = study::readEnums(db);
        data->experimentParameters =
            study::attributesOf(experimentColumns, study::kFixedExperimentColumns, enums);
        data->runAttributes = study::attributesOf(runColumns, study::kFixedRunColumns, enums);
        if (sqlite::hasTable(db, "progress"))
            data->progressAttributes = study::attributesOf(sqlite::tableColumns(db, "progress"),
                                                           study::kFixedProgressColumns, enums);
        data->experiments = study::readExperiments(db, data->experimentParameters);
        for (std::size_t i = 0; i < data->experiments.size(); ++i)
            data->experimentIndex[data->experiments[i].id] = i;
        data->planners = study::readPlanners(db, data->plannerIndex);
        data->nodes = study::readNodes(db);
        data->jobValues = study::readJobValues(db);
        data->hasConsole = sqlite::hasTable(db, "bench_console");
        study::findEndings(*data);
    } catch (const StudyError&) {
        throw;
    } catch (const std::exception& e) {
        if (data->db->lastErrorCode() == SQLITE_NOTADB)
            throw StudyError(name + ": not an SQLite database");
        throw StudyError(e.what());  // SQLite's message, which names the file
    }
    return Study(std::move(data));
}

Study::Study(std::unique_ptr<study::StudyData> data) : data_(std::move(data)) {}
Study::Study(Study&&) noexcept = default;
Study& Study::operator=(Study&&) noexcept = default;
Study::~Study() = default;

const std::filesystem::path& Study::file() const { return data_->file; }
const std::vector<Experiment>& Study::experiments() const { return data_->experiments; }
const std::vector<Attribute>& Study::experimentParameters() const {
    return data_->experimentParameters;
}
const std::vector<Planner>& Study::planners() const { return data_->planners; }
const std::vector<Attribute>& Study::runAttributes() const { return data_->runAttributes; }
const std::vector<Attribute>& Study::progressAttributes() const {
    return data_->progressAttributes;
}
const std::vector<Node>& Study::nodes() const { return data_->nodes; }
const std::vector<std::pair<std::string, std::string>>& Study::jobValues() const {
    return data_->jobValues;
}
const Attribute* Study::runAttribute(const std::string& column) const {
    return data_->runAttribute(column);
}
const Attribute* Study::timeAttribute() const {
    if (const Attribute* time = runAttribute("time")) return time;
    return runAttribute("total_time");
}
bool Study::hasTermination() const { return data_->termination != nullptr; }
const std::vector<std::string>& Study::endings() const { return data_->endings; }

}  // namespace bench_mpi
