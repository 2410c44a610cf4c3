#include "store_test_tools.hpp"

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace bench_mpi::test {

namespace {

// Runs `sql` on a new connection to `database`, handing each row to `onRow`.
template <class OnRow>
void forEachRow(const std::filesystem::path& database, const std::string& sql, OnRow onRow) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        throw std::runtime_error("cannot open " + database.string());
    }
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
        const std::string message = sqlite3_errmsg(db);
        sqlite3_close(db);
        throw std::runtime_error(sql + ": " + message);
    }
    while (sqlite3_step(statement) == SQLITE_ROW) onRow(statement);
    sqlite3_finalize(statement);
    sqlite3_close(db);
}

std::string typedValue(sqlite3_stmt* row, int column) {
    const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(row, column));
    switch (sqlite3_column_type(row, column)) {
        case SQLITE_NULL:
            return "NULL";
        case SQLITE_INTEGER:
            return "i:" + std::string(text);
        case SQLITE_FLOAT: {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.17g", sqlite3_column_double(row, column));
            return std::string("r:") + buffer;
        }
        case SQLITE_TEXT:
            return "t:'" + std::string(text) + "'";
        default:
            return "blob";
    }
}

}  // namespace

std::vector<std::vector<std::string>> queryRows(const std::filesystem::path& database,
                                                const std::string& sql) {
    std::vector<std::vector<std::string>> rows;
    forEachRow(database, sql, [&](sqlite3_stmt* statement) {
        auto& row = rows.emplace_back();
        for (int i = 0; i < sqlite3_column_count(statement); ++i) {
            const auto* text = sqlite3_column_text(statement, i);
            row.push_back(text ? reinterpret_cast<const char*>(text) : "NULL");
        }
    });
    return rows;
}

std::vector<std::vector<std::string>> typedRows(const std::filesystem::path& database,
                                                const std::string& sql) {
    std::vector<std::vector<std::string>> rows;
    forEachRow(database, sql, [&](sqlite3_stmt* statement) {
        auto& row = rows.emplace_back();
        for (int i = 0; i < sqlite3_column_count(statement); ++i)
            row.push_back(typedValue(statement, i));
    });
    return rows;
}

namespace {

std::string joined(const std::vector<std::string>& values) {
    std::string text;
    for (const auto& value : values) text += (text.empty() ? "" : " | ") + value;
    return text;
}

std::vector<std::vector<std::string>> schemaObjects(const std::filesystem::path& database,
                                                    const std::string& type) {
    return queryRows(
        database, "SELECT name, sql FROM sqlite_master WHERE type = '" + type + "' ORDER BY name");
}

}  // namespace

std::string databaseDump(const std::filesystem::path& database) {
    std::string dump;
    for (const auto& object :
         queryRows(database, "SELECT type, name, sql FROM sqlite_master ORDER BY type, name")) {
        dump += joined(object) + "\n";
        if (object[0] != "table") continue;
        for (const auto& row :
             typedRows(database, "SELECT * FROM \"" + object[1] + "\" ORDER BY rowid"))
            dump += "  " + joined(row) + "\n";
    }
    return dump;
}

std::vector<std::string> differencesFrom(const std::filesystem::path& ours,
                                         const std::filesystem::path& theirs) {
    std::vector<std::string> differences;
    for (const auto& table : schemaObjects(theirs, "table")) {
        const std::string name = table[0];
        for (const auto& [what, sql] :
             {std::make_pair("columns", "PRAGMA table_info(\"" + name + "\")"),
              std::make_pair("rows", "SELECT * FROM \"" + name + "\" ORDER BY rowid")}) {
            const auto ourRows = typedRows(ours, sql), theirRows = typedRows(theirs, sql);
            for (std::size_t i = 0; i < std::max(ourRows.size(), theirRows.size()); ++i) {
                const auto ourRow = i < ourRows.size() ? joined(ourRows[i]) : "(none)";
                const auto theirRow = i < theirRows.size() ? joined(theirRows[i]) : "(none)";
                if (ourRow != theirRow)
                    differences.push_back(name + " " + what + " " + std::to_string(i) + ": ours " +
                                          ourRow + ", theirs " + theirRow);
            }
        }
    }
    const auto ourViews = schemaObjects(ours, "view"), theirViews = schemaObjects(theirs, "view");
    if (ourViews != theirViews) differences.push_back("the views differ");
    return differences;
}

std::vector<std::string> filesIn(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

bool diesOfASignal(const std::function<void()>& work) {
    const pid_t child = fork();
    if (child < 0) throw std::runtime_error("cannot fork");
    if (child == 0) {
        work();
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    return WIFSIGNALED(status);
}

std::filesystem::path testData(const std::string& name) {
    return std::filesystem::path(BENCH_MPI_TEST_DATA) / name;
}

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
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

std::filesystem::path scriptDatabase(const std::string& name,
                                     const std::vector<std::filesystem::path>& logs,
                                     const ScratchDir& scratch, const std::string& options) {
    const auto database = scratch.path() / name;
    const auto result =
        runCommand(commandLine(statisticsScript, options + (options.empty() ? "" : " ") + "-d ",
                               database, logs),
                   scratch);
    if (result.exitStatus != 0)
        throw std::runtime_error("ompl_benchmark_statistics failed: " + result.output);
    return database;
}

CommandResult runRoundTripCheck(const std::filesystem::path& database,
                                const std::vector<std::filesystem::path>& logs,
                                const ScratchDir& scratch) {
    return runCommand(commandLine(BENCH_MPI_ROUNDTRIP_CHECK, "", database, logs), scratch);
}

ExperimentRow mazeExperimentRow(const std::string& host) {
    ExperimentRow row;
    row.name = "maze";
    row.totalTime = 3;
    row.timeLimit = 1;
    row.memoryLimit = 1000;
    row.runCount = 3;
    row.version = "OMPL 1.5.2";
    row.hostname = host;
    row.date = "2024-01-31 14:05:09";
    row.seed = "11";
    row.setup = "setup\n";
    return row;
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
