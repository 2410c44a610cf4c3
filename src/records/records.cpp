#include "bench_mpi/records.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <locale>
#include <sstream>

#include "bench_mpi/version.hpp"

namespace bench_mpi {

std::string PlannerRecord::settings() const {
    std::string text;
    for (const auto& [key, value] : commonProperties) text += key + " = " + value + "\n;";
    return text;
}

NodeRecord describeLocalNode() {
    NodeRecord node;
    char hostname[1024] = {};
    if (gethostname(hostname, sizeof hostname - 1) == 0) node.hostname = hostname;
    if (FILE* lscpu = popen("lscpu 2>/dev/null", "r")) {
        char buffer[4096];
        std::size_t n;
        while ((n = fread(buffer, 1, sizeof buffer, lscpu)) > 0) node.cpuInfo.append(buffer, n);
        pclose(lscpu);
    }
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    node.cores = cores > 0 ? static_cast<unsigned>(cores) : 0;
    node.memoryBytes = static_cast<std::uint64_t>(sysconf(_SC_PHYS_PAGES)) *
                       static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
    utsname system{};
    if (uname(&system) == 0)
        node.os = std::string(system.sysname) + " " + system.release + " " + system.machine;
    node.omplVersion = BENCH_MPI_OMPL_VERSION;
    node.benchMpiVersion = BENCH_MPI_VERSION;
    for (const char* variable : {"SLURM_JOB_ID", "PBS_JOBID", "LSB_JOBID"}) {
        if (const char* id = std::getenv(variable)) {
            node.schedulerJobId = id;
            break;
        }
    }
    return node;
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
