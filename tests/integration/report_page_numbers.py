"""Reads a report page's DOM as headless Chromium dumped it and checks it against the database.

    report_page_numbers.py DOM.html DATABASE [SWEEP_LINE]

Fails (exit 1, saying what) unless: the page recorded no error; it finished drawing; every plot
area holds a drawn plotly plot, but in a section that says in one line why it has nothing to
show; each planner row of the success table shows the runs, solved
count, median time and paths refused by the check (correct_solution = 0; a dash where runs have
no such column) that sqlite3 gives for that experiment, version and planner; with
SWEEP_LINE, the sweep plot is drawn and each of that line's rows of the sweep table shows the
runs and median that sqlite3 gives for its swept value. The experiment may be a problem sweep's
base name ("narrow" of "narrow_world=a.obj"). Prints the planners checked, how many plots there
are, the paths refused, the attribute of the overall performance plot and its y axis title,
and the sweep values checked.
"""
import html.parser
import re
import subprocess
import sys


class PageReader(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.plots = {}  # id of each .plot div -> its class
        self.empty_sections = {}  # id of each section that says it has nothing to show -> its line
        self._sections = []  # the sections we are in: (id, whether it has nothing to show)
        self._in_empty_line = None  # the section whose line we are in
        self.success = None  # the success table's data-experiment, data-version
        self.attribute = None  # the attribute of the overall performance plot
        self.rows = {}  # planner -> {field: text or data-value}
        self.axis_titles = {}  # plot id -> its y axis title
        self.sweep = None  # the sweep table's data- attributes
        self.sweep_rows = []  # (line, x, {field: text or data-value})
        self._plot = None
        self._in_ytitle = False
        self._table = None
        self._sweep_field = None
        self.errors = ""
        self.rendered = None
        self._planner = None
        self._field = None
        self._in_errors = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        classes = (a.get("class") or "").split()
        if tag == "body":
            self.rendered = a.get("data-rendered")
        if tag == "section":
            empty = a.get("data-empty") == "yes" and not self._in_empty_section()
            self._sections.append((a.get("id"), empty))
            if empty:
                self.empty_sections[a.get("id")] = ""
        if tag == "p" and self._sections and a.get("id") == self._sections[-1][0] + "-empty" \
                and self._sections[-1][1]:
            self._in_empty_line = self._sections[-1][0]
        if tag == "div" and "plot" in classes and not self._in_empty_section():
            self.plots[a.get("id")] = classes
            self._plot = a.get("id")
        if tag == "text" and "ytitle" in classes:
            self._in_ytitle = True
        if tag == "table":
            self._table = a.get("id")
        if tag == "table" and a.get("id") == "sweep-table":
            self.sweep = a
        if tag == "tr" and self._table == "sweep-table" and "data-line" in a:
            self.sweep_rows.append((a["data-line"], float(a["data-x"]), {}))
        if tag == "table" and a.get("id") == "success-table":
            self.success = (a.get("data-experiment"), a.get("data-version"))
        if tag == "table" and a.get("id") == "performance-counts":
            self.attribute = a.get("data-attribute")
        if tag == "tr" and self.success and "data-planner" in a and a.get("data-planner") not in self.rows:
            self._planner = a["data-planner"]
            self.rows[self._planner] = {}
        if tag == "td" and self._table == "sweep-table" and self.sweep_rows and "data-field" in a:
            if "data-value" in a:
                self.sweep_rows[-1][2][a["data-field"]] = a["data-value"]
            else:
                self._sweep_field = a["data-field"]
        if tag == "td" and self._planner and "data-field" in a:
            self._field = a["data-field"]
            if "data-value" in a:
                self.rows[self._planner][self._field] = a["data-value"]
                self._field = None
        if tag == "pre" and a.get("id") == "page-errors":
            self._in_errors = True

    def _in_empty_section(self):
        return any(empty for _, empty in self._sections)

    def handle_endtag(self, tag):
        if tag == "table":
            self._planner = None
            self._table = None
        if tag == "text":
            self._in_ytitle = False
        if tag == "pre":
            self._in_errors = False
        if tag == "p":
            self._in_empty_line = None
        if tag == "section" and self._sections:
            self._sections.pop()

    def handle_data(self, text):
        if self._in_empty_line:
            self.empty_sections[self._in_empty_line] += text
        if self._in_ytitle:
            self.axis_titles[self._plot] = self.axis_titles.get(self._plot, "") + text
        if self._in_errors:
            self.errors += text
        if self._sweep_field:
            self.sweep_rows[-1][2][self._sweep_field] = text
            self._sweep_field = None
        if self._field and self._planner:
            self.rows[self._planner][self._field] = text
            self._field = None


def sql(database, query, *parameters):
    # sqlite3's shell, with parameters bound (.param), so that names need no quoting here.
    commands = "".join(f".param set ?{i + 1} '{p.replace(chr(39), chr(39) * 2)}'\n"
                       for i, p in enumerate(parameters))
    out = subprocess.run(["sqlite3", "-batch", "-noheader", database],
                         input=commands + query + ";\n", capture_output=True, text=True)
    if out.returncode != 0:
        fail(f"sqlite3: {out.stderr.strip()} in: {query}")
    return out.stdout.strip()


def median_of(database, runs_where, *parameters, column="time"):
    """The median of a runs column over the runs of `runs_where` (r, p, e joined), in SQL."""
    runs_of = f"""FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid
                  JOIN experiments e ON e.id = r.experimentid WHERE {runs_where}"""
    count = sql(database, f"SELECT COUNT(*) {runs_of}", *parameters)
    median = sql(database, f"""WITH t AS (SELECT r."{column}" AS v {runs_of} AND r."{column}" IS NOT NULL)
        SELECT AVG(v) FROM (SELECT v FROM t ORDER BY v
            LIMIT 2 - (SELECT COUNT(*) FROM t) % 2 OFFSET ((SELECT COUNT(*) FROM t) - 1) / 2)""",
                 *parameters)
    return int(count), float(median)


def sweep_parts(name):
    """A planner sweep's name read back: "RRT range=2 goal_bias=0.05" -> ("RRT", {...})."""
    words = name.split(" ")
    if len(words) < 2 or not all("=" in w[1:-1] for w in words[1:]):
        return name, {}
    return words[0], dict(w.split("=", 1) for w in words[1:])


def check_sweep(database, page, line, experiment_ids):
    sweep = page.sweep
    if not sweep or "js-plotly-plot" not in page.plots.get("sweep-plot", []):
        fail("no sweep plot")
    key, column = sweep["data-sweep-key"], sweep["data-attribute"]
    rows = [(x, fields) for name, x, fields in page.sweep_rows if name == line]
    if len(rows) < 2:
        fail(f"the sweep over {key} has {len(rows)} values for {line}")
    planners = [(int(i), n.removeprefix("geometric_").removeprefix("control_")) for i, n in
                (row.split("|", 1) for row in sql(database, "SELECT id, name FROM plannerConfigs").splitlines())]
    for x, fields in rows:
        if sweep["data-sweep-source"] == "planner":
            # The planners of the line (its base name and other values) with x as the key's value.
            chosen = [i for i, name in planners for base, values in [sweep_parts(name)]
                      if key in values and float(values[key]) == x and
                      " ".join([base] + [f"{k}={v}" for k, v in values.items() if k != key]) == line]
            experiments = [int(i) for i in experiment_ids.split(",")]
        else:
            chosen = [i for i, name in planners if name == line]
            experiments = [int(i) for i in sql(database, f"""SELECT id FROM experiments
                WHERE id IN ({experiment_ids}) AND CAST("{key}" AS REAL) = {x!r}""").split()]
        where = (f"p.id IN ({','.join(map(str, chosen))}) "
                 f"AND e.id IN ({','.join(map(str, experiments))})")
        runs, median = median_of(database, where, column=column)
        if int(fields.get("runs")) != runs or abs(float(fields["median"]) - median) > 1e-9 * abs(median):
            fail(f"sweep over {key}, {line} at {x:g}: page shows runs {fields.get('runs')} median "
                 f"{fields.get('median')}, the database {runs} {median}")
    return f"sweep over {key}: {line} at {len(rows)} values matches the database"


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def main():
    dom_file, database = sys.argv[1], sys.argv[2]
    page = PageReader()
    with open(dom_file, encoding="utf-8") as dom:
        page.feed(dom.read())
    if page.errors.strip():
        fail("the page recorded errors: " + page.errors.strip())
    if page.rendered != "yes":
        fail("the page did not finish drawing (no data-rendered on <body>)")
    for section, line in page.empty_sections.items():
        if not line.strip():
            fail(f"section {section} shows nothing and does not say why")
    if len(page.plots) + len(page.empty_sections) < 6:
        fail(f"only {len(page.plots)} plot areas and {len(page.empty_sections)} empty sections")
    undrawn = [id for id, classes in page.plots.items() if "js-plotly-plot" not in classes]
    if undrawn:
        fail("plots not drawn: " + ", ".join(undrawn))
    if not page.success or not page.rows:
        fail("no success table")
    experiment, version = page.success
    # The experiments of that name, or of that base name with a problem sweep's values appended.
    experiment_ids = ",".join(sql(database, """SELECT id FROM experiments WHERE version = ?2 AND
        (name = ?1 OR (substr(name, 1, length(?1) + 1) = ?1 || '_'
                       AND instr(substr(name, length(?1) + 2), '=') > 0))""",
                                  experiment, version).split())
    runs_of = f"""FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid
                 JOIN experiments e ON e.id = r.experimentid
                 WHERE e.id IN ({experiment_ids})
                   AND (p.name = ?3 OR p.name = 'geometric_' || ?3 OR p.name = 'control_' || ?3)"""
    # Unknown without the column: the page shows a dash, not 0.
    has_correct = "correct_solution" in sql(
        database, "SELECT name FROM pragma_table_info('runs')").split()
    refused_total = 0
    for planner, shown in page.rows.items():
        refused = sql(database, f"SELECT COUNT(*) {runs_of} AND r.correct_solution = 0",
                      experiment, version, planner) if has_correct else "\u2013"
        if shown.get("refused-paths") != refused:
            fail(f"{planner}: page shows {shown.get('refused-paths')} paths refused by the check, "
                 f"the database {refused}")
        refused_total += int(refused) if has_correct else 0
        counts = sql(database, f"SELECT COUNT(*) || ' ' || SUM(r.solved) {runs_of}",
                     experiment, version, planner).split()
        if [shown.get("runs"), shown.get("solved")] != counts:
            fail(f"{planner}: page shows runs {shown.get('runs')} solved {shown.get('solved')}, "
                 f"the database {counts}")
        median = sql(database, f"""WITH t AS (SELECT r.time AS time {runs_of} AND r.time IS NOT NULL)
            SELECT AVG(time) FROM (SELECT time FROM t ORDER BY time
                LIMIT 2 - (SELECT COUNT(*) FROM t) % 2 OFFSET ((SELECT COUNT(*) FROM t) - 1) / 2)""",
                     experiment, version, planner)
        if abs(float(shown["median-time"]) - float(median)) > 1e-9 * abs(float(median)):
            fail(f"{planner}: page shows median time {shown['median-time']}, the database {median}")
    print(f"{experiment} ({version}): {len(page.rows)} planners match the database "
          f"({', '.join(page.rows)}); {len(page.plots)} plots drawn; nothing to show in "
          f"{', '.join(page.empty_sections) or 'no section'}; "
          f"paths refused {refused_total if has_correct else 'unknown'}; attribute {page.attribute}; "
          f"axis {page.axis_titles.get('performance-plot')}")
    if len(sys.argv) > 3:
        print(check_sweep(database, page, sys.argv[3], experiment_ids))


main()
