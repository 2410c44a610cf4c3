#!/usr/bin/env bash
# Three hosts on one machine: network namespaces h1, h2, h3 (addresses 10.77.0.1-3 on a
# bridge in a fourth namespace: they exist nowhere else), each process in them in a UTS
# namespace named after its host.
#   1. mpirun, started in h1 with a hostfile and an rsh agent that enters the namespaces
#      (tests/integration/netns/rsh_agent.sh), runs 4 ranks over the three hosts with Open
#      MPI's TCP transport on the bridge only. The database must show the three nodes, the
#      ranks on the hosts Open MPI put them on, and each run on its worker's node.
#   2. The three hosts as a Slurm cluster: slurmctld in h1, a slurmd in each host, Slurm's
#      commands run in h1; cluster/slurm/bench_mpi.sbatch (only its block changed) on 3 nodes,
#      mpirun starting its daemons through Slurm. The same checks, and the job id per node.
# Needs root and network namespaces; skips (77) where they cannot be made, or (after part 1)
# where Debian's Slurm packages cannot be installed (cluster/install-slurm-for-tests.sh).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/slurm_lib.sh"

[ "$(id -u)" -eq 0 ] || skip "needs root to create network namespaces"
command -v ip >/dev/null && command -v unshare >/dev/null || skip "needs ip (iproute2) and unshare (util-linux)"
unshare --uts true 2>/dev/null || skip "cannot create UTS namespaces (unshare --uts)"

prefix=bmh$$
namespaces=()
remove_namespaces() {
    local ns pids i
    for ns in "${namespaces[@]}"; do
        # Whatever still runs in a host (nothing should) is ended by pid.
        for i in $(seq 20); do
            pids=$(ip netns pids "$ns" 2>/dev/null || true)
            [ -n "$pids" ] || break
            kill -KILL $pids 2>/dev/null || true
            sleep 0.1
        done
        ip netns del "$ns" 2>/dev/null || true
    done
}
mpi_cleanup_start
trap 'slurm_stop; remove_namespaces; mpi_cleanup_end; rm -rf "$SCRATCH"' EXIT

bridge=${prefix}br
ip netns add "$bridge" 2>"$SCRATCH/err" || skip "cannot create network namespaces: $(cat "$SCRATCH/err")"
namespaces+=("$bridge")
ip -n "$bridge" link add br0 type bridge
ip -n "$bridge" link set br0 up
for i in 1 2 3; do
    ns=${prefix}h$i
    ip netns add "$ns"
    namespaces+=("$ns")
    ip -n "$ns" link add eth0 type veth peer name h$i netns "$bridge"
    ip -n "$bridge" link set h$i master br0 up
    ip -n "$ns" addr add 10.77.0.$i/24 dev eth0
    ip -n "$ns" link set eth0 up
    ip -n "$ns" link set lo up
done

# on_host HOST COMMAND...: runs COMMAND on HOST (its namespace, its hostname).
on_host() {
    local host=$1
    shift
    nsenter --net="/run/netns/$prefix$host" unshare --uts sh -c 'hostname "$0" && exec "$@"' "$host" "$@"
}
[ "$(on_host h2 hostname)" = h2 ] || fail "host h2 does not call itself h2"
# The hosts see each other only through the bridge.
on_host h1 bash -c 'exec 3<>/dev/tcp/10.77.0.3/1' 2>/dev/null && fail "something listens on 10.77.0.3:1?"

# 1. mpirun with a hostfile and the rsh agent.
printf 'h1 slots=2\nh2 slots=1\nh3 slots=1\n' >"$SCRATCH/hostfile"
export NETNS_PREFIX=$prefix
mpi_hosts() {
    on_host h1 mpirun -n 4 "${MPIRUN_FLAGS[@]}" --hostfile "$SCRATCH/hostfile" \
        --mca plm_rsh_agent "$SOURCE_DIR/tests/integration/netns/rsh_agent.sh" \
        --mca plm_rsh_no_tree_spawn 1 \
        --mca btl tcp,self --mca btl_tcp_if_include 10.77.0.0/24 \
        --mca oob_tcp_if_include 10.77.0.0/24 "$@"
}

# Where Open MPI puts each rank (the same hostfile and options map them the same way).
mpi_hosts sh -c 'echo "$OMPI_COMM_WORLD_RANK $(hostname)"' >"$SCRATCH/placement" 2>&1 ||
    { cat "$SCRATCH/placement"; fail "mpirun across the three hosts failed"; }
placement=$(sort -n "$SCRATCH/placement")
[ "$(cut -d' ' -f2 <<<"$placement" | sort -u | tr '\n' ' ')" = "h1 h2 h3 " ] ||
    fail "the ranks are not on h1, h2, h3: $placement"

out=$SCRATCH/multi
started=$SECONDS
expect_exit 0 mpi_hosts "$BENCH_MPI" --out "$out" "$SOURCE_DIR/jobs/quick2d.cfg"
db=$out.db
[ "$(sql "$db" "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")" = "30 30" ] || fail "not 30 runs once each"
[ "$(sql "$db" "SELECT group_concat(hostname, ' ') FROM (SELECT hostname FROM bench_nodes ORDER BY hostname)")" = "h1 h2 h3" ] ||
    fail "bench_nodes is not h1 h2 h3: $(sql "$db" "SELECT hostname FROM bench_nodes")"
