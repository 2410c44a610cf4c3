#!/usr/bin/env bash
# Every error a user can cause: a clear message naming the flag or file:line, exit status 2,
# and nothing written.
source "$(dirname "$0")/lib.sh"

mkdir -p "$SCRATCH/job/meshes"
cp "$SOURCE_DIR"/jobs/meshes/* "$SCRATCH/job/meshes/"
good="$SCRATCH/job/good.cfg"
sed -e 's/^run_count = .*/run_count = 1/' -e 's/^time_limit = .*/time_limit = 0.2/' \
    "$SOURCE_DIR/jobs/quick2d.cfg" >"$good"

# variant NAME SED-EXPRESSION: a copy of the good job with one change.
variant() {
    sed -e "$2" "$good" >"$SCRATCH/job/$1.cfg"
    echo "$SCRATCH/job/$1.cfg"
}

no_output_written() {
    [ -z "$(ls "$SCRATCH/job" | grep -E '\.(db|log)$' || true)" ] || fail "output was written"
}

expect_exit 2 "$BENCH_MPI" --frobnicate "$good"
expect_output "unknown option '--frobnicate'"
expect_exit 2 "$BENCH_MPI" --order=random "$good"
expect_output "--order: must be 'roundrobin' or 'ompl', not 'random'"
expect_exit 2 "$BENCH_MPI"
expect_output "no job file given"
expect_output "Usage: bench_mpi [OPTIONS] JOB.cfg"
# An option of another command names both, with the usage of the command given.
expect_exit 2 "$BENCH_MPI" --path "$SCRATCH/x.path" "$good"
expect_output "--path is an option of 'bench_mpi check', not of 'bench_mpi'"
expect_exit 2 "$BENCH_MPI" --dry-run check "$good"
expect_output "--dry-run is an option of 'bench_mpi', not of 'bench_mpi check'"
expect_output "Usage: bench_mpi check JOB.cfg"
expect_exit 2 "$BENCH_MPI" merge "$SCRATCH/a.db" "$SCRATCH/b.db" --out "$SCRATCH/x"
expect_output "--out is an option of 'bench_mpi', not of 'bench_mpi merge'"
# Each subcommand's help lists its own options only.
expect_exit 0 "$BENCH_MPI" check --help
expect_output "--path FILE"
! grep -qF -- "--out" "$SCRATCH/out" || fail "check --help lists --out"
expect_exit 0 "$BENCH_MPI" --help
expect_output "Subcommands:"
expect_exit 2 "$BENCH_MPI" "$SCRATCH/job/missing.cfg"
expect_output "missing.cfg: cannot read job file"

bad=$(variant unknown_key 's/^mem_limit/memory_limit/')
expect_exit 2 "$BENCH_MPI" "$bad"
expect_output "unknown_key.cfg:17:"
no_output_written

bad=$(variant bad_number 's/^time_limit = .*/time_limit = fast/')
expect_exit 2 "$BENCH_MPI" "$bad"
expect_output "bad_number.cfg:16:"
no_output_written

bad=$(variant missing_mesh 's#^robot = .*#robot = meshes/nothing.obj#')
expect_exit 2 "$BENCH_MPI" "$bad"
expect_output "missing_mesh.cfg:6:"
expect_output "nothing.obj"
no_output_written

bad=$(variant unknown_planner 's/^kpiece =/kpeice =/')
expect_exit 2 "$BENCH_MPI" "$bad"
expect_output "unknown_planner.cfg:23: unknown planner 'kpeice'"
no_output_written

bad=$(variant unknown_param 's/^prm =/prm.range = 3/')
expect_exit 2 "$BENCH_MPI" "$bad"
expect_output "unknown_param.cfg:24: planner 'prm' has no parameter 'range'; it declares: max_nearest_neighbors"
no_output_written

bad=$(variant start_in_wall 's/^start.y = .*/start.y = -7/')
expect_exit 2 "$BENCH_MPI" "$bad"
expect_output "start_in_wall.cfg:8: start state is not valid"
no_output_written

# A kinodynamic problem takes control planners only, and only the systems OMPL.app has.
bad=$(variant control 's/^\[problem\]/[problem]\ncontrol = kinematic_car/')
expect_exit 2 "$BENCH_MPI" "$bad"
expect_output "planner 'prm' is a geometric planner"
no_output_written

bad=$(variant control_unknown 's/^\[problem\]/[problem]\ncontrol = hovercraft/')
expect_exit 2 "$BENCH_MPI" "$bad"
expect_output "hovercraft"
no_output_written

# A database is never silently overwritten; the one there stays as it was.
echo "precious" >"$SCRATCH/job/good.db"
expect_exit 2 "$BENCH_MPI" "$good"
expect_output "good.db"
[ "$(cat "$SCRATCH/job/good.db")" = precious ] || fail "existing database was changed"
rm "$SCRATCH/job/good.db"

# Unwritable output.
mkdir "$SCRATCH/readonly"
chmod 555 "$SCRATCH/readonly"
if [ "$(id -u)" -ne 0 ]; then  # root writes anywhere; a file in the way works for everyone
    expect_exit 2 "$BENCH_MPI" --out "$SCRATCH/readonly/x" "$good"
fi
touch "$SCRATCH/notadir"
expect_exit 2 "$BENCH_MPI" --out "$SCRATCH/notadir/x" "$good"
expect_output "notadir"

echo "all error cases behaved"
