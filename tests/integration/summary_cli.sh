#!/usr/bin/env bash
# bench_mpi summary: its numbers against scipy (Debian's python3-scipy) and Python's own
# sqlite3 on the same databases (an imported OMPL log, a MoveIt log, a database made by hand
# with termination and best cost), the endings checked by hand; the same table at the end of
# a job under mpirun; and its errors.
source "$(dirname "$0")/lib.sh"
PYTHON=/usr/bin/python3
"$PYTHON" -c "import scipy" 2>/dev/null || skip "Debian's python3-scipy is not installed"
data="$SOURCE_DIR/tests/data"

# oracle DB EXPERIMENT_ID: the summary's rows without their last column ("how runs ended"),
# spaces squeezed, computed by numpy and scipy from the runs as Python's sqlite3 reads them
# (paths refused: only where runs have correct_solution).
oracle() {
    "$PYTHON" - "$1" "$2" <<'PY'
import sqlite3, sys
import numpy
from scipy.stats import binom, binomtest
db = sqlite3.connect(sys.argv[1])
columns = [row[1] for row in db.execute("PRAGMA table_info(runs)")]
# MoveIt's logs have total_time where OMPL's have time.
time = "time" if "time" in columns else "NULL"
total = "total_time" if "total_time" in columns else "NULL"
cost = "best_cost" if "best_cost" in columns else "NULL"
# Paths the check refused: a column only where runs record correct_solution.
correct = "correct_solution" if "correct_solution" in columns else "NULL"
def interval(values):
    values = sorted(values)
    m = len(values)
    js = [j for j in range(1, m // 2 + 1) if binom.cdf(j - 1, m, 0.5) <= 0.025]
    return "[%.4g, %.4g]" % (values[js[-1] - 1], values[m - js[-1]]) if js else "-"
rows = db.execute("SELECT plannerConfigs.name, solved, %s, %s, %s, %s FROM runs JOIN plannerConfigs "
                  "ON plannerConfigs.id = plannerid WHERE experimentid = ? ORDER BY plannerid"
                  % (time, cost, total, correct), (int(sys.argv[2]),)).fetchall()
planners = list(dict.fromkeys(row[0] for row in rows))
with_cost = any(row[3] is not None for row in rows)
for planner in planners:
    runs = [row for row in rows if row[0] == planner]
    name = planner.replace("geometric_", "", 1) if planner.startswith("geometric_") else planner
    solved = sum(1 for row in runs if row[1] == 1)
    ci = binomtest(solved, len(runs)).proportion_ci(method="wilson")
    times = [row[2] for row in runs if isinstance(row[2], (int, float))]
    if not times:
        times = [row[4] for row in runs if isinstance(row[4], (int, float))]
    cells = [name, str(len(runs)), "%d (%.1f%%)" % (solved, 100 * solved / len(runs)),
             "[%.1f%%, %.1f%%]" % (100 * ci.low, 100 * ci.high),
             "%.4g" % numpy.median(times), interval(times)]
    if with_cost:
        costs = [row[3] for row in runs if isinstance(row[3], (int, float))]
        cells += ["%.4g (%d of %d)" % (numpy.median(costs), len(costs), len(runs)),
                  interval(costs)] if costs else ["-", "-"]
    if correct != "NULL":
        cells.append(str(sum(1 for row in runs if row[5] == 0)))
    print(" ".join(cells))
PY
}

# expect_rows DB EXPERIMENT_ID: every planner row of the last output starts as the oracle's.
expect_rows() {
    tr -s ' ' <"$SCRATCH/out" | sed 's/^ //' >"$SCRATCH/squeezed"
    local expected
    expected=$(oracle "$1" "$2") || fail "the oracle failed"
    [ -n "$expected" ] || fail "the oracle found no runs in experiment $2 of $1"
    while IFS= read -r line; do
        grep -qF -- "$line " "$SCRATCH/squeezed" || {
            cat "$SCRATCH/out" >&2
            fail "no row starts with: $line"
        }
    done <<<"$expected"
}

# An imported OMPL log and a MoveIt log (no status: endings not recorded).
expect_exit 0 "$BENCH_MPI" import "$SCRATCH/logs.db" "$data/maze_se2_example.log" \
    "$data/moveit_benchmark.log"
expect_exit 0 "$BENCH_MPI" summary "$SCRATCH/logs.db"
expect_output "experiment maze_se2 (OMPL version, 2024-01-31 14:05:09): 4 runs, time limit 0.3 s"
expect_output "experiment kitchen (OMPL 0.0.0, 2013-06-10T15:12:33.123456): 5 runs"
expect_rows "$SCRATCH/logs.db" 1
expect_rows "$SCRATCH/logs.db" 2
grep -q "RRTConnect .* 2 completed$" "$SCRATCH/squeezed" || fail "RRTConnect's endings"
grep -q "OMPL_RRTkConfigDefault .* 3 not recorded$" "$SCRATCH/squeezed" || fail "MoveIt's endings"
expect_exit 0 "$BENCH_MPI" summary "$SCRATCH/logs.db" --experiment kitchen
grep -q maze_se2 "$SCRATCH/out" && fail "--experiment kitchen shows maze_se2"
expect_output "experiment kitchen"

# By hand: RRTConnect 20 runs of 0.1 ... 2.0 s, 15 solved, run 3's path refused by the check;
# run 18 hit the memory limit, 19 and 20 the hard timeout. RRT* 7 runs of 2 s, best cost 9, 8,
# ..., 4 and one without.
hand="$SCRATCH/hand.db"
sql "$hand" "
CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
    totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128),
    hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, seed VARCHAR(24), setup TEXT);
CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL,
    settings TEXT);
CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
    time REAL, solved BOOLEAN, status ENUM, termination ENUM, best_cost REAL,
    correct_solution BOOLEAN);
INSERT INTO experiments VALUES (1, 'sweep', 60, 2, 1000, 20, 'OMPL 1.5.2', 'h', '',
    '2026-01-01 00:00:00', '1', 'setup');
INSERT INTO plannerConfigs VALUES (1, 'geometric_RRTConnect', ''), (2, 'geometric_RRTstar', '');
INSERT INTO enums VALUES ('termination', 0, 'completed'), ('termination', 1, 'hard timeout'),
    ('termination', 2, 'memory limit'), ('status', 4, 'Timeout'), ('status', 6, 'Exact solution'),
    ('status', 7, 'Crash');
WITH RECURSIVE i(n) AS (SELECT 1 UNION ALL SELECT n + 1 FROM i WHERE n < 20)
INSERT INTO runs (experimentid, plannerid, time, solved, status, termination, correct_solution)
    SELECT 1, 1, n / 10.0, n <= 15, CASE WHEN n <= 15 THEN 6 ELSE 4 END,
           CASE WHEN n = 18 THEN 2 WHEN n >= 19 THEN 1 ELSE 0 END,
           CASE WHEN n <= 15 THEN n <> 3 END FROM i;
WITH RECURSIVE i(n) AS (SELECT 1 UNION ALL SELECT n + 1 FROM i WHERE n < 7)
INSERT INTO runs (experimentid, plannerid, time, solved, status, termination, best_cost,
    correct_solution)
    SELECT 1, 2, 2, n <= 6, 6, 0, CASE WHEN n <= 6 THEN 10 - n END, CASE WHEN n <= 6 THEN 1 END
    FROM i;"
expect_exit 0 "$BENCH_MPI" summary "$hand"
expect_rows "$hand" 1
# Checked by hand too: median of 0.1..2.0 is 1.05, its interval [x(6), x(15)] (P(B <= 5) =
# 0.0207 for B ~ Binomial(20, 1/2)); RRT*'s best cost 6.5 in [4, 9] (P(B <= 0) = 1/64).
grep -qF "RRTConnect 20 15 (75.0%) " "$SCRATCH/squeezed" || fail "RRTConnect's solved count"
grep -qF " 1.05 [0.6, 1.5] - - 1 17 completed, 2 hard timeout, 1 memory limit" \
    "$SCRATCH/squeezed" || fail "RRTConnect's time, refused paths or endings"
grep -qF "RRTstar 7 6 (85.7%) " "$SCRATCH/squeezed" || fail "RRT*'s solved count"
grep -qF " 2 [2, 2] 6.5 (6 of 7) [4, 9] 0 7 completed" "$SCRATCH/squeezed" ||
    fail "RRT*'s time, cost, refused paths or endings"

# The end of a job prints the same table of its database.
sed -e "s#\.\./\.\./jobs#$SOURCE_DIR/jobs#" -e 's/run_count = 6/run_count = 2/' \
    "$data/deterministic.cfg" >"$SCRATCH/job.cfg"
mpi_cleanup_start
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/job" "$SCRATCH/job.cfg"
mpi_cleanup_end
expect_output "experiment maze2d_deterministic (OMPL "
expect_output "): 8 runs, time limit 10 s"
expect_rows "$SCRATCH/job.db" 1
[ "$(grep -c ' 2 completed$' "$SCRATCH/squeezed")" -eq 4 ] || fail "the job's endings"
# Reading a finished job's database leaves nothing beside it (no -wal, no -shm).
expect_exit 0 "$BENCH_MPI" summary "$SCRATCH/job.db"
expect_exit 0 "$BENCH_MPI" report "$SCRATCH/job.db"
left=$(cd "$SCRATCH" && ls -A job.*)
[ "$left" = "$(printf 'job.cfg\njob.db\njob.html\njob.log')" ] || fail "beside the database: $left"

# Errors name the file or the flag.
expect_exit 1 "$BENCH_MPI" summary "$SCRATCH/absent.db"
expect_output "bench_mpi: $SCRATCH/absent.db: no such file"
echo "not a database" >"$SCRATCH/text.db"
expect_exit 1 "$BENCH_MPI" summary "$SCRATCH/text.db"
expect_output "bench_mpi: $SCRATCH/text.db: not an SQLite database"
sql "$SCRATCH/other.db" "CREATE TABLE t (x)"
expect_exit 1 "$BENCH_MPI" summary "$SCRATCH/other.db"
expect_output "$SCRATCH/other.db: not a database of OMPL's benchmark schema: it has no experiments table"
expect_exit 2 "$BENCH_MPI" summary "$hand" --experiment nope
expect_output "bench_mpi: --experiment nope: $hand has no such experiment (it has sweep)"
expect_exit 2 "$BENCH_MPI" summary
expect_output "'summary' needs a database"
expect_exit 0 "$BENCH_MPI" summary --help
expect_output "Usage: bench_mpi summary DB [--experiment NAME]"
echo "summary: the numbers scipy gives for the same runs"
