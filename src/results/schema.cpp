#include "schema.hpp"

#include <algorithm>

#include "bench_mpi/sqlite.hpp"
#include "property_column.hpp"

namespace bench_mpi::results {

namespace {

// Verbatim from readBenchmarkLog() of the script.
const char* const omplTables = R"(CREATE TABLE IF NOT EXISTS experiments
        (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
        totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
        version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
        date DATETIME, seed VARCHAR(24), setup TEXT);
        CREATE TABLE IF NOT EXISTS plannerConfigs
        (id INTEGER PRIMARY KEY AUTOINCREMENT,
        name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE IF NOT EXISTS enums
        (name VARCHAR(512), value INTEGER, description TEXT,
        PRIMARY KEY (name, value));
        CREATE TABLE IF NOT EXISTS runs
        (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
        FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
        FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
        CREATE TABLE IF NOT EXISTS progress
        (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
        FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE))";

// bench_job: job-level facts. bench_planner_properties: the run and progress property names
// each planner configuration used in each experiment, which the log headers list even when
// every value of a property is NULL. bench_nodes: one row per machine that ran tasks (runs
// name it in their node_id column); bench_workers: the ranks that ran on each;
// bench_console: the end of what a run printed, for runs that did not end normally. (SQLite
// stores "CREATE TABLE name ...", without IF NOT EXISTS, whichever way a table was made.)
const char* const benchTables =
    R"(CREATE TABLE IF NOT EXISTS bench_job (key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE IF NOT EXISTS bench_nodes
        (id INTEGER PRIMARY KEY AUTOINCREMENT, hostname TEXT, cpuinfo TEXT, cores INTEGER,
        memory_bytes INTEGER, os TEXT, ompl_version TEXT, bench_mpi_version TEXT,
        scheduler_job_id TEXT, isolation TEXT);
CREATE TABLE IF NOT EXISTS bench_console
        (runid INTEGER PRIMARY KEY, output TEXT,
        FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS bench_workers
        (rank INTEGER, nodeid INTEGER, pid INTEGER, joined DATETIME,
        FOREIGN KEY (nodeid) REFERENCES bench_nodes(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS bench_planner_properties
        (experimentid INTEGER, plannerid INTEGER, kind TEXT, name TEXT,
        PRIMARY KEY (experimentid, plannerid, kind, name),
        FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
        FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE))";

// Verbatim from computeViews() of the script (its s0, s1 and s2 strings); `totalTime` is the
// term that selects total_time.
std::string runsWithTotalTime(const std::string& totalTime) {
    return R"(SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,
            solved, )" +
           totalTime +
           R"(
            FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
            ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)";
}

std::string perExperimentView(const std::string& runs) {
    const std::string averages =
        R"(SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved,
        AVG(total_time) AS avg_total_time
        FROM ()" +
        runs + R"() GROUP BY plannerid, experimentid)";
    return R"(SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time
        FROM ()" +
           averages + R"() GROUP BY plannerName, experimentid ORDER BY avg_solved DESC,
        avg_total_time ASC)";
}

std::string overallView(const std::string& runs) {
    const std::string averages = R"(SELECT plannerid, plannerName, AVG(solved) AS avg_solved,
        AVG(total_time) AS avg_total_time
        FROM ()" + runs + R"() GROUP BY plannerid)";
    return R"(SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time
        FROM ()" +
           averages + R"() GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC)";
}

}  // namespace

void createMissingTables(sqlite3* db) {
    sqlite::execute(db, omplTables);
    sqlite::execute(db, benchTables);
}

void rebuildOmplViews(sqlite3* db) {
    const auto columns = sqlite::tableColumns(db, "runs");
    auto has = [&](const char* name) {
        return std::any_of(columns.begin(), columns.end(),
                           [&](const sqlite::TableColumn& column) { return column.name == name; });
    };
    // The script's --moveit views read MoveIt's total_time column; it picks them by its flag,
    // we by the columns: a database of MoveIt logs alone has total_time and no time.
    const auto runs =
        runsWithTotalTime(has("simplification_time") ? "time + simplification_time AS total_time"
                          : has("time") || !has("total_time") ? "time AS total_time"
                                                              : "total_time");
    sqlite::execute(db, "DROP VIEW IF EXISTS bestPlannerConfigsPerExperiment");
    sqlite::execute(db, "CREATE VIEW IF NOT EXISTS bestPlannerConfigsPerExperiment AS " +
                            perExperimentView(runs));
    sqlite::execute(db, "DROP VIEW IF EXISTS bestPlannerConfigs");
    sqlite::execute(db, "CREATE VIEW IF NOT EXISTS bestPlannerConfigs AS " + overallView(runs));
}

const std::vector<std::string>& experimentValueColumns() {
    static const std::vector<std::string> columns = {
        "name",     "totaltime", "timelimit", "memorylimit", "runcount", "version",
        "hostname", "cpuinfo",   "date",      "seed",        "setup"};
    return columns;
}

std::vector<sqlite::TableColumn> experimentPropertyColumns(sqlite3* db) {
    const auto& fixed = experimentValueColumns();
    std::vector<sqlite::TableColumn> properties;
    for (auto& column : sqlite::tableColumns(db, "experiments")) {
        const auto key = columnKey(column.name);
        if (key != "id" && std::find(fixed.begin(), fixed.end(), key) == fixed.end())
            properties.push_back(std::move(column));
    }
    return properties;
}

}  // namespace bench_mpi::results
