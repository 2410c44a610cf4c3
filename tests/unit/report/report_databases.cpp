#include "report_databases.hpp"

#include <cmath>

#include "bench_mpi/sqlite.hpp"

namespace bench_mpi::test {

std::string omplTables(const std::string& parameters, const std::string& runColumns,
                       const std::string& progressColumns) {
    std::string sql =
        "CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), "
        "totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER, "
        "version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, "
        "seed VARCHAR(24), setup TEXT" +
        (parameters.empty() ? "" : ", " + parameters) +
        ");\n"
        "CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, "
        "name VARCHAR(512) NOT NULL, settings TEXT);\n"
        "CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT, "
        "PRIMARY KEY (name, value));\n"
        "CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, "
        "plannerid INTEGER" +
        (runColumns.empty() ? "" : ", " + runColumns) + ");\n";
    if (!progressColumns.empty())
        sql += "CREATE TABLE progress (runid INTEGER, time REAL, " + progressColumns +
               ", PRIMARY KEY (runid, time));\n";
    return sql;
}

std::filesystem::path writeDatabase(const std::filesystem::path& file, const std::string& sql) {
    std::filesystem::remove(file);
    const sqlite::Database db = sqlite::Database::open(file, sqlite::Database::Access::Create);
    sqlite::execute(db.handle(), "BEGIN;\n" + sql + "\nCOMMIT;");
    return file;
}

namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

}  // namespace

std::filesystem::path writeRichStudy(const std::filesystem::path& file) {
    std::string sql =
        omplTables("passage REAL, world TEXT",
                   "solved BOOLEAN, time REAL, status ENUM, termination ENUM, best_cost REAL, "
                   "solution_length REAL, simplified_solution_length REAL, "
                   "correct_solution BOOLEAN, graph_states INTEGER, node_id INTEGER, note TEXT",
                   "best_cost REAL, iterations INTEGER");
    sql += R"(
CREATE TABLE bench_job (key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE bench_nodes (id INTEGER PRIMARY KEY AUTOINCREMENT, hostname TEXT, cpuinfo TEXT,
    cores INTEGER, memory_bytes INTEGER, os TEXT, ompl_version TEXT, bench_mpi_version TEXT,
    scheduler_job_id TEXT, isolation TEXT);
CREATE TABLE bench_console (runid INTEGER PRIMARY KEY, output TEXT);
INSERT INTO bench_job VALUES ('state', 'complete');
INSERT INTO bench_nodes VALUES (1, 'node-a', 'Model name: Test CPU', 2, 4000000000, 'Debian 12',
    '1.5.2', '0.1', '', 'pid namespace');
INSERT INTO bench_nodes VALUES (2, 'node-a', 'Model name: Test CPU', 2, 4000000000, 'Debian 12',
    '1.5.2', '0.1', '77', 'subreaper');
INSERT INTO enums VALUES ('status', 0, 'Unknown status'), ('status', 5, 'Approximate solution'),
    ('status', 6, 'Exact solution'), ('status', 4, 'Timeout'), ('status', 7, 'Crash');
INSERT INTO enums VALUES ('termination', 0, 'completed'), ('termination', 1, 'hard timeout'),
    ('termination', 2, 'memory limit'), ('termination', 3, 'signal');
INSERT INTO plannerConfigs (name, settings) VALUES ('geometric_RRT range=2', 'range = 2'),
    ('geometric_RRT range=4', 'range = 4'), ('geometric_RRTstar', 'range = 0'),
    ('geometric_PRM', 'max_nearest_neighbors = 8');
)";
    const double passages[] = {1, 2, 4};
    for (int e = 0; e < 3; ++e)
        sql +=
            "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, "
            "version, hostname, cpuinfo, date, seed, setup, passage, world) VALUES "
            "('maze_passage=" +
            number(passages[e]) +
            "', 12.5, 1, 1000, 8, 'OMPL 1.5.2', 'node-a', 'Test CPU', "
            "'2026-01-02 10:00:00', '2026', 'a maze', " +
            number(passages[e]) + ", 'a.obj');\n";
    sql +=
        "INSERT INTO experiments (name, version, passage) VALUES ('announced', 'OMPL 1.5.2', "
        "NULL);\n";
    int runId = 0;
    for (int e = 1; e <= 3; ++e)
        for (int p = 1; p <= 4; ++p)
            for (int k = 0; k < 8; ++k) {
                ++runId;
                const bool solved = (k + p) % 4 != 0;
                // Times that grow with the planner and the passage's narrowness, one outlier.
                double time = 0.05 * p + 0.01 * k + 0.02 * e;
                if (k == 7 && p == 1) time = 3;
                const bool hardTimeout = p == 4 && k == 0 && e == 1;
                const std::string cost = solved ? number(10.0 / (1 + k) + p) : "NULL";
                // RRT range=4's first run of each experiment: a path the check refused.
                const std::string correct = !solved ? "NULL" : p == 2 && k == 0 ? "0" : "1";
                sql +=
                    "INSERT INTO runs (experimentid, plannerid, solved, time, status, "
                    "termination, best_cost, solution_length, simplified_solution_length, "
                    "correct_solution, graph_states, node_id, note) VALUES (" +
                    std::to_string(e) + ", " + std::to_string(p) + ", " + (solved ? "1" : "0") +
                    ", " + (k == 3 && p == 2 ? "NULL" : number(time)) + ", " +
                    (solved ? "6" : "4") + ", " + (hardTimeout ? "1" : "0") + ", " + cost + ", " +
                    (solved ? number(20 + k) : "NULL") + ", " + (solved ? number(18 + k) : "NULL") +
                    ", " + correct + ", " + std::to_string(100 * p + k) + ", " +
                    std::to_string(1 + k % 2) + ", 'run " + std::to_string(runId) + "');\n";
                if (hardTimeout)
                    sql += "INSERT INTO bench_console VALUES (" + std::to_string(runId) +
                           ", 'planning...\nkilled at the time limit');\n";
                if (p == 3 && solved)
                    for (int j = 1; j <= 5; ++j)
                        sql += "INSERT INTO progress VALUES (" + std::to_string(runId) + ", " +
                               number(0.2 * j) + ", " + number(20.0 / j + k) + ", " +
                               std::to_string(50 * j) + ");\n";
            }
    return writeDatabase(file, sql);
}

