#include "stored_values.hpp"

#include <sqlite3.h>

#include <algorithm>

#include "log_text.hpp"

namespace bench_mpi::results {

namespace {

bool isLineBreak(char c) { return c == '\n' || c == '\r'; }

// The reader's NULL rule, for runs and progress alike.
bool readsAsNull(std::string_view value) {
    return value.empty() || value == "nan" || value == "inf";
}

}  // namespace

std::optional<std::string_view> storedRunValue(std::string_view value, std::string& rewritten) {
    if (readsAsNull(value)) return std::nullopt;
    bool unchanged = true;  // as every value read from a log is: it was split on these
    for (std::size_t i = 0; i < value.size() && unchanged; ++i)
        unchanged = !isLineBreak(value[i]) &&
                    !(value[i] == ';' && i + 1 < value.size() && value[i + 1] == ' ');
    if (unchanged) return value;
    rewritten = oneLineField(value);
    for (std::size_t i = 0; i + 1 < rewritten.size(); ++i)
        if (rewritten[i] == ';' && rewritten[i + 1] == ' ') rewritten[i] = ',';
    return std::string_view(rewritten);
}

std::optional<std::string_view> storedProgressValue(std::string_view value,
                                                    std::string& rewritten) {
    if (readsAsNull(value)) return std::nullopt;
    const auto separates = [](char c) { return c == ',' || c == ';' || isLineBreak(c); };
    if (std::none_of(value.begin(), value.end(), separates)) return value;
    rewritten.assign(value);
    std::replace_if(rewritten.begin(), rewritten.end(), separates, ' ');
    return std::string_view(rewritten);
}

std::string oneWordField(const std::string& text, const std::string& placeholder) {
    std::string word;
    for (const auto& part : logWords(text)) word += (word.empty() ? "" : "_") + part;
    return word.empty() ? placeholder : word;
}

std::string oneLineField(std::string_view text) {
    std::string line(text);
    for (char& c : line)
        if (isLineBreak(c)) c = ' ';
    return line;
}

std::string dateField(const std::string& text) {
    std::string date;
    for (const auto& word : logWords(text)) date += (date.empty() ? "" : " ") + word;
    return date;
}

std::string blockField(const std::string& text) {
    std::string block;
    bool lineStart = true;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '\r') {
            if (i + 1 < text.size() && text[i + 1] == '\n') continue;
            c = '\n';
        }
        if (lineStart && text.compare(i, 4, "|>>>") == 0) block += ' ';
        block += c;
        lineStart = c == '\n';
    }
    if (!block.empty() && block.back() != '\n') block += '\n';
    return block;
}

std::optional<std::string> experimentPropertyField(const std::optional<std::string>& value) {
    if (!value) return std::nullopt;
    const auto withoutTrailingSpace = [](std::string text) {
        while (!text.empty() && isLogWhitespace(text.back())) text.pop_back();
        return text;
    };
    auto field = withoutTrailingSpace(oneLineField(*value));
    field = withoutTrailingSpace(field.substr(0, field.find(" = ")));
    if (field.empty()) return std::nullopt;
    return field;
}

// What the log makes of the experiment's fields (see log_text.hpp); the store keeps exactly
// that, so that the database and its log agree.
ExperimentRow storedExperiment(const ExperimentRow& row) {
    ExperimentRow stored = row;
    stored.name = oneWordField(row.name, "NO_NAME");  // OMPL's name for an unnamed one
    std::string version = row.version;
    if (version.rfind("OMPL ", 0) == 0) version.erase(0, 5);
    // The log's first line is "OMPL version <v>"; the reader stores "OMPL " + its last word.
    stored.version = "OMPL " + oneWordField(version, "version");
    stored.hostname = oneWordField(row.hostname, "UNKNOWN");
    stored.cpuInfo = blockField(row.cpuInfo.value_or(""));
    stored.date = dateField(row.date);
    stored.seed = oneWordField(row.seed, "0");
    stored.setup = blockField(row.setup);
    for (auto& property : stored.properties)
        property.value = experimentPropertyField(property.value);
    return stored;
}

PlannerRecord storedPlanner(const PlannerRecord& planner) {
    PlannerRecord stored{oneLineField(planner.name), {}};
    for (const auto& [key, value] : planner.commonProperties)
        stored.commonProperties[oneLineField(key)] = oneLineField(value);
    return stored;
}

void bindStored(sqlite::Statement& insert, int index, const sqlite::Statement& row, int column,
                StoredText rule) {
    if (row.columnType(column) != SQLITE_TEXT) {
        insert.bind(index, row.columnValue(column));
        return;
    }
    std::string rewritten;
    const auto stored = rule(row.columnView(column), rewritten);
    insert.bind(index, stored ? std::optional<std::string>(*stored) : std::nullopt);
}

}  // namespace bench_mpi::results
