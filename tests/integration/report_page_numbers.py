"""Reads a report page's DOM as headless Chromium dumped it and checks it against the database.

    report_page_numbers.py DOM.html DATABASE

Fails (exit 1, saying what) unless: the page recorded no error; it finished drawing; every plot
area holds a drawn plotly plot; each planner row of the success table shows the runs, solved
count and median time that sqlite3 gives for that experiment, version and planner. Prints the
planners checked, how many plots there are and the attribute of the overall performance plot.
"""
import html.parser
import re
import subprocess
import sys


class PageReader(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.plots = {}  # id of each .plot div -> its class
        self.success = None  # the success table's data-experiment, data-version
        self.attribute = None  # the attribute of the overall performance plot
        self.rows = {}  # planner -> {field: text or data-value}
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
        if tag == "div" and "plot" in classes:
            self.plots[a.get("id")] = classes
        if tag == "table" and a.get("id") == "success-table":
            self.success = (a.get("data-experiment"), a.get("data-version"))
        if tag == "table" and a.get("id") == "performance-counts":
            self.attribute = a.get("data-attribute")
        if tag == "tr" and self.success and "data-planner" in a and a.get("data-planner") not in self.rows:
            self._planner = a["data-planner"]
            self.rows[self._planner] = {}
        if tag == "td" and self._planner and "data-field" in a:
            self._field = a["data-field"]
            if "data-value" in a:
                self.rows[self._planner][self._field] = a["data-value"]
                self._field = None
        if tag == "pre" and a.get("id") == "page-errors":
            self._in_errors = True

    def handle_endtag(self, tag):
        if tag == "table":
            self._planner = None
        if tag == "pre":
            self._in_errors = False

    def handle_data(self, text):
        if self._in_errors:
            self.errors += text
        if self._field:
            self.rows[self._planner][self._field] = text
            self._field = None


def sql(database, query, *parameters):
    # sqlite3's shell, with parameters bound (.param), so that names need no quoting here.
    commands = "".join(f".param set ?{i + 1} '{p.replace(chr(39), chr(39) * 2)}'\n"
                       for i, p in enumerate(parameters))
    out = subprocess.run(["sqlite3", "-batch", "-noheader", database],
                         input=commands + query + ";\n", capture_output=True, text=True, check=True)
    return out.stdout.strip()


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
    if len(page.plots) < 6:
        fail(f"only {len(page.plots)} plot areas")
    undrawn = [id for id, classes in page.plots.items() if "js-plotly-plot" not in classes]
    if undrawn:
        fail("plots not drawn: " + ", ".join(undrawn))
    if not page.success or not page.rows:
        fail("no success table")
    experiment, version = page.success
    runs_of = """FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid
                 JOIN experiments e ON e.id = r.experimentid
                 WHERE e.name = ?1 AND e.version = ?2
                   AND (p.name = ?3 OR p.name = 'geometric_' || ?3 OR p.name = 'control_' || ?3)"""
    for planner, shown in page.rows.items():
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
          f"({', '.join(page.rows)}); {len(page.plots)} plots drawn; attribute {page.attribute}")


main()
