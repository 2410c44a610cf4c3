#include "results_test_tools.hpp"

#include <sqlite3.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace bench_mpi::test {

std::vector<std::vector<std::string>> queryRows(const std::filesystem::path& database,
                                                const std::string& sql) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        throw std::runtime_error("cannot open " + database.string());
    }
    std::vector<std::vector<std::string>> rows;
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
        const std::string message = sqlite3_errmsg(db);
        sqlite3_close(db);
        throw std::runtime_error(sql + ": " + message);
    }
    while (sqlite3_step(statement) == SQLITE_ROW) {
        auto& row = rows.emplace_back();
        for (int i = 0; i < sqlite3_column_count(statement); ++i) {
            const auto* text = sqlite3_column_text(statement, i);
            row.push_back(text ? reinterpret_cast<const char*>(text) : "NULL");
        }
    }
    sqlite3_finalize(statement);
    sqlite3_close(db);
    return rows;
}

std::string queryValue(const std::filesystem::path& database, const std::string& sql) {
    const auto rows = queryRows(database, sql);
    if (rows.empty() || rows[0].empty()) throw std::runtime_error(sql + " returned no rows");
    return rows[0][0];
}

CommandResult runCommand(const std::string& commandLine, const ScratchDir& scratch) {
    const auto outputFile = scratch.path() / "command_output.txt";
    const int status = std::system((commandLine + " > '" + outputFile.string() + "' 2>&1").c_str());
    std::ifstream output(outputFile);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
            std::string(std::istreambuf_iterator<char>(output), {})};
}

namespace {

std::string commandLine(const std::filesystem::path& program, const std::string& databaseOption,
                        const std::filesystem::path& database,
                        const std::vector<std::filesystem::path>& logs) {
    std::string line =
        "'" + program.string() + "' " + databaseOption + "'" + database.string() + "'";
    for (const auto& log : logs) line += " '" + log.string() + "'";
    return line;
}

}  // namespace

CommandResult runStatisticsScript(const std::filesystem::path& database,
                                  const std::vector<std::filesystem::path>& logs,
                                  const ScratchDir& scratch) {
    return runCommand(commandLine(statisticsScript, "-d ", database, logs), scratch);
}

CommandResult runRoundTripCheck(const std::filesystem::path& database,
                                const std::vector<std::filesystem::path>& logs,
                                const ScratchDir& scratch) {
    return runCommand(commandLine(BENCH_MPI_ROUNDTRIP_CHECK, "", database, logs), scratch);
}

RunRecord makeRun(PropertyMap properties, std::vector<std::string> progressNames,
                  std::vector<std::vector<std::string>> progress) {
    RunRecord run;
    run.properties = std::move(properties);
    run.progressNames = std::move(progressNames);
    run.progress = std::move(progress);
    return run;
}

}  // namespace bench_mpi::test
