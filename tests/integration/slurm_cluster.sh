#!/usr/bin/env bash
# A real Slurm on this machine (Debian's slurmctld, slurmd and munge, started by hand with a
# generated slurm.conf) runs the shipped cluster/slurm/bench_mpi.sbatch, copied with only its
# marked block changed:
#   1. jobs/quick2d.cfg, 1 node, 3 ranks: COMPLETED, every run once, the log is the database's;
#   2. tests/data/resume.cfg, stopped by the warning signal (scancel -s USR1 -b, what
#      --signal=B:USR1@N sends): the database is intact and marked stopped, the script requeues
#      the job, and the requeued job completes it exactly;
#   3. the same job cancelled by a plain scancel (SIGTERM to every process of the job): the
#      job is CANCELLED, not COMPLETED, the database intact and stopped; submitting the script
#      again completes it exactly;
#   4. 2 again with LAUNCHER=srun (srun --mpi=pmix) instead of mpirun.
# Needs root; installs the packages (cluster/install-slurm-for-tests.sh) and skips only if it
# cannot. Every daemon it starts it ends by pid; it removes its folder.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/slurm_lib.sh"

[ "$(id -u)" -eq 0 ] || skip "needs root: it starts munged, slurmctld and slurmd"
bash "$SOURCE_DIR/cluster/install-slurm-for-tests.sh" >"$SCRATCH/install.log" 2>&1 || {
    cat "$SCRATCH/install.log"
    skip "Slurm and munge could not be installed from Debian's archive"
}

mpi_cleanup_start
trap 'slurm_stop; mpi_cleanup_end; rm -rf "$SCRATCH"' EXIT
script=$SOURCE_DIR/cluster/slurm/bench_mpi.sbatch
bash -n "$script" || fail "$script is not valid bash"

slurm_setup "$SCRATCH/slurm"
slurm_node "$(hostname -s)" 127.0.0.1
started=$SECONDS
slurm_start
slurm_wait_idle 1
echo "Slurm up in $((SECONDS - started)) s: $(sinfo -h -N -o '%N %c CPUs %m MB %t')"

# The jobs run as root here; Open MPI refuses root unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$SCRATCH" || exit 1

# batch_script NAME JOB OUT [LAUNCHER]: the shipped script with its marked block replaced.
batch_script() {
    local name=$1 job=$2 out=$3 launcher=${4:-mpirun}
    cat >"$SCRATCH/$name.block" <<EOF
#SBATCH --job-name=$name
#SBATCH --nodes=1
#SBATCH --ntasks=3
#SBATCH --overcommit
#SBATCH --time=00:05:00
#SBATCH --output=$SCRATCH/$name-%j.out
JOB=$job
OUT=$out
BENCH_MPI=$BENCH_MPI
LAUNCHER=$launcher
LAUNCHER_ARGS=()
STOP_GRACE=2
RESUBMIT=yes
EOF
    slurm_script_with_block "$script" "$SCRATCH/$name.block" "$SCRATCH/$name.sbatch"
}

exactly() {  # exactly DB RUNS: every task once, the database intact and complete
    [ "$(sql "$1" "PRAGMA integrity_check")" = ok ] || fail "$1 fails integrity_check"
    [ "$(sql "$1" "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")" = "$2 $2" ] ||
        fail "$1 does not hold each of $2 runs once: $(sql "$1" "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")"
    [ "$(sql "$1" "SELECT value FROM bench_job WHERE key = 'state'")" = complete ] || fail "$1 is not marked complete"
}

# Runs stored so far; read-only, so that polling never creates the database before the job.
stored() {
    local count=
    [ -f "$1" ] && count=$(sqlite3 -readonly -batch -noheader "$1" "SELECT COUNT(*) FROM runs" 2>/dev/null)
    echo "${count:-0}"
}

# until_stored DB N NAME JOBID: until the running job has stored N runs.
until_stored() {
    local state until=$((SECONDS + 150))
    while [ $SECONDS -lt $until ]; do
        [ "$(stored "$1")" -ge "$2" ] && return 0
        state=$(slurm_job_field "$4" JobState)
        [ "$state" = RUNNING ] || [ "$state" = PENDING ] ||
            { job_output "$3" "$4"; fail "job $4 is $state before storing $2 runs"; }
        sleep 0.1
    done
    job_output "$3" "$4"
    fail "job $4 stored no $2 runs within 150 s"
}

