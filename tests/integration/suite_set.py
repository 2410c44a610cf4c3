"""A problem set as big as a robot's MotionBenchMaker set, for the report's Suite section.

    suite_set.py DATABASE PROBLEMS PLANNERS RUNS

Writes a database of OMPL's schema (the tables `bench_mpi import` makes of a log) with
PROBLEMS experiments "problem0001", ... of 1 s time limit, PLANNERS planners named as OMPL's
and RUNS runs of each on each: solved, time and status, problems of varying difficulty and
planners of varying skill, from a fixed seed.
"""
import random
import sqlite3
import sys

NAMES = ["RRTConnect", "KPIECE1", "PRM", "RRT", "EST", "SBL", "LBKPIECE1", "BKPIECE1", "STRIDE",
         "PDST", "BiEST", "ProjEST", "LazyPRM", "TRRT", "BiTRRT"]


def main():
    database, problems, planners, runs = sys.argv[1], *map(int, sys.argv[2:5])
    rng = random.Random(2121)
    db = sqlite3.connect(database)
    db.executescript("""
        CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
            totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
            version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME,
            seed VARCHAR(24), setup TEXT);
        CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT,
            name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT,
            PRIMARY KEY (name, value));
        CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER,
            plannerid INTEGER, solved BOOLEAN, time REAL, status ENUM);
        INSERT INTO enums VALUES ('status', 4, 'Timeout'), ('status', 6, 'Exact solution');""")
    skill = [0.55 + 0.45 * rng.random() for _ in range(planners)]
    speed = [0.5 + 2 * rng.random() for _ in range(planners)]
    for s in range(planners):
        name = NAMES[s] if s < len(NAMES) else f"Planner{s + 1}"
        db.execute("INSERT INTO plannerConfigs (name, settings) VALUES (?, '')",
                   ("geometric_" + name,))
    rows = []
    for p in range(problems):
        db.execute("INSERT INTO experiments (name, timelimit, memorylimit, runcount, version) "
                   "VALUES (?, 1, 1000, ?, 'OMPL 1.5.2')", (f"problem{p + 1:04d}", runs))
        difficulty = rng.random() ** 2
        for s in range(planners):
            for _ in range(runs):
                solved = rng.random() < skill[s] - 0.6 * difficulty + 0.3
                time = 0.01 * speed[s] * (1 + 20 * difficulty) * rng.lognormvariate(0, 0.5)
                time = min(1.0, time) if solved else 1.0
                rows.append((p + 1, s + 1, int(solved), time, 6 if solved else 4))
    db.executemany("INSERT INTO runs (experimentid, plannerid, solved, time, status) "
                   "VALUES (?, ?, ?, ?, ?)", rows)
    db.commit()


main()
