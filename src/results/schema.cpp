#include "schema.hpp"

#include <algorithm>

#include "bench_mpi/records.hpp"
#include "sqlite_statement.hpp"

namespace bench_mpi::detail {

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
// bench_console: the end of what a run printed, for runs that did not end normally.
const char* const benchTables = R"(CREATE TABLE bench_job (key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE bench_nodes
        (id INTEGER PRIMARY KEY AUTOINCREMENT, hostname TEXT, cpuinfo TEXT, cores INTEGER,
        memory_bytes INTEGER, os TEXT, ompl_version TEXT, bench_mpi_version TEXT,
        scheduler_job_id TEXT);
CREATE TABLE bench_console
        (runid INTEGER PRIMARY KEY, output TEXT,
        FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
CREATE TABLE bench_workers
        (rank INTEGER, nodeid INTEGER, pid INTEGER, joined DATETIME,
        FOREIGN KEY (nodeid) REFERENCES bench_nodes(id) ON DELETE CASCADE);
CREATE TABLE bench_planner_properties
        (experimentid INTEGER, plannerid INTEGER, kind TEXT, name TEXT,
        PRIMARY KEY (experimentid, plannerid, kind, name),
        FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
        FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE))";

// Verbatim from computeViews() of the script (its s0, s1 and s2 strings).
std::string runsWithTotalTime(bool withSimplificationTime) {
    return std::string(R"(SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,
            solved, )") +
           (withSimplificationTime ? "time + simplification_time AS total_time"
                                   : "time AS total_time") +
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

void createSchema(sqlite3* db) {
    execute(db, omplTables);
    execute(db, benchTables);
    Statement insertEnum(db, "INSERT INTO enums VALUES (?, ?, ?)");
    // OMPL's status, and bench_mpi's termination reason (records.hpp).
    for (const auto& [name, values] : {std::make_pair("status", &plannerStatusNames()),
                                       std::make_pair("termination", &terminationNames())}) {
        for (std::size_t value = 0; value < values->size(); ++value)
            insertEnum.reset()
                .bind(1, std::string(name))
                .bind(2, static_cast<std::int64_t>(value))
                .bind(3, (*values)[value])
                .run();
    }
}

void rebuildOmplViews(sqlite3* db) {
    const auto columns = tableColumns(db, "runs");
    const bool withSimplificationTime =
        std::any_of(columns.begin(), columns.end(),
                    [](const TableColumn& column) { return column.name == "simplification_time"; });
    const auto runs = runsWithTotalTime(withSimplificationTime);
    execute(db, "DROP VIEW IF EXISTS bestPlannerConfigsPerExperiment");
    execute(db, "CREATE VIEW IF NOT EXISTS bestPlannerConfigsPerExperiment AS " +
                    perExperimentView(runs));
    execute(db, "DROP VIEW IF EXISTS bestPlannerConfigs");
    execute(db, "CREATE VIEW IF NOT EXISTS bestPlannerConfigs AS " + overallView(runs));
}

std::vector<TableColumn> tableColumns(sqlite3* db, const std::string& table) {
    Statement info(db, "PRAGMA table_info(" + quoted(table) + ")");
    std::vector<TableColumn> columns;
    while (info.step()) columns.push_back({info.columnText(1), info.columnText(2)});
    return columns;
}

}  // namespace bench_mpi::detail
