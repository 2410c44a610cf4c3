// ompl_roundtrip_check OUR.db LOG [LOG...]
//
// Loads the logs with OMPL's own /usr/bin/ompl_benchmark_statistics into a fresh database and
// compares it with OUR.db: experiments (matched by name, every fixed column and every
// experiment property column both have, reals exactly),
// planner configurations, enums, the columns of runs and progress (name and declared type),
// and for each experiment and planner configuration the multiset of runs, each with its
// progress samples. Prints every difference. Exit status: 0 identical, 1 different, 2 the
// comparison could not be made.

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

const char* const statisticsScript = "/usr/bin/ompl_benchmark_statistics";
constexpr auto scriptTimeLimit = std::chrono::minutes(10);
// The closest-run hint compares each unmatched run with every unmatched run of the other side;
// beyond this many it would take too long to be a hint.
constexpr std::size_t closestRunSearchLimit = 1000;

// The experiments columns ompl_benchmark_statistics fills from a log's preamble (all but id).
const char* const experimentFields[] = {"name",     "totaltime", "timelimit", "memorylimit",
                                        "runcount", "version",   "hostname",  "cpuinfo",
                                        "date",     "seed",      "setup"};

struct CheckError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string quoted(const std::string& identifier) {
    std::string text = "\"";
    for (char c : identifier) text += c == '"' ? std::string("\"\"") : std::string(1, c);
    return text + "\"";
}

// Newlines shown as \n, so that one difference is one line.
std::string printable(const std::string& text) {
    std::string shown;
    for (char c : text) shown += c == '\n' ? std::string("\\n") : std::string(1, c);
    return shown;
}

class Database {
  public:
    explicit Database(const std::filesystem::path& file) : file_(file.string()) {
        if (sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
            fail("cannot open");
    }
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    ~Database() { sqlite3_close_v2(db_); }

    // Runs a query and hands each row to `onRow` as a prepared statement.
    template <class OnRow>
    void query(const std::string& sql, OnRow onRow) const {
        sqlite3_stmt* statement = nullptr;
        if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK)
            fail("cannot prepare " + sql);
        int rc;
        while ((rc = sqlite3_step(statement)) == SQLITE_ROW) onRow(statement);
        sqlite3_finalize(statement);
        if (rc != SQLITE_DONE) fail("cannot run " + sql);
    }

    // Column name -> declared type, in table order.
    std::vector<std::pair<std::string, std::string>> columns(const std::string& table) const {
        std::vector<std::pair<std::string, std::string>> result;
        query("PRAGMA table_info(" + quoted(table) + ")",
              [&](sqlite3_stmt* row) { result.emplace_back(text(row, 1), text(row, 2)); });
        return result;
    }

    static std::string text(sqlite3_stmt* row, int column) {
        const auto* value = sqlite3_column_text(row, column);
        return value ? std::string(reinterpret_cast<const char*>(value),
                                   static_cast<std::size_t>(sqlite3_column_bytes(row, column)))
                     : std::string();
    }

    // A value with its storage class, so that 3 (integer) and 3.0 (real) differ; reals in their
    // shortest exact form, so that any two different doubles differ.
    static std::string typedValue(sqlite3_stmt* row, int column) {
        switch (sqlite3_column_type(row, column)) {
            case SQLITE_NULL:
                return "NULL";
            case SQLITE_INTEGER:
                return "i:" + std::to_string(sqlite3_column_int64(row, column));
            case SQLITE_FLOAT: {
                char buffer[64];
                const auto end = std::to_chars(buffer, buffer + sizeof buffer,
                                               sqlite3_column_double(row, column))
                                     .ptr;
                return "r:" + std::string(buffer, end);
            }
            case SQLITE_TEXT:
                return "t:'" + printable(text(row, column)) + "'";
            default:
                return "blob(" + std::to_string(sqlite3_column_bytes(row, column)) + " bytes)";
        }
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw CheckError(file_ + ": " + what + ": " + sqlite3_errmsg(db_));
    }
    std::string file_;
    sqlite3* db_ = nullptr;
};

// Property columns of runs or progress: name -> declared type, without the fixed key columns.
using PropertyColumns = std::map<std::string, std::string>;

PropertyColumns propertyColumns(const Database& db, const std::string& table,
                                const std::set<std::string>& keys) {
    PropertyColumns columns;
    for (auto& [name, type] : db.columns(table))
        if (!keys.count(name)) columns.emplace(name, type);
    return columns;
}

