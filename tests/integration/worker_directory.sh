#!/usr/bin/env bash
# Ranks started in another working directory than the master's (PBS and LSF start them in the
# home folder) resolve the job's meshes as the master does: the job file goes to them as an
# absolute path. mpirun starts the master in the job's folder, given the job as a relative path,
# and the worker in an empty folder.
source "$(dirname "$0")/lib.sh"
mpi_cleanup_on_exit
mkdir -p "$SCRATCH/job/meshes" "$SCRATCH/elsewhere"
cp "$SOURCE_DIR"/jobs/meshes/{block2d_robot.ply,maze2d_world.obj} "$SCRATCH/job/meshes/"
sed -e 's|\.\./\.\./jobs/meshes/|meshes/|' "$SOURCE_DIR/tests/data/deterministic.cfg" >"$SCRATCH/job/job.cfg"
cd "$SCRATCH/job"
expect_exit 0 mpirun "${MPIRUN_FLAGS[@]}" -n 1 -wdir "$SCRATCH/job" "$BENCH_MPI" --out result job.cfg \
    : -n 1 -wdir "$SCRATCH/elsewhere" "$BENCH_MPI" job.cfg
[ "$(sql result.db "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")" = "24 24" ] ||
    fail "the job is not complete"
[ "$(sql result.db "SELECT value FROM bench_job WHERE key = 'state'")" = complete ] ||
    fail "the job is not marked complete"
echo "a worker in another folder ran every task"
