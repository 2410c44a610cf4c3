#!/usr/bin/env bash
# bench_mpi report in a real browser: pages of an optimizing job (progress), the kinodynamic job
# (solution difference), an imported OMPL log, a merged database of two versions, a parameter
# sweep (experiment parameters shown separate, with simplified values), and imported logs of a
# study with a problem sweep and a planner sweep (its Sweep plot over the planners' range, and
# over the passage width), a job under mpirun with both sweeps (over the goal's angle), and a
# robot study (jobs/arm.cfg: a set's problems pooled under its name), each opened from file:// by
# headless Chromium. Fails on an error of
# the page (in the browser's console or recorded by the page), on a plot that was not drawn, on
# a planner whose runs, solved count or median time on the page differ from the database's, on
# an overall performance axis without its unit, or on a sweep line whose runs and medians per
# value differ from the database's. Saves a screenshot of each page in the folder given (under
# the build folder), for a person to look at.
#   report_pages.sh SCREENSHOT_FOLDER
source "$(dirname "$0")/lib.sh"
screenshots=${1:?screenshot folder}
mkdir -p "$screenshots"
command -v chromium >/dev/null || skip "chromium is not installed"
checker="$(dirname "$0")/report_page_numbers.py"

# A job with a problem sweep (the goal's angle) and a planner sweep (RRT's range).
sed -e 's/^goal.theta = .*/goal.theta = sweep(0, 1.5708)/' -e 's/^run_count = .*/run_count = 6/' \
    -e 's/^time_limit = .*/time_limit = 0.5/' -e 's/^kpiece =$/rrt.range = sweep(2, 4, 8)/' \
    -e 's|meshes/|'"$SOURCE_DIR"'/jobs/meshes/|' -e '/^prm =$/d' "$SOURCE_DIR/jobs/quick2d.cfg" \
    >"$SCRATCH/sweep_job.cfg"

mpi_cleanup_start
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/optimizing" "$SOURCE_DIR/jobs/optimizing2d.cfg"
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/kinodynamic" "$SOURCE_DIR/jobs/kinodynamic.cfg"
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/job_sweep" "$SCRATCH/sweep_job.cfg"
# A robot study: the project's arm in its three problem sets, each set's problems pooled.
sed -e 's|robots/|'"$SOURCE_DIR"'/jobs/robots/|' -e 's/^run_count = .*/run_count = 1/' \
    "$SOURCE_DIR/jobs/arm.cfg" >"$SCRATCH/robot_job.cfg"
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/robot" "$SCRATCH/robot_job.cfg"
mpi_cleanup_end
expect_exit 0 "$BENCH_MPI" import "$SCRATCH/imported.db" "$SOURCE_DIR/tests/data/maze_se2_example.log"
# Two versions of one study: the optimizing job's database, and a copy of it labelled as the
# next OMPL version, merged into one.
cp "$SCRATCH/optimizing.db" "$SCRATCH/next.db"
sql "$SCRATCH/next.db" "UPDATE experiments SET version = 'OMPL 1.6.0'"
expect_exit 0 "$BENCH_MPI" merge "$SCRATCH/merged.db" "$SCRATCH/optimizing.db" "$SCRATCH/next.db"

# A parameter sweep: the imported experiment again with another parameter value (slower), so
# that one experiment name has two experiments rows (shown pooled or separate).
cp "$SCRATCH/imported.db" "$SCRATCH/sweep.db"
sql "$SCRATCH/sweep.db" "CREATE TEMP TABLE e AS SELECT * FROM experiments;
    UPDATE e SET id = id + 1000, num_obstacles = num_obstacles + 10; INSERT INTO experiments SELECT * FROM e;
    CREATE TEMP TABLE r AS SELECT * FROM runs;
    UPDATE r SET id = id + 1000, experimentid = experimentid + 1000, time = time * 2;
    INSERT INTO runs SELECT * FROM r"

