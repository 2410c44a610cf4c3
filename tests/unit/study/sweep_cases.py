#!/usr/bin/python3
"""A database with sweeps and scipy's statistics of each swept value, for study_test.

Usage: /usr/bin/python3 sweep_cases.py DATABASE EXPECTED (Debian's python3-scipy and numpy).
CTest runs it before the study tests. The database has OMPL's schema with experiment
parameters passage REAL (3 values), count INTEGER (2), world STRING, constant REAL (1 value)
and goal_theta REAL (of an experiment without runs),
and planners named by their values ("geometric_RRT range=2", "geometric_RRT goal_bias=0.05
range=4", ...) and others ("geometric_RRT fast", "geometric_KPIECE1 range=wide"); runs with
random times (ties, NULLs, groups under 6 values) and successes (NULLs too). EXPECTED has one
line per sweep, line and value, tab-separated: source, key, line, value, runs, then scipy's
median, its interval's low and high, the successes, the runs with a solved value, and the
Wilson interval's low and high ("none" for no value). Numbers are repr()s.
"""

import os
import random
import sqlite3
import sys

import numpy
import scipy.stats

PLANNERS = ["geometric_RRT range=2", "geometric_RRT range=4", "geometric_RRT range=8",
            "geometric_RRT goal_bias=0.05 range=4", "geometric_RRT fast",
            "geometric_KPIECE1 range=wide", "geometric_RRTConnect"]
# Each planner's line and value in the sweep over range (None: not in it).
RANGE_SWEEP = {0: ("RRT", 2.0), 1: ("RRT", 4.0), 2: ("RRT", 8.0), 3: ("RRT goal_bias=0.05", 4.0)}
EXPERIMENTS = [  # name, passage, count, world
    ("narrow_passage=1.5_count=1", 1.5, 1, "a.obj"), ("narrow_passage=1.5_count=2", 1.5, 2, "a.obj"),
    ("narrow_passage=2_count=1", 2.0, 1, "b.obj"), ("narrow_passage=2_count=2", 2.0, 2, "b.obj"),
    ("narrow_passage=3_count=1", 3.0, 1, "c.obj"), ("narrow_passage=3_count=2", 3.0, 2, "c.obj")]


def run_values(rng, count):
    shape = rng.choice(["continuous", "rounded", "few"])
    times = []
    for _ in range(count):
        if rng.random() < 0.1:
            times.append(None)
        elif shape == "continuous":
            times.append(rng.lognormvariate(0, 1))
        elif shape == "rounded":
            times.append(round(rng.lognormvariate(0, 1), 1))
        else:
            times.append(float(rng.randint(1, 3)))
    solved = [rng.choice([0, 1, 1, None]) for _ in range(count)]
    return times, solved


def expected_line(out, source, key, line, value, runs):
    times = sorted(t for t, _ in runs if t is not None)
    known = [s for _, s in runs if s is not None]
    fields = [source, key, line, repr(value), len(runs)]
    if times:
        m = len(times)
        j = 0  # the largest j with P(B <= j-1) <= 0.025, B ~ Binomial(m, 1/2)
        while j + 1 <= m and scipy.stats.binom.cdf(j, m, 0.5) <= 0.025:
            j += 1
        fields += [repr(float(numpy.median(times)))]
        fields += [repr(times[j - 1]), repr(times[m - j])] if j >= 1 else ["none", "none"]
    else:
        fields += ["none", "none", "none"]
    fields += [sum(known), len(known)]
    if known:
        interval = scipy.stats.binomtest(sum(known), len(known)).proportion_ci(method="wilson")
        fields += [repr(interval.low), repr(interval.high)]
    else:
        fields += ["none", "none"]
    out.write("\t".join(str(f) for f in fields) + "\n")


def main():
    database, expected = sys.argv[1], sys.argv[2]
    rng = random.Random(1414)
    if os.path.exists(database):
        os.remove(database)
    db = sqlite3.connect(database)
    db.executescript("""
        CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
            totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
            version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME,
            seed VARCHAR(24), setup TEXT, constant REAL, count INTEGER, passage REAL,
            world STRING, goal_theta REAL);
        CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT,
            name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER,
            plannerid INTEGER, solved BOOLEAN, time REAL);""")
    for name, passage, count, world in EXPERIMENTS:
        db.execute("INSERT INTO experiments (name, version, constant, count, passage, world) "
                   "VALUES (?, 'OMPL 1.5.2', 0.5, ?, ?, ?)", (name, count, passage, world))
    # Names that are not a problem sweep's, or of a key written with '.': no runs.
    for name, world, theta in (("my_world", "x.obj", None), ("lone_passage=2", None, None),
                               ("turn_goal.theta=1.5708", None, 1.5708)):
        db.execute("INSERT INTO experiments (name, version, world, goal_theta) "
                   "VALUES (?, 'OMPL 1.5.2', ?, ?)", (name, world, theta))
    for name in PLANNERS:
        db.execute("INSERT INTO plannerConfigs (name, settings) VALUES (?, '')", (name,))
    runs = {}  # (experiment index, planner index) -> [(time, solved)]
    for e in range(len(EXPERIMENTS)):
        for p in range(len(PLANNERS)):
            times, solved = run_values(rng, rng.choice([2, 3, rng.randint(4, 40)]))
            runs[e, p] = list(zip(times, solved))
            db.executemany("INSERT INTO runs (experimentid, plannerid, solved, time) "
                           "VALUES (?, ?, ?, ?)", [(e + 1, p + 1, s, t) for t, s in runs[e, p]])
    db.commit()
    with open(expected, "w") as out:
        for key, column in (("passage", 1), ("count", 2)):
            for p, planner in enumerate(PLANNERS):
                line = planner.removeprefix("geometric_")
                for value in sorted({float(e[column]) for e in EXPERIMENTS}):
                    pooled = [run for e, row in enumerate(EXPERIMENTS) if float(row[column]) == value
                              for run in runs[e, p]]
                    expected_line(out, "parameter", key, line, value, pooled)
        for line in ("RRT", "RRT goal_bias=0.05"):
            for value in sorted({v for l, v in RANGE_SWEEP.values() if l == line}):
                pooled = [run for p, (l, v) in RANGE_SWEEP.items() if l == line and v == value
                          for e in range(len(EXPERIMENTS)) for run in runs[e, p]]
                expected_line(out, "planner", "range", line, value, pooled)


main()
