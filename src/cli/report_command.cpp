#include <iostream>

#include "bench_mpi/report.hpp"
#include "bench_mpi/study.hpp"
#include "commands.hpp"

namespace bench_mpi::cli {

int writeReportPage(const CommandLine& commandLine) {
    const std::filesystem::path page =
        commandLine.reportFile.value_or(defaultReportPath(commandLine.inputs.front()));
    try {
        const WrittenReport written = writeReport(commandLine.inputs, page);
        std::cout << page.string() << ": " << written.runs << " runs, "
                  << (written.bytes + 500'000) / 1'000'000 << " MB\n";
        return 0;
    } catch (const StudyError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
        return 1;
    } catch (const std::runtime_error& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace bench_mpi::cli
