#include <iostream>

#include "bench_mpi/ompl_log.hpp"
#include "commands.hpp"

namespace bench_mpi::cli {

ResultStore openOrCreateStore(const std::filesystem::path& database) {
    return std::filesystem::exists(database) ? ResultStore::open(database)
                                             : ResultStore::create(database);
}

int importLogs(const CommandLine& commandLine) {
    ResultStore store = openOrCreateStore(commandLine.database);
    for (const auto& log : commandLine.inputs) {
        try {
            const ImportedLog imported = importLog(store, log);
            std::cout << log.string() << ": experiment " << imported.experimentName << ", "
                      << imported.runs << " runs\n";
        } catch (const LogError& e) {
            // Each log is one transaction: those before this one stay imported.
            std::cerr << "bench_mpi: " << e.what() << "\n";
            return 2;
        }
    }
    return 0;
}

}  // namespace bench_mpi::cli
