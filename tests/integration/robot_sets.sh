#!/usr/bin/env bash
# `bench_mpi check` over every problem of VAMP's MotionBenchMaker sets of four robots (Panda,
# UR5, Fetch, Baxter), with no code of their own: skipped unless BENCH_MPI_ROBOT_SETS names a
# folder of panda/, ur5/, fetch/, baxter/ (each ROBOT.urdf, ROBOT.srdf, problems/<set>/). Every
# problem must load (exit status 0 or 1, never 2); how many starts and goals are valid, and the
# pairs in contact where not, are printed: published sets need not be valid with exact meshes.
source "$(dirname "$0")/lib.sh"
sets=${BENCH_MPI_ROBOT_SETS:-}
[ -n "$sets" ] && [ -d "$sets" ] || skip "BENCH_MPI_ROBOT_SETS is not set"

for robot in panda ur5 fetch baxter; do
    [ -f "$sets/$robot/$robot.urdf" ] || fail "no $sets/$robot/$robot.urdf"
    job="$SCRATCH/$robot.cfg"
    {
        printf '[problem]\nurdf = %s\nsrdf = %s\nproblems.invalid = skip\n' \
            "$sets/$robot/$robot.urdf" "$sets/$robot/$robot.srdf"
        # Fetch's states name its wheels, which its URDF has dropped.
        [ "$robot" != fetch ] || printf 'ignored_joints = l_wheel_joint r_wheel_joint\n'
        printf '[benchmark]\ntime_limit = 1\nmem_limit = 1000\nrun_count = 1\n[planner]\nrrtconnect =\n'
        for set in "$sets/$robot/problems"/*/; do
            printf '[experiment]\n[problem]\nproblems = %s\n' "${set%/}"
        done
    } >"$job"
    expect_exit 0 "$BENCH_MPI" check "$job"
    grep "^problem set '.*': [0-9]* problems" "$SCRATCH/out"
    grep -F "INVALID" "$SCRATCH/out" | grep -v "^INVALID" || true
done