// Everything compared, loaded from one database. Runs are compared over `runColumns` and
// `progressColumns`, the columns both databases have (their differences are reported apart).
struct Content {
    // By name: the fixed fields, then the experiment properties' values.
    std::map<std::string, std::vector<std::string>> experiments;
    std::set<std::string> plannerConfigs;        // "name | settings" of configs with runs
    std::set<std::string> unusedPlannerConfigs;  // configs no run refers to
    std::set<std::string> enums;
    // By "experiment / planner config": each run as "column=value" fields over the compared
    // columns, in column order, then its progress samples (sorted) as one last field.
    std::map<std::string, std::multiset<std::vector<std::string>>> runs;
    std::size_t runCount = 0;
    std::size_t progressCount = 0;
};

Content load(const Database& db, const PropertyColumns& experimentColumns,
             const PropertyColumns& runColumns, const PropertyColumns& progressColumns) {
    Content content;

    // Experiments are matched by name; a repeated name gets "#2", "#3", ... in id order.
    std::map<std::int64_t, std::string> experimentKey;
    std::string fields;
    for (const char* field : experimentFields) fields += std::string(", ") + field;
    for (const auto& column : experimentColumns) fields += ", " + quoted(column.first);
    db.query("SELECT id" + fields + " FROM experiments ORDER BY id", [&](sqlite3_stmt* row) {
        std::string key = Database::text(row, 1);
        for (int n = 2; content.experiments.count(key); ++n)
            key = Database::text(row, 1) + " #" + std::to_string(n);
        experimentKey[sqlite3_column_int64(row, 0)] = key;
        auto& values = content.experiments[key];
        for (int i = 1;
             i <= static_cast<int>(std::size(experimentFields) + experimentColumns.size()); ++i)
            values.push_back(Database::typedValue(row, i));
    });

    std::map<std::int64_t, std::string> plannerKey;
    db.query(
        "SELECT id, name, settings, id IN (SELECT plannerid FROM runs) FROM plannerConfigs",
        [&](sqlite3_stmt* row) {
            const auto key = Database::text(row, 1) + " | " + printable(Database::text(row, 2));
            plannerKey[sqlite3_column_int64(row, 0)] = key;
            (sqlite3_column_int(row, 3) ? content.plannerConfigs : content.unusedPlannerConfigs)
                .insert(key);
        });

    db.query("SELECT name, value, description FROM enums", [&](sqlite3_stmt* row) {
        content.enums.insert(Database::text(row, 0) + "|" + Database::typedValue(row, 1) + "|" +
                             Database::text(row, 2));
    });

    std::string progressList;
    for (const auto& column : progressColumns) progressList += ", " + quoted(column.first);
    std::map<std::int64_t, std::multiset<std::string>> samplesByRun;
    db.query("SELECT runid, time" + progressList + " FROM progress", [&](sqlite3_stmt* row) {
        std::string sample = "(time=" + Database::typedValue(row, 1);
        int index = 2;
        for (const auto& column : progressColumns)
            sample += ", " + column.first + "=" + Database::typedValue(row, index++);
        samplesByRun[sqlite3_column_int64(row, 0)].insert(sample + ")");
        ++content.progressCount;
    });

    std::string runList;
    for (const auto& column : runColumns) runList += ", " + quoted(column.first);
    db.query("SELECT id, experimentid, plannerid" + runList + " FROM runs", [&](sqlite3_stmt* row) {
        std::vector<std::string> run;
        int index = 3;
        for (const auto& column : runColumns)
            run.push_back(column.first + "=" + Database::typedValue(row, index++));
        std::string progress = "progress=[";
        for (const auto& sample : samplesByRun[sqlite3_column_int64(row, 0)]) progress += sample;
        run.push_back(progress + "]");
        const auto group = experimentKey[sqlite3_column_int64(row, 1)] + " / " +
                           plannerKey[sqlite3_column_int64(row, 2)];
        content.runs[group].insert(std::move(run));
        ++content.runCount;
    });
    return content;
}

// Collects and prints differences; `ours` is OUR.db, `theirs` the database made from the logs.
class Report {
  public:
    void difference(const std::string& what) {
        std::cout << "DIFFERENCE: " << what << '\n';
        ++differences_;
    }
    void note(const std::string& what) { std::cout << "note: " << what << '\n'; }
    std::size_t differences() const { return differences_; }

    template <class Set>
    void compareSets(const std::string& what, const Set& ours, const Set& theirs) {
        for (const auto& item : ours)
            if (!theirs.count(item)) difference(what + " only in ours: " + item);
        for (const auto& item : theirs)
            if (!ours.count(item)) difference(what + " only in the logs: " + item);
    }

  private:
    std::size_t differences_ = 0;
};