# The workers on the hosts Open MPI put them on (rank 0, the master, is no worker).
workers=$(sql "$db" "SELECT w.rank || ' ' || n.hostname FROM bench_workers w JOIN bench_nodes n ON n.id = w.nodeid ORDER BY w.rank")
[ "$workers" = "$(sed 1d <<<"$placement")" ] || fail "bench_workers says $workers, Open MPI placed $placement"
# Each run on the node of the worker that ran it, and every host ran some.
[ "$(sql "$db" "SELECT COUNT(*) FROM runs r LEFT JOIN bench_workers w ON w.rank = r.worker_rank WHERE w.nodeid IS NULL OR w.nodeid != r.node_id")" = 0 ] ||
    fail "runs attributed to another node than their worker's"
[ "$(sql "$db" "SELECT COUNT(DISTINCT node_id) FROM runs")" = 3 ] || fail "not every host ran runs: $(sql "$db" "SELECT node_id, COUNT(*) FROM runs GROUP BY node_id")"
grep -qx "Running on h1,h2,h3" "$out.log" || fail "the log does not say it ran on h1,h2,h3"
"${OMPL_ROUNDTRIP_CHECK:?}" "$db" "$out.log" >/dev/null || fail "the log is not the database's"
echo "mpirun, 4 ranks on h1, h2, h3 (network namespaces): 30 runs in $((SECONDS - started)) s, $(sql "$db" "SELECT group_concat(hostname || ':' || runs, ' ') FROM (SELECT n.hostname, COUNT(*) AS runs FROM runs r JOIN bench_nodes n ON n.id = r.node_id GROUP BY n.hostname ORDER BY n.hostname)")"

# 2. The same hosts as a three-node Slurm cluster.
bash "$SOURCE_DIR/cluster/install-slurm-for-tests.sh" >"$SCRATCH/install.log" 2>&1 || {
    cat "$SCRATCH/install.log"
    skip "part 1 passed; part 2 needs Slurm and munge, which could not be installed from Debian's archive"
}
slurm_on() {
    local node=${1:-h1}
    shift
    exec nsenter --net="/run/netns/$prefix$node" unshare --uts sh -c 'hostname "$0" && exec "$@"' "$node" "$@"
}
slurm_cmd() { on_host h1 "$@"; }
SLURM_CONTROLLER_NAME=h1 SLURM_CONTROLLER_ADDR=10.77.0.1 slurm_setup "$SCRATCH/slurm"
for i in 1 2 3; do slurm_node h$i 10.77.0.$i; done
started=$SECONDS
slurm_start
slurm_wait_idle 3
echo "Slurm on h1, h2, h3 up in $((SECONDS - started)) s"
cat >"$SCRATCH/block" <<EOF
#SBATCH --job-name=multi_host
#SBATCH --nodes=3
#SBATCH --ntasks=4
#SBATCH --overcommit
#SBATCH --time=00:05:00
#SBATCH --output=$SCRATCH/slurm-%j.out
JOB=$SOURCE_DIR/jobs/quick2d.cfg
OUT=$SCRATCH/slurm_multi
BENCH_MPI=$BENCH_MPI
LAUNCHER=mpirun
LAUNCHER_ARGS=(--mca btl tcp,self --mca btl_tcp_if_include 10.77.0.0/24 --mca oob_tcp_if_include 10.77.0.0/24)
STOP_GRACE=2
RESUBMIT=yes
EOF
slurm_script_with_block "$SOURCE_DIR/cluster/slurm/bench_mpi.sbatch" "$SCRATCH/block" "$SCRATCH/multi.sbatch"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
started=$SECONDS
id=$(cd "$SCRATCH" && slurm_cmd sbatch --parsable "$SCRATCH/multi.sbatch")
state=$(slurm_wait_job "$id" 120) || { cat "$SCRATCH/slurm-$id.out"; fail "job $id did not end: $state"; }
[ "$state" = COMPLETED ] || { cat "$SCRATCH/slurm-$id.out"; fail "job $id ended $state"; }
db=$SCRATCH/slurm_multi.db
[ "$(sql "$db" "SELECT COUNT(DISTINCT task_id) || ' ' || COUNT(*) FROM runs")" = "30 30" ] || fail "Slurm: not 30 runs once each"
[ "$(sql "$db" "SELECT group_concat(hostname || ':' || scheduler_job_id, ' ') FROM (SELECT * FROM bench_nodes ORDER BY hostname)")" = "h1:$id h2:$id h3:$id" ] ||
    fail "Slurm: bench_nodes is not h1 h2 h3 of job $id: $(sql "$db" "SELECT hostname, scheduler_job_id FROM bench_nodes")"
[ "$(sql "$db" "SELECT COUNT(*) FROM runs r LEFT JOIN bench_workers w ON w.rank = r.worker_rank WHERE w.nodeid IS NULL OR w.nodeid != r.node_id")" = 0 ] ||
    fail "Slurm: runs attributed to another node than their worker's"
[ "$(sql "$db" "SELECT COUNT(DISTINCT node_id) FROM runs")" = 3 ] || fail "Slurm: not every host ran runs"
"${OMPL_ROUNDTRIP_CHECK:?}" "$db" "$SCRATCH/slurm_multi.log" >/dev/null || fail "Slurm: the log is not the database's"
# mpirun started its daemons on h2 and h3 as a Slurm step (srun), not by other means.
for host in h2 h3; do
    grep -q "launch task StepId=$id.0 " "$SCRATCH/slurm/log/slurmd.$host.log" ||
        fail "Slurm: slurmd on $host launched no step $id.0"
done
echo "Slurm job $id on h1, h2, h3: COMPLETED in $((SECONDS - started)) s, $(sql "$db" "SELECT group_concat(hostname || ':' || runs, ' ') FROM (SELECT n.hostname, COUNT(*) AS runs FROM runs r JOIN bench_nodes n ON n.id = r.node_id GROUP BY n.hostname ORDER BY n.hostname)")"
