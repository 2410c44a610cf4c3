#include "log_grammar.hpp"

#include <stdexcept>

#include "results/log_text.hpp"
#include "results/property_column.hpp"

namespace bench_mpi::ompl_log {

ExperimentProperty experimentProperty(std::string_view line) {
    line = results::stripped(line);
    const auto equals = line.find(line::propertyValue);
    if (equals == std::string_view::npos)
        throw std::invalid_argument("an experiment property is 'name TYPE = value', not '" +
                                    std::string(line) + "'");
    ExperimentProperty property;
    auto value = line.substr(equals + line::propertyValue.size());
    property.value = std::string(value.substr(0, value.find(line::propertyValue)));

    const auto nameAndType = line.substr(0, equals);
    const auto typeStart = nameAndType.rfind(' ');
    if (typeStart == std::string_view::npos)
        throw std::invalid_argument("experiment property '" + std::string(line) +
                                    "' needs a name before its type");
    property.type = nameAndType.substr(typeStart + 1);
    for (char c : nameAndType.substr(0, typeStart))
        if (c != ' ') property.name += c == '-' ? '_' : c;
    if (property.name.empty())
        throw std::invalid_argument("experiment property '" + std::string(line) +
                                    "' needs a name before its type");
    if (!results::isColumnType(property.type))
        throw std::invalid_argument("experiment property '" + std::string(line) +
                                    "' has type word '" + property.type +
                                    "'; a type is one word of letters, digits and '_' that is "
                                    "not an SQL keyword (REAL, INTEGER, STRING, ...)");
    return property;
}

std::string experimentPropertyLine(const std::string& column, const std::string& type,
                                   const std::string& value) {
    return column + " " + type + std::string(line::propertyValue) + value;
}

}  // namespace bench_mpi::ompl_log