void compareColumns(Report& report, const std::string& table, const PropertyColumns& ours,
                    const PropertyColumns& theirs) {
    for (const auto& [name, type] : ours) {
        const auto found = theirs.find(name);
        if (found == theirs.end())
            report.difference(table + " column " + name + " " + type + " only in ours");
        else if (found->second != type)
            report.difference(table + " column " + name + " is " + type + " in ours, " +
                              found->second + " in the logs");
    }
    for (const auto& [name, type] : theirs)
        if (!ours.count(name))
            report.difference(table + " column " + name + " " + type + " only in the logs");
}

PropertyColumns commonColumns(const PropertyColumns& ours, const PropertyColumns& theirs) {
    PropertyColumns common;
    for (const auto& column : ours)
        if (theirs.count(column.first)) common.insert(column);
    return common;
}

void compareExperiments(Report& report, const Content& ours, const Content& theirs,
                        const PropertyColumns& experimentColumns) {
    std::vector<std::string> fields(std::begin(experimentFields), std::end(experimentFields));
    for (const auto& column : experimentColumns) fields.push_back(column.first);
    for (const auto& [name, values] : ours.experiments) {
        const auto found = theirs.experiments.find(name);
        if (found == theirs.experiments.end()) {
            report.difference("experiment " + name + " only in ours");
            continue;
        }
        for (std::size_t i = 0; i < values.size(); ++i)
            if (values[i] != found->second[i])
                report.difference("experiment " + name + " " + fields[i] + ": ours " + values[i] +
                                  ", logs " + found->second[i]);
    }
    for (const auto& entry : theirs.experiments)
        if (!ours.experiments.count(entry.first))
            report.difference("experiment " + entry.first + " only in the logs");
}

std::string joined(const std::vector<std::string>& fields) {
    std::string text;
    for (const auto& field : fields) text += (text.empty() ? "" : ", ") + field;
    return text;
}

// The fields in which `run` differs from the most similar of `candidates`.
std::string closestDifference(const std::vector<std::string>& run,
                              const std::multiset<std::vector<std::string>>& candidates) {
    const std::vector<std::string>* closest = nullptr;
    std::size_t fewest = run.size() + 1;
    for (const auto& candidate : candidates) {
        std::size_t differing = 0;
        for (std::size_t i = 0; i < run.size(); ++i) differing += run[i] != candidate[i];
        if (differing < fewest) {
            fewest = differing;
            closest = &candidate;
        }
    }
    std::string text;
    for (std::size_t i = 0; closest && i < run.size(); ++i)
        if (run[i] != (*closest)[i])
            text += (text.empty() ? "" : "; ") + run[i] + " (logs: " + (*closest)[i] + ")";
    return text;
}

void compareRuns(Report& report, const Content& ours, const Content& theirs) {
    std::set<std::string> groups;
    for (const auto& entry : ours.runs) groups.insert(entry.first);
    for (const auto& entry : theirs.runs) groups.insert(entry.first);
    const std::multiset<std::vector<std::string>> none;
    for (const auto& group : groups) {
        const auto& ourRuns = ours.runs.count(group) ? ours.runs.at(group) : none;
        const auto& theirRuns = theirs.runs.count(group) ? theirs.runs.at(group) : none;
        std::multiset<std::vector<std::string>> onlyOurs, onlyTheirs;
        std::set_difference(ourRuns.begin(), ourRuns.end(), theirRuns.begin(), theirRuns.end(),
                            std::inserter(onlyOurs, onlyOurs.end()));
        std::set_difference(theirRuns.begin(), theirRuns.end(), ourRuns.begin(), ourRuns.end(),
                            std::inserter(onlyTheirs, onlyTheirs.end()));
        for (const auto& run : onlyOurs) {
            report.difference("run only in ours (" + group + "): " + joined(run));
            if (!onlyTheirs.empty() && onlyTheirs.size() <= closestRunSearchLimit)
                report.note("closest run in the logs differs in: " +
                            closestDifference(run, onlyTheirs));
        }
        for (const auto& run : onlyTheirs)
            report.difference("run only in the logs (" + group + "): " + joined(run));
    }
}

