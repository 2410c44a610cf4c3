#!/usr/bin/python3
"""A database of several problem sets and numpy's and scipy's values of their suite views, for
suite_test.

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

import numpy
import scipy.stats

PLANNERS = ["geometric_RRT", "geometric_PRM", "geometric_Never", "geometric_RRTstar",
            "geometric_EST", "geometric_Solo"]
TIME_LIMITS = {"maze": 5.0, "tie": 2.0, "solo": 3.0}
TARGETS = [2, 1.5, 1.2, 1.1, 1.05]
ANYTIME_POINTS = 50
TAUS = [1, 1.2, 1.5, 2, 3, 5, 10, 100, math.inf]
ALPHA = 0.05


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
    return runs


def median(values):
    """numpy.median, +inf the largest value; inf for none."""
    return float(numpy.median(values)) if values else math.inf


def relative_to_best(value, best):
    if value == best:
        return math.inf if math.isinf(best) else 1.0
    if best == 0 or math.isinf(best):
        return math.inf
    return value / best


def wilcoxon(d):
    """As statistics_test's oracle: zeros dropped; exact for <= 50 without ties."""
    nonzero = [v for v in d if v != 0]
    if not nonzero:
        return None
    largest = max([abs(v) for v in nonzero if math.isfinite(v)], default=0.0)
    nonzero = [v if math.isfinite(v) else math.copysign(2 * largest + 1, v) for v in nonzero]
    magnitudes = [abs(v) for v in nonzero]
    method = "exact" if len(nonzero) <= 50 and len(set(magnitudes)) == len(magnitudes) \
        else "approx"
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return scipy.stats.wilcoxon(nonzero, zero_method="wilcox", correction=False,
                                    method=method).pvalue


def holm(pvalues):
    m = len(pvalues)
    order = sorted(range(m), key=lambda i: pvalues[i])
    adjusted = [0.0] * m
    for i in range(m):
        adjusted[order[i]] = max(min(1.0, (m - j) * pvalues[order[j]]) for j in range(i + 1))
    return adjusted


