#include "bench_mpi/records.hpp"

#include <sys/resource.h>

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

std::string enumText(PlannerStatusCode status) { return std::to_string(static_cast<int>(status)); }

std::string enumText(Termination termination) {
    return std::to_string(static_cast<int>(termination));
}

void markUnfinished(PropertyMap& properties, Termination termination, bool solveReturned,
                    std::optional<double> seconds) {
    properties["termination ENUM"] = enumText(termination);
    if (!solveReturned)
        properties["status ENUM"] =
            enumText(termination == Termination::HardTimeout ? PlannerStatusCode::Timeout
                                                             : PlannerStatusCode::Crash);
    properties.emplace("solved BOOLEAN", "0");
    if (seconds) properties.emplace("time REAL", formatReal(*seconds));
}

RunRecord unfinishedRun(std::uint64_t taskId, std::uint32_t seed, Termination termination,
                        std::optional<double> seconds, const std::string& why) {
    RunRecord record;
    record.taskId = taskId;
    record.properties["task id INTEGER"] = std::to_string(taskId);
    record.properties["run seed INTEGER"] = std::to_string(seed);
    markUnfinished(record.properties, termination, false, seconds);
    record.consoleTail = why;
    return record;
}

double cpuSeconds(const ::rusage& usage) {
    const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec / 1e6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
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
