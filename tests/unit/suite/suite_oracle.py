#!/usr/bin/python3
"""The suite views of a database as numpy and scipy compute them from its rows, read with
Python's sqlite3: the oracle of suite_test (suite_cases.py) and of the integration test
suite_cli.sh (suite_check.py). Every definition is docs/statistics.md's ("Over a problem set").
"""

import collections
import math
import sqlite3
import warnings

import numpy
import scipy.stats

TARGETS = [2, 1.5, 1.2, 1.1, 1.05]
ANYTIME_POINTS = 50
TAUS = [1, 1.2, 1.5, 2, 3, 5, 10, 100, math.inf]
ALPHA = 0.05

# A run: solved (1, 0 or None), its time and best cost (None: none), its progress samples of
# best cost [(time, cost or None)].
Run = collections.namedtuple("Run", "solved time best_cost progress")
# experiments: [(name, time limit)] in id order; planners: names in order of their first
# configuration; runs: {(row, planner): [Run]}.
Study = collections.namedtuple("Study", "experiments planners runs")


def number(value):
    """A stored number, None for NULL or text (as the study reads a typed column)."""
    return float(value) if isinstance(value, (int, float)) else None


def read_study(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    rows = db.execute("SELECT id, name, timelimit FROM experiments ORDER BY id").fetchall()
    row_of = {id_: i for i, (id_, _, _) in enumerate(rows)}
    planners, planner_of = [], {}
    for id_, name in db.execute("SELECT id, name FROM plannerConfigs ORDER BY id"):
        if name not in planners:
            planners.append(name)
        planner_of[id_] = planners.index(name)
    columns = [c[1] for c in db.execute("PRAGMA table_info(runs)")]
    best = "best_cost" if "best_cost" in columns else "NULL"
    progress = collections.defaultdict(list)
    tables = [t for (t,) in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
    if "progress" in tables and "best_cost" in [c[1] for c in db.execute(
            "PRAGMA table_info(progress)")]:
        for run_id, time, cost in db.execute(
                "SELECT runid, time, best_cost FROM progress ORDER BY runid, time"):
            progress[run_id].append((time, number(cost)))
    runs = collections.defaultdict(list)
    for run_id, experiment, planner, solved, time, best_cost in db.execute(
            f"SELECT id, experimentid, plannerid, solved, time, {best} FROM runs ORDER BY id"):
        solved = number(solved)
        runs[row_of[experiment], planner_of[planner]].append(
            Run(None if solved is None else int(solved == 1), number(time), number(best_cost),
                progress[run_id]))
    return Study([(name, limit) for _, name, limit in rows], planners, dict(runs))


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


def suite_values(out, name, rows, study, cost="time"):
    """Writes every view of the suite of these rows of the study, a line each: the suite's
    name, what, its fields. cost: the run attribute of a problem's cost."""
    cost = {"time": 1, "best_cost": 2}[cost]
    runs = study.runs
    label_of = lambda s: study.planners[s].removeprefix("geometric_").removeprefix("control_")
    emit = lambda *fields: out.write("\t".join([name] + [str(f) for f in fields]) + "\n")
    rows_of = {}  # problem name -> rows
    for row in rows:
        rows_of.setdefault(study.experiments[row][0], []).append(row)
    problems = list(rows_of)
    planners = [s for s in range(len(study.planners)) if any((row, s) in runs for row in rows)]
    emit("planners", ",".join(label_of(s) for s in planners))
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
            emit("cell", p, label_of(s), *map(repr, cells[p, s][:4]))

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

    limit_of = {row: study.experiments[row][1] for row in rows}
    longest = max(limit_of.values())
    best = {}
    for p in problems:
        best[p] = min([c for s in planners for run in cell_runs(p, s) for _, c in run[3]
                       if c is not None and math.isfinite(c)], default=math.inf)
        emit("best_cost", p, repr(best[p]))
    anytime_times = [longest * i / ANYTIME_POINTS for i in range(1, ANYTIME_POINTS + 1)]

    for index, s in enumerate(planners):
        label = label_of(s)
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
        emit("pair", label_of(a),
             label_of(b), better, worse, tied,
             "none" if p_value is None else repr(float(p_value)),
             repr(1.0 if p_value is None else next(adjusted)))