# until_gone JOBID: until no process of the job is left.
until_gone() {
    local i pid left
    for i in $(seq 120); do
        left=
        for pid in $(slurm_processes); do
            tr '\0' '\n' 2>/dev/null <"/proc/$pid/environ" | grep -qxF "SLURM_JOB_ID=$1" && left+=" $pid"
        done
        [ -z "$left" ] && return 0
        sleep 0.25
    done
    fail "processes of job $1 are still there:$left"
}

job_output() { cat "$SCRATCH/$1-$2.out"; }

# The waits below are only bounds for a failure: a sandbox helper that stalls (this VM does
# that now and then) holds its run for time_limit + grace + 30 s, twice when the new helper
# stalls too, and a job must be given that time.

# 1. A small job, start to end.
batch_script quick2d "$SOURCE_DIR/jobs/quick2d.cfg" "$SCRATCH/results/quick2d"
started=$SECONDS
id=$(sbatch --parsable quick2d.sbatch)
state=$(slurm_wait_job "$id" 240) || { job_output quick2d "$id"; fail "job $id did not end: $state"; }
[ "$state" = COMPLETED ] && [ "$(slurm_job_field "$id" ExitCode)" = 0:0 ] ||
    { job_output quick2d "$id"; fail "job $id ended $state $(slurm_job_field "$id" ExitCode)"; }
db=$SCRATCH/results/quick2d.db
exactly "$db" 30
[ "$(sql "$db" "SELECT hostname || ' ' || scheduler_job_id FROM bench_nodes")" = "$(hostname) $id" ] ||
    fail "bench_nodes does not name this host and job $id: $(sql "$db" "SELECT hostname, scheduler_job_id FROM bench_nodes")"
[ "$(sql "$db" "SELECT COUNT(*) FROM bench_workers")" = 2 ] || fail "3 ranks should make 2 workers"
"${OMPL_ROUNDTRIP_CHECK:?}" "$db" "$SCRATCH/results/quick2d.log" >/dev/null || fail "the log is not the database's"
job_output quick2d "$id" | grep -q "^30/30 runs (100.0%)" || { job_output quick2d "$id"; fail "no final progress line"; }
echo "quick2d.cfg: job $id COMPLETED in $((SECONDS - started)) s, 30 runs once each, log = database"

# warned_job NAME LAUNCHER: the warning signal stops the job, the script requeues it, the
# requeued job completes it.
warned_job() {
    local name=$1 launcher=$2 db=$SCRATCH/results/$1.db id state output text kept started=$SECONDS
    batch_script "$name" "$SOURCE_DIR/tests/data/resume.cfg" "$SCRATCH/results/$name" "$launcher"
    id=$(sbatch --parsable "$name.sbatch")
    until_stored "$db" 10 "$name" "$id"
    scancel --signal=USR1 --batch "$id"
    state=$(slurm_wait_job "$id" 180 requeued) || { job_output "$name" "$id"; fail "job $id was not requeued: $state"; }
    [ "$state" = PENDING ] || { job_output "$name" "$id"; fail "job $id is $state, not requeued"; }
    output=$(job_output "$name" "$id")
    for text in "SIGUSR1 received" "job state: stopped" "requeueing job $id"; do
        grep -qF "$text" <<<"$output" || { echo "$output"; fail "job output lacks: $text"; }
    done
    [ "$(sql "$db" "PRAGMA integrity_check")" = ok ] || fail "integrity_check after the warning signal"
    [ "$(sql "$db" "SELECT value FROM bench_job WHERE key = 'state'")" = stopped ] || fail "not marked stopped"
    kept=$(stored "$db")
    [ "$kept" -gt 0 ] && [ "$kept" -lt 120 ] || fail "$kept runs stored when stopped"
    [ "$(sql "$db" "SELECT COUNT(DISTINCT task_id) FROM runs")" = "$kept" ] || fail "a task stored twice"
    "${OMPL_ROUNDTRIP_CHECK:?}" "$db" "$SCRATCH/results/$name.log" >/dev/null || fail "the log at the stop is not the database's"
    # Slurm makes a requeued batch job wait two minutes (its begin time); the test does not.
    scontrol update JobId="$id" StartTime=now
    state=$(slurm_wait_job "$id" 240) || { job_output "$name" "$id" >&2; slurm_explain "$id"; fail "requeued job $id did not end: $state"; }
    [ "$state" = COMPLETED ] || { job_output "$name" "$id"; fail "requeued job $id ended $state"; }
    exactly "$db" 120
    job_output "$name" "$id" | grep -qF "(restart 1)" || fail "the second part did not run as restart 1"
    job_output "$name" "$id" | grep -qF "resuming: $kept of 120 runs are stored already" ||
        { job_output "$name" "$id"; fail "the requeued job did not resume from $kept runs"; }
    echo "warning signal ($launcher): job $id stopped with $kept of 120 runs, requeued itself, completed exactly ($((SECONDS - started)) s)"
}

