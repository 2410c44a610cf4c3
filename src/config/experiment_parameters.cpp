#include "experiment_parameters.hpp"

#include <algorithm>
#include <map>

#include "cfg_text.hpp"
#include "setting_list.hpp"
#include "setting_values.hpp"

namespace bench_mpi::config {
namespace {

constexpr std::string_view kTypeSuffix = ".type";
constexpr std::size_t kMaxParameterNameLength = 64;
const KeyList kTypes = {"INTEGER", "REAL", "BOOLEAN", "STRING"};
// The experiments table's own columns (OMPL's schema).
const KeyList kFixedColumns = {"id",          "name",     "totaltime", "timelimit",
                               "memorylimit", "runcount", "version",   "hostname",
                               "cpuinfo",     "date",     "seed",      "setup"};
// ompl_benchmark_statistics writes parameter names unquoted into SQL: the common keywords.
const KeyList kSqlKeywords = {
    "abort",      "add",    "all",      "alter",  "and",        "as",     "asc",    "between",
    "by",         "case",   "check",    "column", "constraint", "create", "cross",  "default",
    "delete",     "desc",   "distinct", "drop",   "else",       "end",    "exists", "foreign",
    "from",       "full",   "group",    "having", "in",         "index",  "inner",  "insert",
    "into",       "is",     "join",     "key",    "left",       "like",   "limit",  "natural",
    "not",        "null",   "offset",   "on",     "or",         "order",  "outer",  "primary",
    "references", "right",  "select",   "set",    "table",      "then",   "to",     "transaction",
    "union",      "unique", "update",   "using",  "values",     "when",   "where",  "with"};

constexpr std::string_view kNameRule =
    "; an experiment parameter is a column of the experiments table, so its name holds only "
    "letters, digits and '_', does not start with a digit, has at most 64 characters and is "
    "neither an SQL keyword nor one of the table's own columns (id, name, totaltime, timelimit, "
    "memorylimit, runcount, version, hostname, cpuinfo, date, seed, setup)";

bool isIdentifierCharacter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Why `name` cannot name a column; empty when it can.
std::string unusableName(const std::string& name) {
    if (name.empty()) return "is empty";
    if (name.size() > kMaxParameterNameLength) return "is longer than 64 characters";
    if (name.front() >= '0' && name.front() <= '9') return "starts with a digit";
    if (!std::all_of(name.begin(), name.end(), isIdentifierCharacter))
        return "holds a character other than a letter, a digit or '_'";
    if (contains(kFixedColumns, lowerCase(name))) return "is a column the table has already";
    if (contains(kSqlKeywords, lowerCase(name))) return "is an SQL keyword";
    return {};
}

// `parameter.NAME.type` (a parameter named `type` is `parameter.type`).
bool isTypeKey(std::string_view key) {
    const std::string_view name = key.substr(kParameterPrefix.size());
    return name.size() > kTypeSuffix.size() &&
           name.substr(name.size() - kTypeSuffix.size()) == kTypeSuffix;
}

// The NAME of `parameter.NAME` or `parameter.NAME.type`, checked.
std::string parameterName(const Setting& setting) {
    std::string name = setting.key.substr(kParameterPrefix.size());
    if (isTypeKey(setting.key)) name.resize(name.size() - kTypeSuffix.size());
    if (const std::string why = unusableName(name); !why.empty())
        throw JobError(setting.where,
                       setting.key + ": '" + name + "' " + why + std::string(kNameRule));
    return name;
}

// `value` as a column of `type` stores it; nothing when it does not fit the type.
std::optional<std::string> typedValue(std::string_view type, const std::string& value) {
    if (type == "INTEGER") return integerText(value) ? std::optional(value) : std::nullopt;
    if (type == "REAL") return numberText(value) ? std::optional(value) : std::nullopt;
    if (type == "BOOLEAN") {
        const std::string lower = lowerCase(value);
        if (lower == "0" || lower == "false") return "0";
        if (lower == "1" || lower == "true") return "1";
        return std::nullopt;
    }
    return value;
}

std::string inferredType(const std::vector<std::string>& values) {
    for (const auto type : {"INTEGER", "REAL"}) {
        if (std::all_of(values.begin(), values.end(),
                        [&](const std::string& v) { return typedValue(type, v).has_value(); }))
            return type;
    }
    return "STRING";
}

}  // namespace

bool isParameterKey(std::string_view key) {
    return key.substr(0, kParameterPrefix.size()) == kParameterPrefix;
}

ParameterColumns::ParameterColumns(const std::vector<Setting>& problem,
                                   const std::vector<Sweep>& sweeps) {
    auto valuesOf = [&](const Setting& setting) {
        for (const Sweep& sweep : sweeps)
            if (sweep.key() == setting.key) return sweep.values();
        return std::vector<std::string>{setting.value};
    };

    std::map<std::string, const Setting*> givenTypes;  // parameter name -> its .type setting
    for (const Setting& setting : problem) {
        if (!isParameterKey(setting.key) || !isTypeKey(setting.key)) continue;
        if (isSweep(setting)) {
            throw JobError(setting.where, quotedSetting(setting) +
                                              ": a parameter's type cannot sweep; " +
                                              std::string(kSweepsAllowed));
        }
        if (!contains(kTypes, setting.value)) {
            throw JobError(setting.where,
                           quotedSetting(setting) + " is not a type; use " + joinedList(kTypes));
        }
        const std::string name = parameterName(setting);
        if (!findSetting(problem, std::string(kParameterPrefix) + name)) {
            throw JobError(setting.where, setting.key + " has no effect without " +
                                              std::string(kParameterPrefix) + name);
        }
        givenTypes[name] = &setting;
    }

    for (const Setting& setting : problem) {
        if (!isParameterKey(setting.key) || isTypeKey(setting.key)) continue;
        const std::string name = parameterName(setting);
        if (setting.value.empty()) {
            throw JobError(setting.where, setting.key + " is empty; give the parameter's value");
        }
        const std::vector<std::string> values = valuesOf(setting);
        const auto given = givenTypes.find(name);
        const std::string type =
            given != givenTypes.end() ? given->second->value : inferredType(values);
        for (const std::string& value : values) {
            // The log's property line is "<name> <TYPE> = <value>", and the script splits it at
            // the first " = ": the rest of the value would be lost.
            if (value.find(" = ") != std::string::npos) {
                throw JobError(setting.where, quotedSetting(setting) + ": '" + value +
                                                  "' holds ' = ', which OMPL's log cannot hold "
                                                  "in an experiment property's value");
            }
            if (!typedValue(type, value)) {
                throw JobError(setting.where,
                               quotedSetting(setting) + ": '" + value +
                                   "' is not a value of type " + type + " (line " +
                                   std::to_string(given->second->where.line) + ")" +
                                   (type == "BOOLEAN" ? "; use 0, 1, true or false" : ""));
            }
        }
        columns_.push_back(Column{name, type, setting.key, setting.where});
    }

    for (const Sweep& sweep : sweeps) {
        if (isParameterKey(sweep.key())) continue;
        std::string name = sweep.key();
        std::replace_if(
            name.begin(), name.end(), [](char c) { return c == '.' || c == '-'; }, '_');
        if (const std::string why = unusableName(name); !why.empty())
            throw JobError(sweep.setting().where, quotedSetting(sweep.setting()) +
                                                      ": its experiment parameter '" + name + "' " +
                                                      why + std::string(kNameRule));
        columns_.push_back(
            Column{name, inferredType(sweep.values()), sweep.key(), sweep.setting().where});
    }

    for (std::size_t j = 0; j < columns_.size(); ++j) {
        for (std::size_t i = 0; i < j; ++i) {
            if (lowerCase(columns_[i].name) != lowerCase(columns_[j].name)) continue;
            throw JobError(columns_[j].where,
                           columns_[j].key + " makes the experiment parameter '" +
                               columns_[j].name + "', as " + columns_[i].key + " (line " +
                               std::to_string(columns_[i].where.line) +
                               ") does; parameter names must differ (ignoring case, as SQL "
                               "columns do)");
        }
    }
    std::sort(columns_.begin(), columns_.end(),
              [](const Column& a, const Column& b) { return a.name < b.name; });
}

std::vector<ExperimentParameter> ParameterColumns::valuesIn(
    const std::vector<Setting>& problem) const {
    std::vector<ExperimentParameter> parameters;
    for (const Column& column : columns_) {
        const Setting& setting = *findSetting(problem, column.key);
        parameters.push_back(ExperimentParameter{
            column.name, column.type, *typedValue(column.type, setting.value), setting.where});
    }
    return parameters;
}

}  // namespace bench_mpi::config
