#pragma once
// The commands of the bench_mpi program; each returns the exit status (see cli.hpp).

#include "bench_mpi/cli.hpp"

namespace bench_mpi {

int runJob(const CommandLine& commandLine);
int printDryRun(const CommandLine& commandLine);
int checkJob(const CommandLine& commandLine);

}  // namespace bench_mpi