# 2. The warning signal: stopped, requeued by the script, completed by the requeued job.
warned_job warned mpirun

# 3. A plain scancel: SIGTERM to every process of the job, SIGKILL 10 s (KillWait) later.
db=$SCRATCH/results/cancelled.db
batch_script cancel "$SOURCE_DIR/tests/data/resume.cfg" "$SCRATCH/results/cancelled"
started=$SECONDS
id=$(sbatch --parsable cancel.sbatch)
until_stored "$db" 10 cancel "$id"
scancel "$id"
state=$(slurm_wait_job "$id" 120) || { job_output cancel "$id" >&2; slurm_explain "$id"; fail "cancelled job $id did not end: $state"; }
[ "$state" = CANCELLED ] || { job_output cancel "$id"; fail "cancelled job $id shows $state"; }
until_gone "$id"
[ "$(sql "$db" "PRAGMA integrity_check")" = ok ] || fail "integrity_check after scancel"
"${OMPL_ROUNDTRIP_CHECK:?}" "$db" "$SCRATCH/results/cancelled.log" >/dev/null || fail "no log of what was done at the cancel"
[ "$(sql "$db" "SELECT value FROM bench_job WHERE key = 'state'")" = stopped ] ||
    { job_output cancel "$id"; fail "not marked stopped after scancel"; }
kept=$(stored "$db")
[ "$kept" -gt 0 ] && [ "$kept" -lt 120 ] || fail "$kept runs stored when cancelled"
[ "$(sql "$db" "SELECT COUNT(DISTINCT task_id) FROM runs")" = "$kept" ] || fail "a task stored twice"
# The cancel's SIGTERM reached every process of the job, runs included: none may be stored as
# killed by a signal (the column exists only once some run has one).
if [ "$(sql "$db" "SELECT COUNT(*) FROM pragma_table_info('runs') WHERE name = 'termination_signal'")" = 1 ]; then
    killed=$(sql "$db" "SELECT COUNT(*) FROM runs WHERE termination_signal IS NOT NULL")
    [ "$killed" = 0 ] || fail "$killed runs stored as killed by a signal: $(sql "$db" "SELECT task_id, termination_signal FROM runs WHERE termination_signal IS NOT NULL")"
fi
job_output cancel "$id" | grep -qF "job state: stopped" || { job_output cancel "$id"; fail "the script did not report the stop"; }
cancelled=$id
# Resubmitted once the node is back to idle, as a user would (it may still be completing).
slurm_wait_idle 1
id=$(sbatch --parsable cancel.sbatch)
state=$(slurm_wait_job "$id" 240) || { job_output cancel "$id" >&2; slurm_explain "$id"; fail "resubmitted job $id did not end: $state"; }
[ "$state" = COMPLETED ] || { job_output cancel "$id"; fail "resubmitted job $id ended $state"; }
exactly "$db" 120
"${OMPL_ROUNDTRIP_CHECK:?}" "$db" "$SCRATCH/results/cancelled.log" >/dev/null || fail "the log is not the database's"
echo "scancel: job $cancelled CANCELLED with $kept of 120 runs, database intact; job $id completed it exactly ($((SECONDS - started)) s)"

# 4. The same with srun instead of mpirun (srun --mpi=pmix: Slurm starts the ranks).
warned_job warned_srun srun
[ "$(sql "$SCRATCH/results/warned_srun.db" "SELECT group_concat(rank) FROM (SELECT DISTINCT rank FROM bench_workers ORDER BY rank)")" = 1,2 ] || fail "srun: 3 ranks should make workers 1 and 2"
