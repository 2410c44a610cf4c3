#include "property_column.hpp"

#include <sqlite3.h>

#include <cctype>
#include <stdexcept>

#include "log_text.hpp"

namespace bench_mpi::detail {

namespace {

bool isPlainIdentifier(const std::string& word) {
    if (word.empty() || std::isdigit(static_cast<unsigned char>(word[0]))) return false;
    for (char c : word)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return sqlite3_keyword_check(word.data(), static_cast<int>(word.size())) == 0;
}

}  // namespace

PropertyColumn propertyColumn(const std::string& propertyName) {
    auto words = logWords(propertyName);
    if (words.size() < 2)
        throw std::invalid_argument("property '" + propertyName +
                                    "' needs a name and a type word, as in 'time REAL'");
    PropertyColumn property;
    property.type = words.back();
    if (!isPlainIdentifier(property.type))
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

}  // namespace bench_mpi::detail
