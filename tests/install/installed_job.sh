#!/usr/bin/env bash
# cmake --install into a prefix, then the installed bench_mpi runs a shipped job under
# `mpirun -n 3` from a folder outside the source tree. As root, the source and build trees are
# hidden under empty mounts while it runs, so nothing of them (the build's program as the
# sandbox helper, a mesh, a plugin) can be used.
source "$(dirname "$0")/lib.sh"
install_prefix

for file in bin/bench_mpi include/bench_mpi/plugin.hpp share/man/man1/bench_mpi.1 \
    share/bash-completion/completions/bench_mpi lib/cmake/bench_mpi/bench_mpiConfig.cmake \
    lib/cmake/bench_mpi/bench_mpiConfigVersion.cmake lib/cmake/bench_mpi/bench_mpi_add_plugin.cmake \
    lib/pkgconfig/bench_mpi.pc share/bench_mpi/jobs/quick2d.cfg \
    share/bench_mpi/jobs/meshes/maze2d_world.obj share/bench_mpi/jobs/plugin/CMakeLists.txt \
    share/bench_mpi/cluster/slurm/bench_mpi.sbatch share/bench_mpi/cluster/README.md \
    share/doc/bench_mpi/README.md share/doc/bench_mpi/docs/jobs.md; do
    [ -f "$PREFIX/$file" ] || fail "not installed: $file"
done
# plugin.hpp includes nothing of bench_mpi's: it is the one header a plugin author needs.
[ "$(ls "$PREFIX/include/bench_mpi")" = plugin.hpp ] || fail "include/bench_mpi holds more than plugin.hpp"
# No installed text file (the package, the pc file, the man page, ...) names the trees.
naming=$(grep -rlIF -e "$SOURCE_DIR" -e "$BUILD_DIR" "$PREFIX" || true)
[ -z "$naming" ] || fail "installed files name the source or build tree: $naming"
for job in "$SOURCE_DIR"/jobs/*.cfg; do
    [ -f "$PREFIX/share/bench_mpi/jobs/${job##*/}" ] || fail "job not installed: ${job##*/}"
done

run=(mpirun -n 3 "${MPIRUN_FLAGS[@]}" "$PREFIX/bin/bench_mpi" --out "$SCRATCH/quick2d"
    "$PREFIX/share/bench_mpi/jobs/quick2d.cfg")
hidden=("$SOURCE_DIR")
case $BUILD_DIR/ in "$SOURCE_DIR"/*) ;; *) hidden+=("$BUILD_DIR") ;; esac
mpi_cleanup_start
mkdir "$SCRATCH/probe"
if [ "$(id -u)" -eq 0 ] &&
    unshare --mount --propagation private mount -t tmpfs none "$SCRATCH/probe" 2>/dev/null; then
    # shellcheck disable=SC2016
    expect_exit 0 unshare --mount --propagation private bash -c '
        count=$1; shift
        for ((i = 0; i < count; i++)); do
            mount -t tmpfs -o size=1m,ro none "$1" || exit 90
            shift
        done
        exec "$@"' hide "${#hidden[@]}" "${hidden[@]}" "${run[@]}"
    echo "ran with ${hidden[*]} hidden"
else
    echo "not root or no mount namespace: the source tree stays visible while the job runs"
    expect_exit 0 "${run[@]}"
fi
mpi_cleanup_end

db=$SCRATCH/quick2d.db
{ [ -f "$db" ] && [ -f "$SCRATCH/quick2d.log" ]; } || fail "no database or log at --out"
[ "$(sql "$db" "SELECT COUNT(*) FROM runs")" -eq 30 ] || fail "not 30 runs (3 planners x 10)"
[ "$(sql "$db" "SELECT COUNT(DISTINCT task_id) FROM runs")" -eq 30 ] || fail "a task twice"
per_planner=$(sql "$db" "SELECT p.name || '=' || COUNT(*) FROM runs r
                         JOIN plannerConfigs p ON p.id = r.plannerid GROUP BY p.name ORDER BY p.name")
[ "$per_planner" = "$(printf 'geometric_KPIECE1=10\ngeometric_PRM=10\ngeometric_RRTConnect=10')" ] ||
    fail "runs per planner: $per_planner"
not_completed=$(sql "$db" "SELECT COUNT(*) FROM runs r JOIN enums e ON e.name = 'termination'
                           AND e.value = r.termination WHERE e.description != 'completed'")
[ "$not_completed" -eq 0 ] || fail "$not_completed runs did not complete"
ranks=$(sql "$db" "SELECT GROUP_CONCAT(DISTINCT worker_rank) FROM (SELECT worker_rank FROM runs ORDER BY worker_rank)")
[ "$ranks" = "1,2" ] || fail "the runs were not made by ranks 1 and 2 of mpirun -n 3: $ranks"
echo "installed bench_mpi: 30 runs on ranks 1 and 2"
