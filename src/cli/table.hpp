#pragma once
// The plain-text tables `summary` and `compare` print, and the number formats of their cells.

#include <ostream>
#include <string>
#include <vector>

namespace bench_mpi::cli {

using TableRows = std::vector<std::vector<std::string>>;

enum class ColumnAlignment {
    kLeft,          // every column left-aligned
    kInnerToRight,  // the first and last columns left-aligned, those between right-aligned
};

// Each row indented by two spaces, columns two spaces apart and padded to their widest cell;
// no trailing spaces.
void printTable(const TableRows& rows, ColumnAlignment alignment, std::ostream& out);

// `value` printed with a printf `format` of one double.
std::string formatted(const char* format, double value);
// Four significant digits (%.4g).
std::string number(double value);
// A fraction as a percentage with one decimal, "12.5%".
std::string percent(double fraction);

}  // namespace bench_mpi::cli
