#include "bench_mpi/records.hpp"

#include <cmath>
#include <locale>
#include <sstream>

namespace bench_mpi {

std::string PlannerRecord::settings() const {
    std::string text;
    for (const auto& [key, value] : commonProperties) text += key + " = " + value + "\n;";
    return text;
}

const std::vector<std::string>& plannerStatusNames() {
    // PlannerStatus::asString of 1.5.2; ABORT (8) has no case there and prints the default.
    static const std::vector<std::string> names = {
        "Unknown status",         "Invalid start", "Invalid goal",
        "Unrecognized goal type", "Timeout",       "Approximate solution",
        "Exact solution",         "Crash",         "Unknown status"};
    return names;
}

const std::vector<std::string>& terminationNames() {
    static const std::vector<std::string> names = {
        "completed",      "hard timeout",        "memory limit",        "signal",
        "exception",      "exit without result", "measurement timeout", "malformed result",
        "sandbox failure"};
    return names;
}

std::string formatReal(double value) {
    // ompl_benchmark_statistics maps "inf" and "nan" to NULL but stores "-inf" as text in a
    // REAL column, so negative infinity is written as "nan" (NULL, as for any non-number).
    if (std::isnan(value) || value == -INFINITY) return "nan";
    if (value == INFINITY) return "inf";
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out << value;
    return out.str();
}

}  // namespace bench_mpi
