#!/usr/bin/env bash
# Failures to store stop the job cleanly. A log that cannot be written: exit 1, the job stays
# stopped (complete only once its logs are written), and --resume writes them. A disk that fills
# during a job: --out on a small tmpfs (mounting needs root; skipped where it is not permitted).
# Without mpirun and under mpirun -n 2, the master stops at the first run it cannot store, exits
# 1, marks the job stopped with the reason, and keeps every run stored before intact; once the
# disk has room again, --resume completes the job with one row per task.
source "$(dirname "$0")/lib.sh"
runs=120
job="$SCRATCH/disk_full.cfg"
{
    maze_problem maze2d_disk_full 15 15 1.5708
    cat <<CFG
[benchmark]
time_limit = 10
mem_limit = 1000
run_count = 60
seed = 42
[planner]
rrtconnect =
kpiece =
CFG
} >"$job"

out="$SCRATCH/unwritable_log"
mkdir -p "$out.log"  # a folder where the log goes
expect_exit 1 "$BENCH_MPI" --out "$out" "$job"
expect_output "cannot write $out.log"
[ "$(sql "$out.db" "SELECT value FROM bench_job WHERE key = 'state'")" = stopped ] ||
    fail "a job whose log was not written is not marked stopped"
[ "$(sql "$out.db" "SELECT COUNT(*) FROM runs")" = $runs ] || fail "runs lost with the log"
rmdir "$out.log"
expect_exit 0 "$BENCH_MPI" --resume --out "$out" "$job"
expect_output "resuming: $runs of $runs runs are stored already"
[ "$(sql "$out.db" "SELECT value FROM bench_job WHERE key = 'state'")" = complete ] ||
    fail "the resumed job is not marked complete"
"${OMPL_ROUNDTRIP_CHECK:?}" "$out.db" "$out.log" >/dev/null || fail "the log written on resume is not the database's"
echo "a log that cannot be written: stopped, then written by --resume"

disks=()
cleanup() {
    for disk in "${disks[@]}"; do umount "$disk" 2>/dev/null || true; done
    mpi_cleanup_end
    rm -rf "$SCRATCH"
}
mpi_cleanup_start
trap cleanup EXIT

# small_disk NAME: a 1 MB tmpfs (the job's database needs about 2 MB), printed.
small_disk() {
    local disk="$SCRATCH/$1"
    mkdir -p "$disk"
    mount -t tmpfs -o size=1m tmpfs "$disk" 2>/dev/null || skip "cannot mount a tmpfs here"
    disks+=("$disk")
}

stored_rows="SELECT task_id, status, graph_states, solution_length FROM runs ORDER BY task_id"
for launcher in alone mpi; do
    small_disk "$launcher"
    disk="$SCRATCH/$launcher"
    out="$disk/job"
    run=("$BENCH_MPI")
    [ "$launcher" = alone ] || run=(run_mpi 2 "$BENCH_MPI")
    expect_exit 1 "${run[@]}" --out "$out" "$job"
    expect_output "database or disk is full"
    expect_output "bench_mpi --resume --out $out"
    [ "$(sql "$out.db" "SELECT value FROM bench_job WHERE key = 'state'")" = stopped ] ||
        fail "$launcher: the job is not marked stopped"
    reason=$(sql "$out.db" "SELECT value FROM bench_job WHERE key = 'stop reason'")
    case "$reason" in *"database or disk is full"*) ;; *) fail "$launcher: stop reason '$reason'" ;; esac
    [ "$(sql "$out.db" "PRAGMA integrity_check")" = ok ] || fail "$launcher: database damaged"
    sql "$out.db" "$stored_rows" >"$SCRATCH/$launcher.before"
    stored=$(wc -l <"$SCRATCH/$launcher.before")
    [ "$stored" -gt 0 ] && [ "$stored" -lt $runs ] || fail "$launcher: $stored runs stored on a full disk"
    [ "$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) FROM runs")" = "$stored" ] || fail "$launcher: a task twice"

    mount -o remount,size=64m "$disk"
    expect_exit 0 "${run[@]}" --resume --out "$out" "$job"
    expect_output "resuming: $stored of $runs runs are stored already"
    [ "$(sql "$out.db" "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")" = "$runs $runs" ] ||
        fail "$launcher: the resume did not complete the job exactly"
    [ "$(sql "$out.db" "SELECT value FROM bench_job WHERE key = 'state'")" = complete ] ||
        fail "$launcher: the job is not marked complete"
    [ -z "$(sql "$out.db" "SELECT value FROM bench_job WHERE key = 'stop reason'")" ] ||
        fail "$launcher: the stop reason outlived the resume"
    sql "$out.db" "$stored_rows" | grep -Fxf "$SCRATCH/$launcher.before" >"$SCRATCH/$launcher.after" || true
    cmp -s "$SCRATCH/$launcher.before" "$SCRATCH/$launcher.after" || fail "$launcher: rows stored before the disk filled changed"
    "${OMPL_ROUNDTRIP_CHECK:?}" "$out.db" "$out.log" >/dev/null || fail "$launcher: the log is not the database's"
    echo "$launcher: the disk filled after $stored of $runs runs; stopped, kept, resumed to completion"
done
