#include "property_column.hpp"

#include <sqlite3.h>

#include <cctype>
#include <stdexcept>

#include "log_text.hpp"

namespace bench_mpi::results {

namespace {

// Columns a property may not name: the fixed keys, and the rowid aliases the log writer orders by.
const std::set<std::string> reservedRunColumns = {"id",    "experimentid", "plannerid",
                                                  "rowid", "oid",          "_rowid_"};
const std::set<std::string> reservedProgressColumns = {"runid", "rowid", "oid", "_rowid_"};

}  // namespace

bool isColumnType(const std::string& word) {
    if (word.empty() || std::isdigit(static_cast<unsigned char>(word[0]))) return false;
    for (char c : word)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return sqlite3_keyword_check(word.data(), static_cast<int>(word.size())) == 0;
}

PropertyColumn propertyColumn(const std::string& propertyName) {
    auto words = logWords(propertyName);
    if (words.size() < 2)
        throw std::invalid_argument("property '" + propertyName +
                                    "' needs a name and a type word, as in 'time REAL'");
    PropertyColumn property;
    property.type = words.back();
    if (!isColumnType(property.type))
        throw std::invalid_argument("property '" + propertyName + "' has type word '" +
                                    property.type +
                                    "'; a type is one word of letters, digits and '_' that is "
                                    "not an SQL keyword (REAL, INTEGER, BOOLEAN, ENUM, ...)");
    words.pop_back();
    for (const auto& word : words) {
        if (!property.column.empty()) {
            property.wordSeparators.push_back(property.column.size());
            property.column += '_';
        }
        property.column += word;
    }
    return property;
}

std::string columnKey(const std::string& column) {
    std::string key = column;
    for (char& c : key)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return key;
}

std::string logPropertyName(const PropertyColumn& property, const std::string& tableColumn,
                            const std::string& declaredType) {
    std::string name = tableColumn;
    for (auto separator : property.wordSeparators) name[separator] = ' ';
    return name + " " + declaredType;
}

PropertyList PropertyList::forRuns() { return PropertyList(reservedRunColumns); }

PropertyList PropertyList::forProgress() { return PropertyList(reservedProgressColumns); }

void PropertyList::add(const std::string& propertyName) {
    auto property = propertyColumn(propertyName);
    const auto key = columnKey(property.column);
    if (reservedColumns_->count(key))
        throw std::invalid_argument("property '" + propertyName + "' would overwrite column " +
                                    property.column);
    const auto [earlier, isNew] = indexByKey_.emplace(key, names_.size());
    if (!isNew)
        throw std::invalid_argument("properties '" + names_[earlier->second] + "' and '" +
                                    propertyName + "' name the same column " + property.column);
    names_.push_back(propertyName);
    columns_.push_back(std::move(property));
}

}  // namespace bench_mpi::results
