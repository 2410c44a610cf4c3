#!/bin/bash
# bench_mpi under Slurm. Copy this file, edit the marked block, submit:
#     sbatch bench_mpi.sbatch
# It always runs `bench_mpi --resume`, which starts the job when its database does not exist
# and otherwise runs exactly the tasks the database lacks. When the time limit comes near,
# Slurm sends the warning signal below; the script forwards it, bench_mpi stores what is in
# flight, writes the logs and marks the job stopped, and the script requeues itself: the
# requeued job (same job id, same output file) goes on where this one stopped. A plain
# `scancel` stops the job for good (resubmit to go on). See cluster/README.md.
#
# Fixed settings, keep them:
#SBATCH --signal=B:USR1@180
#SBATCH --requeue
#SBATCH --open-mode=append
#
# ============================== EDIT THIS BLOCK ==============================
# Nodes and ranks per node (one worker per core; the master, rank 0, takes a slot too), whole
# nodes with all their memory (mem_limit x workers per node must fit), the time limit, and
# the output file (`tail -f` it to watch the progress). See cluster/README.md.
#SBATCH --job-name=bench_mpi
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=16
#SBATCH --exclusive
#SBATCH --mem=0
#SBATCH --time=04:00:00
#SBATCH --output=bench_mpi-%j.out
JOB=jobs/quick2d.cfg   # the job file, relative to the folder you submit from
OUT=                   # results prefix (OUT.db, OUT.log); empty: next to the job (JOB without .cfg)
BENCH_MPI=bench_mpi    # the program: a path, or a name on PATH
LAUNCHER=mpirun        # mpirun (Open MPI reads the allocation), or srun (srun --mpi=pmix)
LAUNCHER_ARGS=()       # extra options for the launcher, e.g. (--mca btl tcp,self)
STOP_GRACE=30          # seconds between SIGTERM and SIGKILL for the ranks (Open MPI's default: 1)
RESUBMIT=yes           # yes: requeue the job when the time limit stopped it before the end
# ============================ END OF THE EDIT BLOCK ===========================

set -u
say() { echo "bench_mpi.sbatch: $*"; }

[ -n "$OUT" ] || OUT=${JOB%.cfg}
DB=$OUT.db
# Open MPI sends the ranks SIGTERM, then SIGKILL this many seconds later, when it ends a job
# (a signal to mpirun, a rank that failed): the master needs the time to write its logs.
export OMPI_MCA_odls_base_sigkill_timeout=$STOP_GRACE

# The job's state as bench_mpi recorded it: running, stopped, complete; empty if unknown.
job_state() {
    [ -f "$DB" ] && command -v sqlite3 >/dev/null || return 0
    sqlite3 -readonly -batch -noheader -cmd ".timeout 10000" "$DB" \
        "SELECT value FROM bench_job WHERE key = 'state'" 2>/dev/null || true
}
stored_runs() {
    local count=
    [ -f "$DB" ] && command -v sqlite3 >/dev/null &&
        count=$(sqlite3 -readonly -batch -noheader -cmd ".timeout 10000" "$DB" \
            "SELECT COUNT(*) FROM runs" 2>/dev/null)
    echo "${count:-0}"
}

case "$LAUNCHER" in
    mpirun) launch=(mpirun --map-by core --bind-to core:overload-allowed) ;;
    srun) launch=(srun --mpi=pmix --cpu-bind=cores) ;;
    *) say "LAUNCHER must be mpirun or srun, not '$LAUNCHER'"; exit 2 ;;
esac
command -v "$BENCH_MPI" >/dev/null || { say "no program '$BENCH_MPI' (set BENCH_MPI)"; exit 2; }

say "job ${SLURM_JOB_ID:-?} (restart ${SLURM_RESTART_COUNT:-0}) on ${SLURM_JOB_NODELIST:-?}," \
    "${SLURM_NTASKS:-?} ranks: $JOB -> $DB"
before=$(stored_runs)

# A signal to this shell (Slurm's warning, scancel, a preemption) becomes SIGUSR1 to the
# launcher, which passes it to every rank: the master stops, the workers ignore it. SIGUSR1
# rather than the signal itself: a second SIGTERM makes mpirun quit without waiting for the
# ranks, and Slurm may already have sent one to every process of the job.
stop_signal=
launcher=
forward() {
    stop_signal=${stop_signal:-$1}
    say "SIG$1 received, asking bench_mpi to stop"
    [ -z "$launcher" ] || kill -USR1 "$launcher" 2>/dev/null || true
}
trap 'forward USR1' USR1
trap 'forward TERM' TERM
trap 'forward INT' INT

"${launch[@]}" "${LAUNCHER_ARGS[@]}" "$BENCH_MPI" --resume --out "$OUT" "$JOB" &
launcher=$!
[ -z "$stop_signal" ] || kill -USR1 "$launcher" 2>/dev/null || true
# `wait` returns early (status > 128) when a trapped signal arrives: wait again.
while :; do
    status=0
    wait "$launcher" || status=$?
    [ "$status" -gt 128 ] && kill -0 "$launcher" 2>/dev/null && continue
    break
done

state=$(job_state)
after=$(stored_runs)
say "$LAUNCHER exited with $status; job state: ${state:-unknown}; $after runs stored ($((after - before)) new)"
case "$state" in
    complete)
        exit 0 ;;
    stopped)
        if [ "$stop_signal" = USR1 ] && [ "$RESUBMIT" = yes ] && [ -n "${SLURM_JOB_ID:-}" ]; then
            if [ "$after" -gt "$before" ]; then
                say "requeueing job $SLURM_JOB_ID to go on"
                scontrol requeue "$SLURM_JOB_ID" && exit 0
                say "requeue failed: resubmit this script to go on"
            else
                say "no run was stored in this allocation: not requeued (is --time long enough?)"
            fi
        else
            say "stopped: submit this script again to go on"
        fi
        exit 3 ;;
esac
# No state (no database, no sqlite3) or still 'running' (the master was killed, or a rank
# died and Open MPI ended the job): a failure, whatever the launcher said.
[ "$status" -ne 0 ] || [ -z "$state" ] || status=1
exit "$status"
