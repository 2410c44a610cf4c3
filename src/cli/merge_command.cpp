#include <iostream>

#include "bench_mpi/merge.hpp"
#include "commands.hpp"

namespace bench_mpi::cli {

int mergeDatabases(const CommandLine& commandLine) {
    ResultStore store = openOrCreateStore(commandLine.database);
    for (const auto& other : commandLine.inputs) {
        const MergedDatabase merged = mergeDatabase(store, other);
        std::cout << other.string() << ": " << merged.experiments << " experiments, " << merged.runs
                  << " runs, " << merged.progressRows << " progress rows\n";
    }
    return 0;
}

}  // namespace bench_mpi::cli
