#!/usr/bin/python3
"""Checks what `bench_mpi summary --suite` and `compare` printed for a suite against the
oracle (tests/unit/suite/suite_oracle.py: Python's sqlite3, numpy and scipy on the database).

    suite_check.py summary DB OUTPUT NAME      every experiment of DB is the suite NAME
    suite_check.py compare BASE NEW OUTPUT     every experiment of both is in common

Exits 1 naming the first value that differs. Printed values have 4 significant digits (%.4g),
percentages one decimal, p-values 3 significant digits.
"""

import io
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "unit", "suite"))
import scipy.stats  # noqa: E402
import suite_oracle  # noqa: E402

TAUS = [1, 1.5, 2, 5, 10]  # the rho columns summary prints


def fail(message):
    sys.exit(f"suite_check: {message}")


def expect(what, printed, expected, relative=0.0, absolute=1e-12):
    """printed is expected within relative x |expected| + absolute."""
    value = math.inf if printed == "inf" else float(printed)
    if math.isinf(expected) or math.isinf(value):
        ok = value == expected
    else:
        ok = abs(value - expected) <= relative * abs(expected) + absolute
    if not ok:
        fail(f"{what}: printed {printed}, the oracle has {expected!r}")
    print(f"  {what}: {printed} (oracle {expected:.6g})")


def oracle_lines(study, name, rows):
    out = io.StringIO()
    suite_oracle.suite_values(out, name, rows, study)
    lines = {}
    for line in out.getvalue().splitlines():
        fields = line.split("\t")[1:]
        lines.setdefault(fields[0], []).append(fields[1:])
    return lines


def columns(line):
    return re.split(r"\s{2,}", line.strip())


def table_with_header(output, first_columns):
    """The header and rows (lists of cells) of the first table whose header starts with these
    columns (a table's lines are indented by two spaces)."""
    lines = output.splitlines()
    start = next(i for i, line in enumerate(lines)
                 if columns(line)[:len(first_columns)] == first_columns)
    rows = []
    for line in lines[start:]:
        if not line.startswith("  "):
            break
        rows.append(columns(line))
    return rows


def check_summary(database, output, name):
    study = suite_oracle.read_study(database)
    expected = oracle_lines(study, name, list(range(len(study.experiments))))
    if not output.startswith(f"suite {name}:"):
        fail(f"not the summary of suite {name}")
    rows = table_with_header(output, ["planner", "solved", "solved 95%", "PAR10", "mean rank"])
    planners = rows[1:]
    by_label = {row[0]: row for row in planners}
    if sorted(by_label) != sorted(f[0] for f in expected["planner"]):
        fail(f"planners {sorted(by_label)}, the oracle's {[f[0] for f in expected['planner']]}")
    profile = {(f[0], float(f[1])): float(f[2]) for f in expected["profile"]}
    for label, runs, solved, low, high, par10, rank in expected["planner"]:
        row = by_label[label]
        print(f"{label}:")
        if not row[1].startswith(f"{solved}/{runs} "):
            fail(f"{label}: solved {row[1]}; the oracle has {solved}/{runs}")
        printed_low, printed_high = re.findall(r"[\d.]+", row[2])
        expect(f"{label} Wilson low (%)", printed_low, 100 * float(low), absolute=0.05)
        expect(f"{label} Wilson high (%)", printed_high, 100 * float(high), absolute=0.05)
        expect(f"{label} PAR10", row[3], float(par10), 5.001e-4)
        expect(f"{label} mean rank", row[4], float(rank), 5.001e-4)
        for column, tau in enumerate(TAUS, start=5):
            expect(f"{label} rho({tau:g})", row[column], profile[label, float(tau)], 5.001e-4)
    friedman = expected["friedman"][0]
    match = re.search(r"Friedman chi2 (\S+) \((\d+) df\), p (\S+);", output)
    if friedman[0] == "none":
        if match:
            fail("a Friedman test where the oracle has none")
    else:
        if not match:
            fail("no Friedman test printed")
        expect("Friedman chi2", match.group(1), float(friedman[0]), 5.001e-4)
        expect("Friedman p", match.group(3).rstrip(";"), float(friedman[1]), 5.001e-3)
    cd = expected["critical_difference"][0][0]
    match = re.search(r"Nemenyi critical difference (\S+) \(alpha", output)
    if cd != "none":
        if not match:
            fail("no critical difference printed")
        expect("Nemenyi CD", match.group(1), float(cd), 5.001e-4)


def check_compare(base_db, new_db, output):
    base, new = suite_oracle.read_study(base_db), suite_oracle.read_study(new_db)
    costs = []
    for study in (base, new):
        lines = oracle_lines(study, "suite", list(range(len(study.experiments))))
        costs.append({(f[0], f[1]): (int(f[2]), float(f[4])) for f in lines["cell"]})
    planners = []
    for problem, label in costs[0]:
        if label not in planners and any(key[1] == label for key in costs[1]):
            planners.append(label)
    tests = []
    for label in planners:
        d = []
        for (problem, planner), (runs, cost) in costs[0].items():
            if planner != label or (problem, label) not in costs[1]:
                continue
            new_runs, new_cost = costs[1][problem, label]
            if runs > 0 and new_runs > 0:
                d.append(0.0 if new_cost == cost else new_cost - cost)
        tests.append((label, d, suite_oracle.wilcoxon(d)))
    adjusted = iter(suite_oracle.holm([p for _, _, p in tests if p is not None]))
    rows = {row[0]: row for row in table_with_header(output, ["planner", "problems"])[1:]}
    for label, d, p in tests:
        row = rows.get(label)
        if row is None:
            fail(f"compare printed no suite row of {label}")
        print(f"{label}:")
        counts = [str(len(d)), str(sum(x < 0 for x in d)), str(sum(x > 0 for x in d)),
                  str(sum(x == 0 for x in d))]
        if row[1:5] != counts:
            fail(f"{label}: problems, better, worse, tied {row[1:5]}; the oracle has {counts}")
        holm = 1.0 if p is None else next(adjusted)
        if p is None:
            if row[6] != "-":
                fail(f"{label}: a p-value where the oracle has no test")
        else:
            expect(f"{label} Wilcoxon p", row[6], p, 5.001e-3)
        expect(f"{label} Holm p", row[7], holm, 5.001e-3)
        # WORSE: significant, and the new costs rank higher (R+ > R-).
        nonzero = [x for x in d if x != 0]
        finite = max([abs(x) for x in nonzero if math.isfinite(x)], default=0.0)
        ranks = scipy.stats.rankdata([abs(x) if math.isfinite(x) else 2 * finite + 1
                                      for x in nonzero])
        higher = sum(r for r, x in zip(ranks, nonzero) if x > 0) > \
            sum(r for r, x in zip(ranks, nonzero) if x < 0)
        if (row[-1] == "WORSE") != (holm < 0.05 and higher):
            fail(f"{label}: verdict {row[-1]!r} with Holm p {holm}")


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "summary":
        with open(sys.argv[3]) as printed:
            check_summary(sys.argv[2], printed.read(), sys.argv[4])
    elif len(sys.argv) == 5 and sys.argv[1] == "compare":
        with open(sys.argv[4]) as printed:
            check_compare(sys.argv[2], sys.argv[3], printed.read())
    else:
        sys.exit(__doc__)
    print("suite_check: every value is the oracle's")
