#!/usr/bin/env bash
# bench_mpi report in a real browser: pages of an optimizing job (progress), the kinodynamic job
# (solution difference), an imported OMPL log, a merged database of two versions, a parameter
# sweep (experiment parameters shown separate, with simplified values), and imported logs of a
# study with a problem sweep and a planner sweep (its Sweep plot over the planners' range, and
# over the passage width), a job under mpirun with both sweeps (over the goal's angle), a
# problem set under mpirun (its Suite section checked against sqlite3, numpy and scipy, and a
# click on a problem of its map), a problem set of 700 problems x 10 planners x 10 runs, and a
# robot study (jobs/arm.cfg: a set's problems pooled under its name, its Suite section checked
# as the problem set's), each opened from file:// by
# headless Chromium. Fails on an error of
# the page (in the browser's console or recorded by the page), on a plot that was not drawn, on
# a planner whose runs, solved count, median time or paths refused by the check on the page
# differ from the database's, on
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

# A problem set: a problem sweep of the goal's angle (four problems), four planners, one of
# them optimizing (best-cost progress), one the fault-injection plugin's HugePath, whose paths
# (states at 1e308) the check refuses: its solved runs are paths refused by the check.
sed -e 's/^goal.theta = .*/goal.theta = sweep(0, 0.7854, 1.5708, 2.3562)/' \
    -e 's/^run_count = .*/run_count = 5/' -e 's/^time_limit = .*/time_limit = 0.3/' \
    -e 's/^prm =$/rrtstar =\nhugepath =/' -e 's|meshes/|'"$SOURCE_DIR"'/jobs/meshes/|' \
    "$SOURCE_DIR/jobs/quick2d.cfg" >"$SCRATCH/suite_job.cfg"

mpi_cleanup_start
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/optimizing" "$SOURCE_DIR/jobs/optimizing2d.cfg"
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/kinodynamic" "$SOURCE_DIR/jobs/kinodynamic.cfg"
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/job_sweep" "$SCRATCH/sweep_job.cfg"
expect_exit 0 run_mpi 3 "$BENCH_MPI" --plugin "${FAULT_PLUGIN:?}" --out "$SCRATCH/suite" \
    "$SCRATCH/suite_job.cfg"
# A robot study: the project's arm in its three problem sets, each set's problems pooled.
sed -e 's|robots/|'"$SOURCE_DIR"'/jobs/robots/|' -e 's/^run_count = .*/run_count = 1/' \
    "$SOURCE_DIR/jobs/arm.cfg" >"$SCRATCH/robot_job.cfg"
expect_exit 0 run_mpi 2 "$BENCH_MPI" --out "$SCRATCH/robot" "$SCRATCH/robot_job.cfg"
mpi_cleanup_end
expect_exit 0 "$BENCH_MPI" import "$SCRATCH/imported.db" "$SOURCE_DIR/tests/data/maze_se2_example.log"
# Two versions of one study: the optimizing job's database, and a copy of it labelled as the
# next OMPL release than the one that ran, merged into one.
ran=$(sql "$SCRATCH/optimizing.db" "SELECT version FROM experiments LIMIT 1")
next=$(awk -F'[ .]' '{ printf "OMPL %d.%d.0", $2, $3 + 1 }' <<<"$ran")
cp "$SCRATCH/optimizing.db" "$SCRATCH/next.db"
sql "$SCRATCH/next.db" "UPDATE experiments SET version = '$next'"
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

# As many problems as a robot's MotionBenchMaker set: 700 x 10 planners x 10 runs.
expect_exit 0 /usr/bin/python3 "$(dirname "$0")/suite_set.py" "$SCRATCH/problem_set.db" 700 10 10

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
    [job_sweep]="#experiment=maze2d&sweep=goal_theta" [suite]="" [problem_set]=""
    [robot]="#experiment=table_bench_arm&suite=table_bench_arm")
declare -A attribute=([optimizing]=time [kinodynamic]=solution_difference [imported]=time
    [merged]=time [sweep]=solution_length [planner_sweep]=time [problem_sweep]=time
    [job_sweep]=time [suite]=time [problem_set]=time [robot]=time)
declare -A axis=([optimizing]="time (s)" [kinodynamic]="solution difference" [imported]="time (s)"
    [merged]="time (s)" [sweep]="solution length" [planner_sweep]="time (s)"
    [problem_sweep]="time (s)" [job_sweep]="time (s)" [suite]="time (s)" [problem_set]="time (s)"
    [robot]="time (s)")
declare -A sweep_line=([planner_sweep]="RRT" [problem_sweep]="RRT range=2"
    [job_sweep]="RRT range=4")
