#!/usr/bin/env bash
# A robot job's errors (docs/robots.md): each a message naming the file and line, exit status 2,
# nothing written, from a run, --dry-run and check alike. The files' own mistakes are the robot
# unit tests' (tests/data/robots/probe); here, what the job says and how the program answers.
source "$(dirname "$0")/lib.sh"

probe="$SOURCE_DIR/tests/data/robots/probe"
mkdir -p "$SCRATCH/job"
good="$SCRATCH/job/good.cfg"
cat >"$good" <<EOF
[problem]
urdf = $probe/probe.urdf
srdf = $probe/probe.srdf
scene = $probe/cases/scene0002.yaml
request = $probe/cases/request0002.yaml
[benchmark]
time_limit = 0.5
mem_limit = 1000
run_count = 1
[planner]
rrtconnect =
EOF

# variant NAME SED-EXPRESSION: a copy of the good job with one change.
variant() {
    sed -e "$2" "$good" >"$SCRATCH/job/$1.cfg"
    echo "$SCRATCH/job/$1.cfg"
}

no_output_written() {
    [ -z "$(ls "$SCRATCH/job" | grep -E '\.(db|log|path)$' || true)" ] || fail "output was written"
}

# expect_job_error CFG TEXT [COMMANDS]: a run, --dry-run and check (or those of COMMANDS) all
# refuse CFG with TEXT, writing nothing.
expect_job_error() {
    for command in ${3-"" --dry-run check}; do
        expect_exit 2 "$BENCH_MPI" $command "$1"
        expect_output "$2"
        no_output_written
    done
}

expect_exit 0 "$BENCH_MPI" check "$good"
expect_output "start: valid"

expect_job_error "$(variant missing_urdf 's|probe.urdf|no_such.urdf|')" \
    "missing_urdf.cfg:2: cannot read the URDF '$probe/no_such.urdf'"
expect_job_error "$(variant bad_mesh 's|probe.urdf|bad_package.urdf|')" \
    "bad_package.urdf:28: 'package://no_such_package/cube_20mm.stl' does not resolve"
expect_job_error "$(variant bad_primitive 's|cases/scene0002.yaml|bad/unknown_primitive.scene.yaml|')" \
    "unknown_primitive.scene.yaml:31: unknown primitive type 'torus'"
expect_job_error "$(variant no_srdf '/^srdf/d')" "no_srdf.cfg:1: missing srdf"
expect_job_error "$(variant no_request '/^request/d')" "no_request.cfg:4: missing request"
expect_job_error "$(variant rigid_key 's/^\[benchmark\]/world = walls.obj\n&/')" \
    "rigid_key.cfg:6: world does not apply to a robot problem"
expect_job_error "$(variant unknown_group 's/^\[benchmark\]/group = arm\n&/')" \
    "unknown_group.cfg:6: the SRDF $probe/probe.srdf defines no group arm"
expect_job_error "$(variant start_joint 's/^\[benchmark\]/start = elbow_joint=1\n&/')" \
    "start_joint.cfg:6: the robot probe has no joint elbow_joint"
expect_job_error "$(variant goal_limits 's/^\[benchmark\]/goal = 0.7 0\n&/')" \
    "goal_limits.cfg:6: the goal's slider_joint = 0.7 is outside its limits [0, 0.5]"
expect_job_error "$(variant group_state 's/^\[benchmark\]/start = away\n&/')" \
    "group_state.cfg:6: group probe has no group state away in the SRDF; it has back, home"
# ignored_joints is a robot key: joints the robot lacks are accepted, one it has is an error.
expect_exit 0 "$BENCH_MPI" --dry-run "$(variant ignored 's/^\[benchmark\]/ignored_joints = l_wheel_joint\n&/')"
expect_job_error "$(variant ignored_own 's/^\[benchmark\]/ignored_joints = turn_joint\n&/')" \
    "ignored_own.cfg:6: ignored_joints names turn_joint, a joint of the robot probe"
# collision_checker: fcl or vamp; vamp for a robot VAMP knows, in a bench_mpi built with VAMP
# (else the error says how to get it).
expect_job_error "$(variant bad_checker 's/^\[benchmark\]/collision_checker = spheres\n&/')" \
    "bad_checker.cfg:6: collision_checker = 'spheres' is neither fcl nor vamp"
vamp_job=$(variant vamp_checker 's/^\[benchmark\]/collision_checker = vamp\n&/')
if [ "${BENCH_MPI_WITH_VAMP:?run through ctest}" = ON ]; then
    expect_job_error "$vamp_job" \
        "vamp_checker.cfg:6: collision_checker = vamp: group probe (slider_joint, "
    expect_output "is none of VAMP's robots, whose groups are panda (panda_joint1, "
