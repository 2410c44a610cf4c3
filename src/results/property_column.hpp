#pragma once
// How ompl_benchmark_statistics turns a property name into a column (spec 1.5): the run or
// progress property "simplified solution length REAL" is column simplified_solution_length of
// type REAL; the experiment property "num obstacles INTEGER = 10" is column numobstacles.

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace bench_mpi::results {

struct PropertyColumn {
    std::string column;                       // the words before the type, joined by '_'
    std::string type;                         // the last word, the column's declared SQL type
    std::vector<std::size_t> wordSeparators;  // positions of the joining '_' in `column`
};

// Whether `word` can be a column's declared type in the SQL bench_mpi writes: a plain
// identifier that is not an SQL keyword (which would turn "ADD COLUMN x NULL" into a constraint).
bool isColumnType(const std::string& word);

// Throws std::invalid_argument for a name the reader or SQLite cannot take: fewer than two
// words, or a type word that is not a column type.
PropertyColumn propertyColumn(const std::string& propertyName);

// SQLite compares identifiers ASCII-case-insensitively: "Time" and "time" are one column.
std::string columnKey(const std::string& column);

// The property name a log gives a column, so that the reader makes exactly the column the
// database has: the column as the database spells it (tableColumn, equal to property.column up
// to case) with the words separated by spaces again, then the declared type.
std::string logPropertyName(const PropertyColumn& property, const std::string& tableColumn,
                            const std::string& declaredType);

// The run or progress properties of one run (or one planner block of a log), mapped to their
// columns as they are added.
class PropertyList {
  public:
    static PropertyList forRuns();
    static PropertyList forProgress();

    // Throws std::invalid_argument for a name propertyColumn refuses, one that would overwrite
    // a key column of the table, or one whose column an earlier property already names.
    void add(const std::string& propertyName);

    const std::vector<std::string>& names() const { return names_; }
    const std::vector<PropertyColumn>& columns() const { return columns_; }
    std::size_t size() const { return names_.size(); }

  private:
    explicit PropertyList(const std::set<std::string>& reservedColumns)
        : reservedColumns_(&reservedColumns) {}
    const std::set<std::string>* reservedColumns_;
    std::vector<std::string> names_;
    std::vector<PropertyColumn> columns_;
    std::map<std::string, std::size_t> indexByKey_;
};

}  // namespace bench_mpi::results