# A study with sweeps, as a job with sweeps names its experiments and planners: logs made by
# sweep_logs.py (a problem sweep of passage widths and goal angles, RRT's range over 2, 4, 8).
expect_exit 0 /usr/bin/python3 "$(dirname "$0")/sweep_logs.py" "$SCRATCH/sweep_logs"
expect_exit 0 "$BENCH_MPI" import "$SCRATCH/swept.db" "$SCRATCH"/sweep_logs/*.log
cp "$SCRATCH/swept.db" "$SCRATCH/planner_sweep.db"
cp "$SCRATCH/swept.db" "$SCRATCH/problem_sweep.db"

# The default page name: next to the database.
expect_exit 0 "$BENCH_MPI" report "$SCRATCH/imported.db"
[ -f "$SCRATCH/imported.html" ] || fail "no imported.html next to imported.db"
expect_output "imported.html: 4 runs"

# Each page with what its overall performance plot must show: time (the default), and for the
# kinodynamic job the distance to the goal, chosen in the page's address.
# The sweep pages: the problem sweep's base name (its experiments together), the line checked.
declare -A address=([optimizing]="" [kinodynamic]="#attribute=solution_difference" [imported]=""
    [merged]="" [sweep]="#parameters=separate&simplified=1&attribute=solution_length"
    [planner_sweep]="#experiment=narrow&sweep=range"
    [problem_sweep]="#experiment=narrow&sweep=passage&sweep-log-x=1&parameters=separate"
    [job_sweep]="#experiment=maze2d&sweep=goal_theta" [robot]="#experiment=table_bench_arm")
declare -A attribute=([optimizing]=time [kinodynamic]=solution_difference [imported]=time
    [merged]=time [sweep]=solution_length [planner_sweep]=time [problem_sweep]=time
    [job_sweep]=time [robot]=time)
declare -A axis=([optimizing]="time (s)" [kinodynamic]="solution difference" [imported]="time (s)"
    [merged]="time (s)" [sweep]="solution length" [planner_sweep]="time (s)"
    [problem_sweep]="time (s)" [job_sweep]="time (s)" [robot]="time (s)")
declare -A sweep_line=([planner_sweep]="RRT" [problem_sweep]="RRT range=2"
    [job_sweep]="RRT range=4")
for name in optimizing kinodynamic imported merged sweep planner_sweep problem_sweep job_sweep robot; do
    page="$SCRATCH/$name.html"
    expect_exit 0 "$BENCH_MPI" report "$SCRATCH/$name.db" -o "$page"
    url="file://$page${address[$name]}"
    browser=(chromium --headless --no-sandbox --disable-gpu --virtual-time-budget=60000)
    "${browser[@]}" --enable-logging=stderr --dump-dom "$url" >"$SCRATCH/$name.dom" \
        2>"$SCRATCH/$name.console" || fail "$name: chromium failed: $(tail -5 "$SCRATCH/$name.console")"
    # The page's own console errors (Chromium's dbus complaints are not CONSOLE lines).
    if grep -E 'CONSOLE' "$SCRATCH/$name.console" | grep -E 'Uncaught|TypeError|ReferenceError|Error'; then
        fail "$name: the page logged errors"
    fi
    expect_exit 0 /usr/bin/python3 "$checker" "$SCRATCH/$name.dom" "$SCRATCH/$name.db" \
        ${sweep_line[$name]:+"${sweep_line[$name]}"}
    expect_output "attribute ${attribute[$name]}; axis ${axis[$name]}"
    [ -z "${sweep_line[$name]:-}" ] || expect_output "matches the database"
    cat "$SCRATCH/out"
    [ "$name" != merged ] || expect_output "maze2d_opt (OMPL 1.6.0)"  # the newest version first
    # Without sweeps, the Sweep section says so.
    [ "$name" != imported ] || grep -qF 'No swept values in this experiment' "$SCRATCH/$name.dom" ||
        fail "imported: the Sweep section does not say that there are no swept values"
    # The base name's experiments separate, named by their parameters of three types.
    if [ "$name" = problem_sweep ] && ! grep -qF \
        'data-planner="RRT range=2 goal theta=1.5708, passage=2.0, world=passage-2.obj"' "$SCRATCH/$name.dom"; then
        fail "problem_sweep: no separate boxes per experiment of the base name"
    fi
    # The set's four problems pooled under its name: 4 problems x 1 run per planner.
    if [ "$name" = robot ]; then
        expect_output "table_bench_arm (OMPL 1.5.2): 2 planners match the database"
        [ "$(sql "$SCRATCH/robot.db" "SELECT COUNT(*) FROM runs r JOIN experiments e
             ON e.id = r.experimentid WHERE e.name LIKE 'table_bench_arm_problem=%'")" -eq 8 ] ||
            fail "robot: not 8 runs of table_bench_arm"
    fi
    if [ "$name" = sweep ]; then  # one box per parameter value, the simplified value beside it
        grep -qF 'data-planner="RRTConnect num obstacles=20 (simplified)"' "$SCRATCH/$name.dom" ||
            fail "sweep: no separate boxes with simplified values"
    fi
    "${browser[@]}" --window-size=1400,4200 --hide-scrollbars --screenshot="$screenshots/$name.png" \
        "$url" >/dev/null 2>&1 || fail "$name: no screenshot"
    [ -s "$screenshots/$name.png" ] || fail "$name: empty screenshot"
done

# The merged database's regression plot has one bar series per version.
grep -q '"versions":\["OMPL 1.5.2","OMPL 1.6.0"\]' "$SCRATCH/merged.html" ||
    fail "the merged page does not list both versions"
echo "screenshots in $screenshots"