else
    expect_job_error "$vamp_job" \
        "vamp_checker.cfg:6: collision_checker = vamp: this bench_mpi was built without VAMP"
    expect_output "(cluster/build-ompl.sh SRC PREFIX --with-vamp)"
    expect_output "docs/install.md"
fi
# A control planner on a robot problem says why (check looks at the problem only).
control=$(variant control_planner 's/^rrtconnect =/syclopest =/')
expect_job_error "$control" "control_planner.cfg:11: planner 'syclopest' is a control planner" \
    --dry-run
expect_exit 2 "$BENCH_MPI" "$control"
expect_output "control_planner.cfg:11: planner 'syclopest' is a control planner"
no_output_written
# The start must be valid: a problem with an invalid start is named.
expect_exit 2 "$BENCH_MPI" "$(variant invalid_start 's|0002.yaml|0001.yaml|')"
expect_output "invalid_start.cfg:5: NO_NAME: the start is not valid: turner × probe_box"
no_output_written

# A set: a folder that is not there, a number it lacks, a scene without its request.
mkdir -p "$SCRATCH/set"
cp "$probe"/cases/scene000[1-3].yaml "$probe"/cases/request000[1-2].yaml "$SCRATCH/set/"
set_job=$(variant set 's|^scene = .*|problems = '"$SCRATCH/set"'|; /^request/d')
expect_job_error "$set_job" "set.cfg:4: problems = '$SCRATCH/set': problem 0003 of $SCRATCH/set has no request0003.yaml"
cp "$probe/cases/request0003.yaml" "$SCRATCH/set/"
expect_job_error "$(variant set_missing 's|^scene = .*|problems = '"$SCRATCH/no_set"'|; /^request/d')" \
    "set_missing.cfg:4: problems = '$SCRATCH/no_set': $SCRATCH/no_set does not exist"
expect_job_error "$(variant set_number 's|^scene = .*|problems = '"$SCRATCH/set"'\nproblems.numbers = 2..5|; /^request/d')" \
    "set_number.cfg:5: problems.numbers = '2..5': $SCRATCH/set has no problem 4 (it has 3, numbered 0001 to 0003)"
# Problems 1 and 3 have invalid starts: check names them and exits 1; a run refuses the set,
# naming the first.
expect_exit 1 "$BENCH_MPI" check "$set_job"
expect_output "set_problem=0001: start INVALID (turner × probe_box), goal valid"
expect_output "set_problem=0003: start INVALID (tip × probe_box), goal valid"
expect_output "problem set 'set': 3 problems, 1 valid starts, 3 valid goals; 2 invalid problems"
expect_exit 2 "$BENCH_MPI" "$set_job"
expect_output "set.cfg:4: set_problem=0001: the start is not valid: turner × probe_box"
no_output_written
echo "robot job errors: file:line, exit 2, nothing written"

# problems.invalid = skip: check passes, saying so; a run leaves them out (their rows say why,
# with no runs) and runs the rest.
skip_job=$(variant skip 's|^scene = .*|problems = '"$SCRATCH/set"'\nproblems.invalid = skip|; /^request/d')
expect_exit 0 "$BENCH_MPI" check "$skip_job"
expect_output "2 invalid problems, left out of a run (problems.invalid = skip)"
expect_exit 0 "$BENCH_MPI" --out "$SCRATCH/skip" "$skip_job"
expect_output "problem set 'set': 2 problems left out (problems.invalid = skip):"
expect_output "  set_problem=0003 (the start is not valid: tip × probe_box)"
[ "$(sql "$SCRATCH/skip.db" "SELECT COUNT(*) FROM runs")" -eq 1 ] || fail "not one run"
[ "$(sql "$SCRATCH/skip.db" "SELECT group_concat(name || ' ' || runcount, ', ') FROM experiments")" = \
    "set_problem=0001 0, set_problem=0002 1, set_problem=0003 0" ] || fail "the rows' run counts"
sql "$SCRATCH/skip.db" "SELECT setup FROM experiments WHERE name = 'set_problem=0001'" |
    grep -q "^Skipped (problems.invalid = skip): the start is not valid: turner × probe_box" ||
    fail "the skipped problem's setup does not say why"
"${OMPL_ROUNDTRIP_CHECK:?}" "$SCRATCH/skip.db" "$SCRATCH"/skip.*.log ||
    fail "round trip through ompl_benchmark_statistics differs"
echo "problems.invalid = skip: 2 of 3 left out, named, with rows of no runs"
