#pragma once
// How ompl_benchmark_statistics turns a run or progress property name into a column (spec
// 1.5): "simplified solution length REAL" is column simplified_solution_length of type REAL.

#include <string>
#include <vector>

namespace bench_mpi::detail {

struct PropertyColumn {
    std::string column;                       // the words before the type, joined by '_'
    std::string type;                         // the last word, the column's declared SQL type
    std::vector<std::size_t> wordSeparators;  // positions of the joining '_' in `column`
};

// Throws std::invalid_argument for a name the reader or SQLite cannot take: fewer than two
// words, or a type word that is not a plain identifier (or is an SQL keyword, which would turn
// "ADD COLUMN x NULL" into a constraint).
PropertyColumn propertyColumn(const std::string& propertyName);

// SQLite compares identifiers ASCII-case-insensitively: "Time" and "time" are one column.
std::string columnKey(const std::string& column);

// The property name a log gives a column, so that the reader makes exactly the column the
// database has: the column as the database spells it (tableColumn, equal to property.column up
// to case) with the words separated by spaces again, then the declared type.
std::string logPropertyName(const PropertyColumn& property, const std::string& tableColumn,
                            const std::string& declaredType);

}  // namespace bench_mpi::detail
