#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "bench_mpi/mpi.hpp"
#include "bench_mpi/version.hpp"

namespace bench_mpi {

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

}  // namespace bench_mpi