std::filesystem::path writePlainStudy(const std::filesystem::path& file,
                                      const std::string& version) {
    std::string sql = omplTables("", "solved BOOLEAN, time REAL, status ENUM");
    sql +=
        "INSERT INTO enums VALUES ('status', 6, 'Exact solution'), ('status', 4, 'Timeout');\n"
        "INSERT INTO plannerConfigs (name, settings) VALUES ('geometric_RRTConnect', ''), "
        "('geometric_KPIECE1', '');\n"
        "INSERT INTO experiments (name, timelimit, version) VALUES ('maze', 1, '" +
        version + "');\n";
    for (int p = 1; p <= 2; ++p)
        for (int k = 0; k < 10; ++k)
            sql += "INSERT INTO runs (experimentid, plannerid, solved, time, status) VALUES (1, " +
                   std::to_string(p) + ", " + (k < 8 ? "1, " : "0, ") + number(0.1 * p + 0.01 * k) +
                   ", " + (k < 8 ? "6" : "4") + ");\n";
    return writeDatabase(file, sql);
}

std::filesystem::path writeProblemSet(const std::filesystem::path& file, int problems, int planners,
                                      int runs) {
    std::string sql =
        omplTables("", "solved BOOLEAN, time REAL, best_cost REAL, solution_length REAL");
    for (int s = 1; s <= planners; ++s)
        sql += "INSERT INTO plannerConfigs (name, settings) VALUES ('geometric_P" +
               std::to_string(s) + "', '');\n";
    for (int p = 1; p <= problems; ++p) {
        char name[32];
        std::snprintf(name, sizeof name, "problem%02d", p);
        sql += "INSERT INTO experiments (name, timelimit, version) VALUES ('" + std::string(name) +
               "', 1, 'OMPL 1.5.2');\n";
        for (int s = 1; s <= planners; ++s)
            for (int k = 0; k < runs; ++k) {
                const bool solved = (k * 7 + s * 3 + p) % 10 >= p % 5;
                const double time = solved ? 0.01 * (s + k) + 0.001 * p : 1;
                sql +=
                    "INSERT INTO runs (experimentid, plannerid, solved, time, best_cost, "
                    "solution_length) VALUES (" +
                    std::to_string(p) + ", " + std::to_string(s) + ", " + (solved ? "1" : "0") +
                    ", " + number(time) + ", " + (solved ? number(5 + s + k % 3) : "NULL") + ", " +
                    (solved ? number(6 + s + k % 3) : "NULL") + ");\n";
            }
    }
    return writeDatabase(file, sql);
}

}  // namespace bench_mpi::test
