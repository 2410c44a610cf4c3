#include "table.hpp"

#include <algorithm>
#include <cstdio>

namespace bench_mpi::cli {

void printTable(const TableRows& rows, ColumnAlignment alignment, std::ostream& out) {
    std::vector<std::size_t> widths;
    for (const auto& row : rows) {
        widths.resize(std::max(widths.size(), row.size()));
        for (std::size_t i = 0; i < row.size(); ++i) {
            widths[i] = std::max(widths[i], row[i].size());
        }
    }
    for (const auto& row : rows) {
        std::string line;
        for (std::size_t i = 0; i < row.size(); ++i) {
            const std::string padding(widths[i] - row[i].size(), ' ');
            const bool toRight =
                alignment == ColumnAlignment::kInnerToRight && i != 0 && i + 1 != row.size();
            line += "  " + (toRight ? padding + row[i] : row[i] + padding);
        }
        line.erase(line.find_last_not_of(' ') + 1);
        out << line << "\n";
    }
}

std::string formatted(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

std::string number(double value) { return formatted("%.4g", value); }

std::string percent(double fraction) { return formatted("%.1f%%", 100 * fraction); }

}  // namespace bench_mpi::cli
