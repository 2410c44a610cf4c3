#!/usr/bin/python3
"""A database of several problem sets and numpy's and scipy's values of their suite views
(suite_oracle.py), for suite_test.

Usage: /usr/bin/python3 suite_cases.py DATABASE EXPECTED (Debian's python3-scipy and numpy).
CTest runs it before the suite tests. The database has OMPL's schema with an experiment
parameter goal_x, so that the experiments "maze_goal_x=1" ... "maze_goal_x=6" form the suite
"maze", "tie_goal_x=1" and "tie_goal_x=2" the suite "tie" (three planners with the same runs:
all ties), "solo_goal_x=1" ... "solo_goal_x=3" the suite "solo" (a single planner); every
experiment together is "all experiments" (no problem that every planner ran). Planners: RRT
and PRM (random times, ties, some unsolved, a few solved NULL and solved runs without a time),
Never (never solves), RRTstar (optimizing: best cost progress, some samples NULL or infinite),
EST (only in "tie"), Solo (only in "solo"). The suite "one" is maze_goal_x=1 alone, and "maze
by best cost" the maze suite with the run attribute best_cost as its cost.

EXPECTED has one value a line, tab-separated: the suite's name, what, then its fields;
numbers are repr()s ("inf" infinite, "nan" none).
"""

import math
import os
import random
import sqlite3
import sys

import suite_oracle

PLANNERS = ["geometric_RRT", "geometric_PRM", "geometric_Never", "geometric_RRTstar",
            "geometric_EST", "geometric_Solo"]
TIME_LIMITS = {"maze": 5.0, "tie": 2.0, "solo": 3.0}


def experiments():
    """(name, set, goal_x, time limit) of every experiments row, in row order."""
    rows = []
    for problem_set, count in (("maze", 6), ("tie", 2), ("solo", 3)):
        for i in range(1, count + 1):
            rows.append((f"{problem_set}_goal_x={i}", problem_set, float(i),
                         TIME_LIMITS[problem_set]))
    return rows


def planners_of(problem_set):
    return {"maze": [0, 1, 2, 3], "tie": [0, 1, 4], "solo": [5]}[problem_set]


def make_runs(rng, problem_set, planner, limit):
    """[(solved, time, best cost, progress [(time, cost)])] of one planner on one problem."""
    runs = []
    if problem_set == "tie":
        return [(1, 1.0, None, []) for _ in range(4)]
    count = rng.randint(6, 12)
    hardness = rng.choice([0.2, 0.5, 0.9])
    for _ in range(count):
        if PLANNERS[planner] == "geometric_Never":
            runs.append((0, limit, None, []))
            continue
        solved = 1 if rng.random() < (1 - hardness if planner != 1 else 0.8 - hardness / 2) else 0
        time = round(rng.lognormvariate(-0.5 + planner * 0.3, 0.6), 1) if solved else limit
        time = min(time, limit)
        if rng.random() < 0.05:
            solved = None  # neither solved nor unsolved
        if solved == 1 and rng.random() < 0.05:
            time = None  # a solved run without a time
        progress, best = [], None
        if PLANNERS[planner] == "geometric_RRTstar":
            cost = None
            for k in range(1, int(limit / 0.5) + 1):
                t = 0.5 * k - rng.random() * 0.1
                if cost is None and rng.random() < 0.4:
                    cost = round(rng.uniform(10, 20), 2)
                elif cost is not None and rng.random() < 0.5:
                    cost = round(cost * rng.uniform(0.85, 1.0), 2)
                value = cost
                if value is None and rng.random() < 0.5:
                    value = math.inf  # stored as REAL inf: no solution yet
                progress.append((round(t, 3), value))
            best = cost
        runs.append((solved, time, best, progress))
    return runs


def write_database(path, rng):
    if os.path.exists(path):
        os.remove(path)
    db = sqlite3.connect(path)
    db.executescript("""
        CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
            totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
            version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME,
            seed VARCHAR(24), setup TEXT, goal_x REAL);
        CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT,
            name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER,
            plannerid INTEGER, solved BOOLEAN, time REAL, best_cost REAL);
        CREATE TABLE progress (runid INTEGER, time REAL, best_cost REAL,
            PRIMARY KEY (runid, time));""")
    for name, _, goal_x, limit in experiments():
        db.execute("INSERT INTO experiments (name, timelimit, version, goal_x) "
                   "VALUES (?, ?, 'OMPL 1.5.2', ?)", (name, limit, goal_x))
    for name in PLANNERS:
        db.execute("INSERT INTO plannerConfigs (name, settings) VALUES (?, '')", (name,))
    runs = {}  # (row, planner) -> runs
    # Runs go in round robin, as a job stores them: not in stretches of one planner.
    pending = []
    for row, (_, problem_set, _, limit) in enumerate(experiments()):
        for planner in planners_of(problem_set):
            runs[row, planner] = make_runs(rng, problem_set, planner, limit)
            pending += [(row, planner, run) for run in runs[row, planner]]
    rng.shuffle(pending)
    for row, planner, (solved, time, best, progress) in pending:
        cursor = db.execute("INSERT INTO runs (experimentid, plannerid, solved, time, best_cost) "
                            "VALUES (?, ?, ?, ?, ?)", (row + 1, planner + 1, solved, time, best))
        db.executemany("INSERT INTO progress (runid, time, best_cost) VALUES (?, ?, ?)",
                       [(cursor.lastrowid, t, c) for t, c in progress])
    db.commit()


def main():
    database, expected = sys.argv[1], sys.argv[2]
    write_database(database, random.Random(2121))
    study = suite_oracle.read_study(database)  # the oracle reads what was written, as the suite
    rows = experiments()
    of_set = lambda problem_set: [i for i, r in enumerate(rows) if r[1] == problem_set]
    with open(expected, "w") as out:
        for name in ("maze", "tie", "solo"):
            suite_oracle.suite_values(out, name, of_set(name), study)
        suite_oracle.suite_values(out, "all experiments", list(range(len(rows))), study)
        suite_oracle.suite_values(out, "one", [0], study)
        suite_oracle.suite_values(out, "maze by best cost", of_set("maze"), study,
                                  cost="best_cost")


if __name__ == "__main__":
    main()