# The Suite section's problems: every experiment of the database, or those of the set shown.
declare -A suite_problems=([suite]=4 [problem_set]=700 [robot]=4)
declare -A suite_set=([robot]=table_bench_arm)
for name in optimizing kinodynamic imported merged sweep planner_sweep problem_sweep job_sweep \
    suite problem_set robot; do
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
    # HugePath's 20 runs: the check of refused paths is not of zeros only.
    [ "$name" != suite ] || expect_output "paths refused 20;"
    cat "$SCRATCH/out"
    [ "$name" != merged ] || expect_output "maze2d_opt ($next)"  # the newest version first
    # Without sweeps or nodes, those sections say so in a line, with no empty plot.
    [ "$name" != imported ] || grep -qF 'No swept values in this experiment' "$SCRATCH/$name.dom" ||
        fail "imported: the Sweep section does not say that there are no swept values"
    [ "$name" != imported ] || expect_output "nothing to show in suite, sweep, nodes;"
    # The base name's experiments separate, named by their parameters of three types.
    if [ "$name" = problem_sweep ] && ! grep -qF \
        'data-planner="RRT range=2 goal theta=1.5708, passage=2.0, world=passage-2.obj"' "$SCRATCH/$name.dom"; then
        fail "problem_sweep: no separate boxes per experiment of the base name"
    fi
    # The set's four problems pooled under its name: 4 problems x 1 run per planner.
    if [ "$name" = robot ]; then
        expect_output "table_bench_arm ($ran): 2 planners match the database"
        [ "$(sql "$SCRATCH/robot.db" "SELECT COUNT(*) FROM runs r JOIN experiments e
             ON e.id = r.experimentid WHERE e.name LIKE 'table_bench_arm_problem=%'")" -eq 8 ] ||
            fail "robot: not 8 runs of table_bench_arm"
    fi
    if [ "$name" = sweep ]; then  # one box per parameter value, the simplified value beside it
        grep -qF 'data-planner="RRTConnect num obstacles=20 (simplified)"' "$SCRATCH/$name.dom" ||
            fail "sweep: no separate boxes with simplified values"
    fi
    if [ -n "${suite_problems[$name]:-}" ]; then
        expect_exit 0 /usr/bin/python3 "$(dirname "$0")/report_suite_numbers.py" \
            "$SCRATCH/$name.dom" "$SCRATCH/$name.db" "${suite_problems[$name]}" ${suite_set[$name]:-}
        expect_output "match the database"
        [ "$name" != suite ] || expect_output " 20 paths refused by the check"
        cat "$SCRATCH/out"
    fi
    height=4200
    [ -z "${suite_problems[$name]:-}" ] || height=9000  # the Suite section above the rest
    "${browser[@]}" --window-size=1400,$height --hide-scrollbars \
        --screenshot="$screenshots/$name.png" "$url" >/dev/null 2>&1 || fail "$name: no screenshot"
    [ -s "$screenshots/$name.png" ] || fail "$name: empty screenshot"
done

# The merged database's versions are both offered, the newest chosen.
grep -qF "<option value=\"$ran\">$ran</option><option value=\"$next\">" \
    "$SCRATCH/merged.dom" || fail "the merged page does not offer both versions"
# A click on a problem of the map opens its own sections: the page in a frame of a page that
# waits for it to be drawn, clicks the first problem and writes what the page then shows.
cat >"$SCRATCH/click.html" <<'EOF'
<!DOCTYPE html>
<html><body><pre id="out">not drawn</pre>
<iframe id="report" src="suite.html" style="width: 1400px; height: 3000px"></iframe>
<script>
const poll = setInterval(() => {
  const page = document.getElementById("report").contentDocument;
  if (!page || !page.body || page.body.dataset.rendered !== "yes") return;
  clearInterval(poll);
  const link = page.querySelector("#suite-map-table a");
  link.click();
  document.getElementById("out").textContent = "clicked " + link.textContent + "; experiment " +
      page.getElementById("experiment").value + "; success table of " +
      page.getElementById("success-table").dataset.experiment + "; errors: " +
      page.getElementById("page-errors").textContent.trim();
}, 50);
</script></body></html>
EOF
chromium --headless --no-sandbox --disable-gpu --virtual-time-budget=60000 \
    --allow-file-access-from-files --dump-dom "file://$SCRATCH/click.html" >"$SCRATCH/click.dom" \
    2>/dev/null || fail "the click page: chromium failed"
clicked=$(sed -n 's|.*<pre id="out">\(.*\)</pre>.*|\1|p' "$SCRATCH/click.dom")
echo "$clicked"
problem=$(sed -n 's/^clicked \([^;]*\);.*/\1/p' <<<"$clicked")
[ -n "$problem" ] || fail "the click page did not click a problem: $clicked"
[[ $clicked == "clicked $problem; experiment $problem; success table of $problem; errors: " ]] ||
    fail "a click on $problem in the map did not open its sections: $clicked"

echo "screenshots in $screenshots"