// Runs the script with its output in `transcript`; fails if it fails or outlives the limit.
void runStatisticsScript(const std::filesystem::path& database,
                         const std::vector<std::string>& logs,
                         const std::filesystem::path& transcript) {
    std::vector<std::string> arguments = {statisticsScript, "-d", database.string()};
    arguments.insert(arguments.end(), logs.begin(), logs.end());
    std::vector<char*> argv;
    for (auto& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);

    std::cout.flush();
    const pid_t child = fork();
    if (child < 0) throw CheckError("cannot fork");
    if (child == 0) {
        const int output = open(transcript.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (output < 0 || dup2(output, STDOUT_FILENO) < 0 || dup2(output, STDERR_FILENO) < 0)
            _exit(127);
        execv(statisticsScript, argv.data());
        _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + scriptTimeLimit;
    int status = 0;
    while (waitpid(child, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(child, SIGKILL);
            waitpid(child, &status, 0);
            throw CheckError(std::string(statisticsScript) + " did not finish in " +
                             std::to_string(scriptTimeLimit.count()) +
                             " minutes (a block without |>>> makes it loop)");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::ifstream output(transcript);
        throw CheckError(std::string(statisticsScript) + " failed on the logs:\n" +
                         std::string(std::istreambuf_iterator<char>(output), {}));
    }
}

int check(const std::filesystem::path& ourFile, const std::vector<std::string>& logs,
          const std::filesystem::path& workDir) {
    if (!std::filesystem::exists(ourFile)) throw CheckError(ourFile.string() + " does not exist");
    const auto theirFile = workDir / "from_logs.db";
    runStatisticsScript(theirFile, logs, workDir / "script_output.txt");

    const Database ourDb(ourFile), theirDb(theirFile);
    Report report;

    std::map<std::string, std::string> ourExperimentColumns, theirExperimentColumns;
    for (auto& column : ourDb.columns("experiments")) ourExperimentColumns.insert(column);
    for (auto& column : theirDb.columns("experiments")) theirExperimentColumns.insert(column);
    compareColumns(report, "experiments", ourExperimentColumns, theirExperimentColumns);
    std::set<std::string> experimentKeys(std::begin(experimentFields), std::end(experimentFields));
    experimentKeys.insert("id");
    const auto experimentColumns =
        commonColumns(propertyColumns(ourDb, "experiments", experimentKeys),
                      propertyColumns(theirDb, "experiments", experimentKeys));

    const auto ourRunColumns = propertyColumns(ourDb, "runs", {"id", "experimentid", "plannerid"});
    const auto theirRunColumns =
        propertyColumns(theirDb, "runs", {"id", "experimentid", "plannerid"});
    const auto ourProgressColumns = propertyColumns(ourDb, "progress", {"runid", "time"});
    const auto theirProgressColumns = propertyColumns(theirDb, "progress", {"runid", "time"});
    compareColumns(report, "runs", ourRunColumns, theirRunColumns);
    compareColumns(report, "progress", ourProgressColumns, theirProgressColumns);

    const auto runColumns = commonColumns(ourRunColumns, theirRunColumns);
    const auto progressColumns = commonColumns(ourProgressColumns, theirProgressColumns);
    const auto ours = load(ourDb, experimentColumns, runColumns, progressColumns);
    const auto theirs = load(theirDb, experimentColumns, runColumns, progressColumns);

    compareExperiments(report, ours, theirs, experimentColumns);
    report.compareSets("planner config", ours.plannerConfigs, theirs.plannerConfigs);
    for (const auto& config : ours.unusedPlannerConfigs)
        report.note("planner config without runs (no log can hold it): " + config);
    report.compareSets("enum value", ours.enums, theirs.enums);
    compareRuns(report, ours, theirs);

    if (report.differences() > 0) {
        std::cout << report.differences() << " difference(s) between " << ourFile.string()
                  << " and the logs\n";
        return 1;
    }
    std::cout << "identical: " << ours.experiments.size() << " experiments, "
              << ours.plannerConfigs.size() << " planner configs, " << ours.runCount << " runs, "
              << ours.progressCount << " progress rows compared\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::cerr << "usage: ompl_roundtrip_check OUR.db LOG [LOG...]\n"
                     "Loads the logs with "
                  << statisticsScript
                  << " and compares the result with OUR.db.\n"
                     "Values print as i:<integer>, r:<real>, t:'<text>' or NULL.\n";
        return 2;
    }
    if (access(statisticsScript, X_OK) != 0) {
        std::cerr << "ompl_roundtrip_check: " << statisticsScript
                  << " is missing (Debian package ompl-demos)\n";
        return 2;
    }
    std::string workDir =
        (std::filesystem::temp_directory_path() / "ompl_roundtrip_XXXXXX").string();
    if (!mkdtemp(workDir.data())) {
        std::cerr << "ompl_roundtrip_check: cannot create a folder in "
                  << std::filesystem::temp_directory_path() << '\n';
        return 2;
    }
    int status = 2;
    try {
        status = check(argv[1], std::vector<std::string>(argv + 2, argv + argc), workDir);
    } catch (const std::exception& error) {
        std::cerr << "ompl_roundtrip_check: " << error.what() << '\n';
    }
    std::error_code ignored;
    std::filesystem::remove_all(workDir, ignored);
    return status;
}
