#include "generated_suite.hpp"

#include <random>
#include <string>

#include "bench_mpi/sqlite.hpp"

namespace bench_mpi::perf {

namespace {

constexpr int kPlanners = 10;
constexpr int kOptimizingPlanners = 2;  // the last two
constexpr int kProgressSamples = 10;
constexpr double kTimeLimit = 10;

}  // namespace

void writeGeneratedSuite(const std::filesystem::path& file, std::size_t problems,
                         std::size_t runs) {
    std::filesystem::remove(file);
    auto db = sqlite::Database::open(file, sqlite::Database::Access::Create);
    sqlite::execute(db.handle(), R"(
        CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
            totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
            version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME,
            seed VARCHAR(24), setup TEXT, goal_x REAL);
        CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT,
            name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER,
            plannerid INTEGER, solved BOOLEAN, time REAL, best_cost REAL);
        CREATE TABLE progress (runid INTEGER, time REAL, best_cost REAL,
            PRIMARY KEY (runid, time));)");
    sqlite::Transaction transaction(db.handle());
    sqlite::Statement experiment(db.handle(),
                                 "INSERT INTO experiments (name, timelimit, version, goal_x) "
                                 "VALUES (?, ?, 'OMPL 1.5.2', ?)");
    for (std::size_t p = 1; p <= problems; ++p)
        experiment.restart()
            .bindAll("set_goal_x=" + std::to_string(p), kTimeLimit, static_cast<double>(p))
            .run();
    sqlite::Statement planner(db.handle(),
                              "INSERT INTO plannerConfigs (name, settings) VALUES (?, '')");
    for (int s = 1; s <= kPlanners; ++s)
        planner.restart().bindAll("geometric_Planner" + std::to_string(s)).run();

    sqlite::Statement run(db.handle(),
                          "INSERT INTO runs (id, experimentid, plannerid, solved, time, "
                          "best_cost) VALUES (?, ?, ?, ?, ?, ?)");
    sqlite::Statement sample(db.handle(),
                             "INSERT INTO progress (runid, time, best_cost) VALUES (?, ?, ?)");
    std::mt19937_64 random(2026);
    std::lognormal_distribution<double> time(0, 1);
    std::uniform_real_distribution<double> unit(0, 1);
    // Round robin over the problems and planners, as a job stores its runs.
    for (std::size_t i = 0; i < runs; ++i) {
        const auto problem = static_cast<std::int64_t>(i % problems + 1);
        const auto plannerId = static_cast<std::int64_t>(i / problems % kPlanners + 1);
        const double hardness = static_cast<double>(problem % 7) / 10;
        const bool solved = unit(random) > hardness + 0.05 * static_cast<double>(plannerId % 4);
        const double seconds = solved ? std::min(kTimeLimit, time(random)) : kTimeLimit;
        const bool optimizing = plannerId > kPlanners - kOptimizingPlanners;
        double cost = 10 + 10 * unit(random);
        const auto runId = static_cast<std::int64_t>(i + 1);
        run.restartUnbound().bindAll(runId, problem, plannerId, std::int64_t{solved}, seconds);
        if (optimizing && solved) run.bind(6, cost * 0.8);
        run.run();
        if (!optimizing) continue;
        for (int k = 1; k <= kProgressSamples; ++k) {
            const double at = kTimeLimit * k / kProgressSamples;
            sample.restartUnbound().bindAll(runId, at);
            if (solved && at >= seconds) sample.bind(3, cost *= 0.98);
            sample.run();
        }
    }
    transaction.commit();
}

}  // namespace bench_mpi::perf
