"""Reads a report page's Suite section as headless Chromium dumped it and checks it against the
database, computed here from Python's sqlite3 with numpy and scipy (Debian's /usr/bin/python3).

    report_suite_numbers.py DOM.html DATABASE PROBLEMS [SET]

The study's problem set is every experiment of DATABASE, or with SET the experiments of that
problem set (named SET_problem=NUMBER), which the page must show. Fails (exit 1, saying what) unless the
Suite section shows PROBLEMS problems and, for each planner of its table: its runs and solved
runs; its paths refused by the check (correct_solution = 0; a dash where runs have no such
column); PAR10, the mean over its runs of the time of a solved run and 10 times the time limit of
an unsolved one (runs without a solved value left out); its average rank, on each problem the
planners ranked by success rate (higher first), then by the median time with an unsolved run
counted as infinite (lower first), ties sharing their mean rank (scipy.stats.rankdata); and its
performance profile rho(tau) at each tau of the table, the fraction of the problems whose cost
is at most tau times the best planner's. The map must list every problem, hardest first.
Prints what it checked.
"""
import html.parser
import math
import sqlite3
import sys

import numpy
import scipy.stats


class SuiteReader(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows = {}  # planner -> {field: data-value or text}
        self.taus = []
        self.map_problems = []  # the map's rows, in order
        self.map_success = []  # their pooled success rate as shown
        self._table = None
        self._planner = None
        self._field = None
        self._map_row = None
        self._map_cell = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self._table = a.get("id")
        if self._table == "suite-table" and tag == "tr" and "data-planner" in a:
            self._planner = a["data-planner"]
            self.rows[self._planner] = {}
        if self._table == "suite-table" and tag == "td" and self._planner and "data-field" in a:
            field = a["data-field"]
            if field.startswith("rho-") and float(field[4:]) not in self.taus:
                self.taus.append(float(field[4:]))
            if "data-value" in a:
                self.rows[self._planner][field] = a["data-value"]
            else:
                self._field = field
        if self._table == "suite-map-table" and tag == "tr" and "data-problem" in a:
            self._map_row = a["data-problem"]
            self.map_problems.append(self._map_row)
            self._map_cell = 0
        if self._table == "suite-map-table" and tag == "td" and self._map_row:
            self._map_cell += 1

    def handle_endtag(self, tag):
        if tag == "table":
            self._table = None
            self._planner = None
            self._map_row = None

    def handle_data(self, text):
        if self._field and self._planner:
            self.rows[self._planner][self._field] = text
            self._field = None
        if self._map_row and self._map_cell == 3 and len(self.map_success) < len(self.map_problems):
            self.map_success.append(float(text) if text.strip() not in ("", "\u2013") else None)


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def close(a, b):
    return a == b or abs(a - b) <= 1e-9 * max(1.0, abs(b))


def expected(database, problem_set):
    """Per planner (display name): runs, solved, PAR10, average rank, and rho at any tau."""
    db = sqlite3.connect(database)
    planners = {}
    for pid, name in db.execute("SELECT id, name FROM plannerConfigs"):
        planners[pid] = name.removeprefix("geometric_").removeprefix("control_")
    names = sorted(set(planners.values()))
    problems = [row[0] for row in db.execute(
        "SELECT DISTINCT name FROM experiments e "
        "WHERE EXISTS (SELECT 1 FROM runs WHERE experimentid = e.id)")]
    if problem_set is not None:
        problems = [p for p in problems if p.startswith(problem_set + "_problem=")]
    has_correct = any(row[1] == "correct_solution" for row in db.execute("PRAGMA table_info(runs)"))
    refused = {n: 0 for n in names}
    if has_correct:
        for problem, pid, count in db.execute(
                "SELECT e.name, r.plannerid, COUNT(*) FROM runs r "
                "JOIN experiments e ON e.id = r.experimentid WHERE r.correct_solution = 0 "
                "GROUP BY e.name, r.plannerid"):
            if problem in problems:
                refused[planners[pid]] += count
    runs = {}  # (problem, planner) -> [(solved, time, time limit)]
    for problem, pid, solved, time, limit in db.execute(
            "SELECT e.name, r.plannerid, r.solved, r.time, e.timelimit "
            "FROM runs r JOIN experiments e ON e.id = r.experimentid"):
        runs.setdefault((problem, planners[pid]), []).append((solved, time, limit))
    result = {n: {"runs": 0, "solved": 0, "par10": [], "ranks": [], "ratios": [],
                  "refused": str(refused[n]) if has_correct else "\u2013"} for n in names}
    for problem in problems:
        rates, costs = {}, {}
        for name in names:
            of = runs.get((problem, name), [])
            known = [r for r in of if r[0] is not None]
            result[name]["runs"] += len(known)
            result[name]["solved"] += sum(1 for r in known if r[0] == 1)
            result[name]["par10"] += [t for s, t, _ in known if s == 1 and t is not None]
            result[name]["par10"] += [10 * limit for s, _, limit in known if s != 1]
            rates[name] = sum(1 for r in known if r[0] == 1) / len(known)
            costs[name] = float(numpy.median([t if s == 1 else math.inf for s, t, _ in known]))
        # Success rate first (higher better), then cost: one number per planner whose order is
        # that order, so that rankdata's ties are exactly equal pairs.
        order = sorted(set((-rates[n], costs[n]) for n in names))
        keys = [order.index((-rates[n], costs[n])) for n in names]
        for name, rank in zip(names, scipy.stats.rankdata(keys)):
            result[name]["ranks"].append(float(rank))
        best = min(costs.values())
        for name in names:
            cost = costs[name]
            if cost == best:
                ratio = math.inf if math.isinf(best) else 1.0
            else:
                ratio = math.inf if best == 0 or math.isinf(best) else cost / best
            result[name]["ratios"].append(ratio)
    return problems, result


def main():
    dom_file, database, problem_count = sys.argv[1], sys.argv[2], int(sys.argv[3])
    problem_set = sys.argv[4] if len(sys.argv) > 4 else None
    page = SuiteReader()
    with open(dom_file, encoding="utf-8") as dom:
        page.feed(dom.read())
    problems, want = expected(database, problem_set)
    if len(problems) != problem_count:
        fail(f"the database has {len(problems)} problems, not {problem_count}")
    if set(page.rows) != set(want):
        fail(f"the Suite table's planners {sorted(page.rows)} are not the database's "
             f"{sorted(want)}")
    if not page.taus:
        fail("the Suite table has no profile values")
    for name, shown in page.rows.items():
        w = want[name]
        if [int(shown["runs"]), int(shown["solved"])] != [w["runs"], w["solved"]]:
            fail(f"{name}: runs {shown['runs']} solved {shown['solved']}, the database "
                 f"{w['runs']} {w['solved']}")
        if shown.get("refused-paths") != w["refused"]:
            fail(f"{name}: {shown.get('refused-paths')} paths refused by the check, the database "
                 f"{w['refused']}")
        par10 = sum(w["par10"]) / len(w["par10"])
        if not close(float(shown["par10"]), par10):
            fail(f"{name}: PAR10 {shown['par10']}, the database {par10!r}")
        rank = sum(w["ranks"]) / len(w["ranks"])
        if not close(float(shown["rank"]), rank):
            fail(f"{name}: average rank {shown['rank']}, the database {rank!r}")
        for tau in page.taus:
            rho = sum(1 for r in w["ratios"] if r <= tau) / len(w["ratios"])
            if not close(float(shown[f"rho-{tau:g}"]), rho):
                fail(f"{name}: rho({tau:g}) {shown[f'rho-{tau:g}']}, the database {rho!r}")
    if sorted(page.map_problems) != sorted(problems):
        fail(f"the map shows {len(page.map_problems)} problems, not the database's {len(problems)}")
    success = [s for s in page.map_success if s is not None]
    if success != sorted(success):
        fail("the map is not hardest first: " + ", ".join(map(str, success)))
    known = [int(w["refused"]) for w in want.values() if w["refused"] != "\u2013"]
    refused = f"{sum(known)} paths refused by the check" if known else "paths refused unknown"
    print(f"suite of {len(problems)} problems: {len(page.rows)} planners' runs, {refused}, "
          f"PAR10, average "
          f"ranks and rho at tau = {', '.join(f'{t:g}' for t in page.taus)} match the database; "
          f"the map lists every problem, hardest first")


main()