def suite_values(out, name, rows, runs, cost=1):
    """cost: the run's field of the cost, 1 its time, 2 its best cost."""
    emit = lambda *fields: out.write("\t".join([name] + [str(f) for f in fields]) + "\n")
    rows_of = {}  # problem name -> rows
    for row in rows:
        rows_of.setdefault(experiments()[row][0], []).append(row)
    problems = list(rows_of)
    planners = [s for s in range(len(PLANNERS)) if any((row, s) in runs for row in rows)]
    emit("planners", ",".join(PLANNERS[s].removeprefix("geometric_") for s in planners))
    emit("problems", ",".join(problems))

    def cell_runs(p, s):
        return [run for row in rows_of[p] for run in runs.get((row, s), [])]

    cells = {}
    for p in problems:
        for s in planners:
            rs = cell_runs(p, s)
            known = [r for r in rs if r[0] is not None]
            solved = [r for r in known if r[0] == 1]
            costs = [r[cost] if r[0] == 1 else math.inf for r in known
                     if not (r[0] == 1 and r[cost] is None)]
            times = [r[1] for r in solved if r[1] is not None]
            cells[p, s] = (len(known), len(solved), median(costs),
                           float(numpy.median(times)) if times else math.nan, len(rs))
            emit("cell", p, PLANNERS[s].removeprefix("geometric_"), *map(repr, cells[p, s][:4]))

    ranked = [p for p in problems if all(cells[p, s][0] > 0 for s in planners)]
    emit("ranked", len(ranked))
    emit("unsolved_by_all", sum(all(math.isinf(cells[p, s][2]) for s in planners)
                                for p in ranked))
    # Ranks: by success rate (higher first), then cost (lower first); ties share the mean rank.
    keys = []
    for p in ranked:
        key = [(-cells[p, s][1] / cells[p, s][0], cells[p, s][2]) for s in planners]
        distinct = sorted(set(key))
        keys.append([float(distinct.index(k)) for k in key])
    k = len(planners)
    if keys:
        averages = numpy.mean([scipy.stats.rankdata(block) for block in keys], axis=0)
    else:
        averages = [math.nan] * k
    if k >= 3 and keys and not all(len(set(block)) == 1 for block in keys):
        result = scipy.stats.friedmanchisquare(*numpy.array(keys).T)
        emit("friedman", repr(float(result.statistic)), repr(float(result.pvalue)))
    else:
        emit("friedman", "none", "none")
    if k >= 2 and keys:
        q = scipy.stats.studentized_range.ppf(1 - ALPHA, k, numpy.inf) / math.sqrt(2)
        emit("critical_difference", repr(float(q * math.sqrt(k * (k + 1) / (6 * len(keys))))))
    else:
        emit("critical_difference", "none")

    limit_of = {row: experiments()[row][3] for row in rows}
    longest = max(limit_of.values())
    best = {}
    for p in problems:
        best[p] = min([c for s in planners for run in cell_runs(p, s) for _, c in run[3]
                       if c is not None and math.isfinite(c)], default=math.inf)
        emit("best_cost", p, repr(best[p]))
    anytime_times = [longest * i / ANYTIME_POINTS for i in range(1, ANYTIME_POINTS + 1)]

    for index, s in enumerate(planners):
        label = PLANNERS[s].removeprefix("geometric_")
        runs_count = sum(cells[p, s][0] for p in problems)
        solved = sum(cells[p, s][1] for p in problems)
        interval = scipy.stats.binomtest(solved, runs_count).proportion_ci(method="wilson")
        par10 = [r[1] if r[0] == 1 else 10 * limit_of[row]
                 for row in rows for r in runs.get((row, s), [])
                 if r[0] is not None and not (r[0] == 1 and r[1] is None)]
        emit("planner", label, runs_count, solved, repr(interval.low), repr(interval.high),
             repr(float(numpy.mean(par10))), repr(float(averages[index])))
        # The performance profile over the ranked problems.
        for tau in TAUS:
            ratios = []
            for p in ranked:
                cheapest = min(cells[p, t][2] for t in planners)
                ratios.append(math.inf if math.isinf(cheapest)
                              else relative_to_best(cells[p, s][2], cheapest))
            # A failure (r = inf) counts at no tau: rho(inf) is the fraction solved.
            within = sum(math.isfinite(r) and r <= tau for r in ratios)
            rho = within / len(ranked) if ranked else 0.0
            emit("profile", label, repr(float(tau)), repr(rho))
        # Solved by t: of the (problem, run) pairs with a solved value.
        pairs = [r for p in problems for r in cell_runs(p, s) if r[0] is not None]
        for t in (0.1, 0.5, 1.0, 2.0, longest):
            hits = sum(1 for r in pairs if r[0] == 1 and r[1] is not None and r[1] <= t)
            emit("solved_by", label, repr(t), repr(hits / len(pairs)))
        optimizing = any(c is not None for p in problems for r in cell_runs(p, s)
                         for _, c in r[3])
        if not optimizing:
            emit("optimizing", label, "no")
            continue
        emit("optimizing", label, "yes")
        # Targets: the first time a run's best cost so far reached target x the best.
        reached, trials = [], 0
        for p in problems:
            for run in cell_runs(p, s):
                trials += len(TARGETS)
                for target in TARGETS:
                    times = [t for t, c in run[3]
                             if c is not None and math.isfinite(c) and c <= target * best[p]]
                    if times:
                        reached.append(min(times))
        for t in (0.5, 1.0, 2.0, 4.0, longest):
            emit("targets_by", label, repr(t), repr(sum(r <= t for r in reached) / trials))
        # Anytime: median over problems of the median over runs of the best so far / best.
        for i, t in enumerate(anytime_times):
            values = []
            for p in problems:
                rs = cell_runs(p, s)
                if not rs:
                    continue
                so_far = [min([c for u, c in run[3] if u <= t and c is not None
                               and math.isfinite(c)], default=math.inf) for run in rs]
                values.append(relative_to_best(median(so_far), best[p]))
            emit("anytime", label, i, repr(t), repr(median(values)))

    success = {}
    for p in problems:
        known = sum(cells[p, s][0] for s in planners)
        success[p] = sum(cells[p, s][1] for s in planners) / known if known else 2.0
    cheapest = {p: min([cells[p, s][2] for s in planners if cells[p, s][0] > 0],
                       default=math.inf) for p in problems}
    order = sorted(range(len(problems)),
                   key=lambda i: (success[problems[i]], -cheapest[problems[i]], i))
    emit("hardest_first", ",".join(problems[i] for i in order))

    pair_list, pvalues = [], []
    for i, a in enumerate(planners):
        for b in planners[i + 1:]:
            both = [p for p in problems if cells[p, a][0] > 0 and cells[p, b][0] > 0]
            if not both:
                continue
            d = [0.0 if cells[p, b][2] == cells[p, a][2] else cells[p, b][2] - cells[p, a][2]
                 for p in both]
            p_value = wilcoxon(d)
            pair_list.append((a, b, sum(x < 0 for x in d), sum(x > 0 for x in d),
                              sum(x == 0 for x in d), p_value))
            if p_value is not None:
                pvalues.append(p_value)
    # Holm over the pairs with a test; 1 for the others.
    adjusted = iter(holm(pvalues))
    for a, b, better, worse, tied, p_value in pair_list:
        emit("pair", PLANNERS[a].removeprefix("geometric_"),
             PLANNERS[b].removeprefix("geometric_"), better, worse, tied,
             "none" if p_value is None else repr(float(p_value)),
             repr(1.0 if p_value is None else next(adjusted)))


def main():
    database, expected = sys.argv[1], sys.argv[2]
    runs = write_database(database, random.Random(2121))
    rows = experiments()
    with open(expected, "w") as out:
        for name in ("maze", "tie", "solo"):
            suite_values(out, name, [i for i, r in enumerate(rows) if r[1] == name], runs)
        suite_values(out, "all experiments", list(range(len(rows))), runs)
        suite_values(out, "one", [0], runs)
        suite_values(out, "maze by best cost", [i for i, r in enumerate(rows) if r[1] == "maze"],
                     runs, cost=2)


main()
