// Writes the report's data, as bench_mpi report puts it into a page, for databases that fill
// every section: the cases that check_data_contract.js checks against docs/report-data.md.
//
//   report_data_cases FOLDER      writes FOLDER/*.db and FOLDER/*.json, prints the .json files

#include <cstdio>
#include <fstream>
#include <iostream>

#include "report_databases.hpp"
#include "report_json.hpp"
#include "report_model.hpp"

namespace {

void writeCase(const std::filesystem::path& json,
               const std::vector<std::filesystem::path>& databases) {
    std::vector<bench_mpi::Study> studies;
    for (const auto& database : databases) studies.push_back(bench_mpi::Study::open(database));
    bench_mpi::report::JsonWriter writer;
    bench_mpi::report::writeReportData(
        writer, bench_mpi::report::reportModel(studies, "2026-01-02 10:00 UTC"));
    std::ofstream(json) << writer.text();
    std::cout << json.string() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: report_data_cases FOLDER\n";
        return 2;
    }
    const std::filesystem::path folder = argv[1];
    std::filesystem::create_directories(folder);
    using namespace bench_mpi::test;
    const auto rich = writeRichStudy(folder / "rich.db");
    const auto plainA = writePlainStudy(folder / "plain_a.db", "OMPL 1.5.2");
    const auto plainB = writePlainStudy(folder / "plain_b.db", "OMPL 1.5.2");
    writeCase(folder / "rich.json", {rich});
    // Two databases of one version, and a study without nodes, progress or termination.
    writeCase(folder / "two_databases.json", {plainA, plainB});
    writeCase(folder / "rich_and_plain.json", {rich, plainA});
    // Experiments of their own shown at reduced detail: 20 x 4 (group, planner) pairs.
    writeCase(folder / "problem_set.json", {writeProblemSet(folder / "problem_set.db", 20, 4, 5)});
    return 0;
}
