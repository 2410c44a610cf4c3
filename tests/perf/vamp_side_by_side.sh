#!/usr/bin/env bash
# OMPL 2's demo_VAMPMotionBenchmaker against bench_mpi with VAMP's checker and with FCL's, on
# the same sample of MotionBenchMaker's Panda problems (the first PER of each of the four
# scenarios), RRTConnect, one run per problem, the same time limit. Prints for each: solved
# runs, median and mean planning time (the demo's as OMPL's SimpleSetup logs it, bench_mpi's
# `time`), and the whole job's wall time with 1 and 2 workers (the demo: 1 process, and 2
# processes on halves of the sample at once); bench_mpi's paths' `correct solution` (FCL on
# the meshes); bench_mpi's cost per run (wall time less planning time, per run). Then KPIECE1
# (--timeout 1.0) on the first bookshelf_small problem: the demo, under a SPIN-second timeout;
# bench_mpi, with problems 1 and 2, which must give problem 1 a row and go on to problem 2; and,
# given FAULT (the fault_injection plugin, libbench_mpi_fault_planners.so), its `spin` planner,
# which spins ignoring its termination condition, on the same two problems. bench_mpi's VAMP
# rows are also run --in-process (no sandbox), which shows what the sandbox adds to a run.
#   bash tests/perf/vamp_side_by_side.sh BENCH_MPI DEMO PANDA [PER, 10] [LIMIT, 1.0] [SPIN, 20] [FAULT]
# BENCH_MPI built with VAMP (docs/robots.md#vamp), DEMO from the same OMPL (cluster/build-ompl.sh
# --with-vamp), PANDA the folder of panda.urdf, panda.srdf and problems/<scenario>_panda/.
set -euo pipefail
bench_mpi=$(realpath "${1:?usage: vamp_side_by_side.sh BENCH_MPI DEMO PANDA [PER] [LIMIT] [SPIN]}")
demo=$(realpath "${2:?DEMO}")
panda=$(realpath "${3:?PANDA}")
per=${4:-10}
limit=${5:-1.0}
spin=${6:-20}
fault=${7:+$(realpath "$7")}
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
scenarios=(box table_pick table_under_pick bookshelf_small)
joints=$(seq -s, -f 'panda_joint%g' 1 7)
now() { date +%s.%N; }

numbers=$(seq -s, 1 "$per")
first_half=$(seq -s, 1 $((per / 2)))
second_half=$(seq -s, $((per / 2 + 1)) "$per")
folders() { for s in "${scenarios[@]}"; do echo "$panda/problems/${s}_panda:$1"; done; }
/usr/bin/python3 "$here/vamp_problems_json.py" "$scratch/all.json" "$joints" $(folders "$numbers")
/usr/bin/python3 "$here/vamp_problems_json.py" "$scratch/a.json" "$joints" $(folders "$first_half")
/usr/bin/python3 "$here/vamp_problems_json.py" "$scratch/b.json" "$joints" $(folders "$second_half")

# The demo's planning times, from OMPL's log lines, one per instance.
demo_times() {
    sed -n -e 's/.*Solution found in \([0-9.e-]*\) seconds.*/solved \1/p' \
        -e 's/.*No solution found after \([0-9.e-]*\) seconds.*/failed \1/p' "$@"
}
run_demo() {  # JSON OUT: runs the demo in its own folder (it writes nothing without --benchmark)
    mkdir -p "$2.d"
    (cd "$2.d" && "$demo" --problem-file "$1" --robot panda --planner RRTConnect \
        --timeout "$limit" >"$2" 2>&1)
}
start=$(now)
run_demo "$scratch/all.json" "$scratch/demo1.out"
demo_wall1=$(echo "$(now) - $start" | bc)
start=$(now)
run_demo "$scratch/a.json" "$scratch/demo2a.out" &
run_demo "$scratch/b.json" "$scratch/demo2b.out"
wait
demo_wall2=$(echo "$(now) - $start" | bc)
demo_times "$scratch/demo1.out" >"$scratch/demo1.times"

# bench_mpi's job: one experiment per scenario, its first PER problems.
job() {  # CHECKER PLANNER LIMIT SCENARIO:NUMBERS...
    local checker=$1 planner=$2 time_limit=$3
    shift 3
    printf '[problem]\nurdf = %s/panda.urdf\nsrdf = %s/panda.srdf\n' "$panda" "$panda"
    printf '[benchmark]\ntime_limit = %s\nmem_limit = 2000\nrun_count = 1\nseed = 2026\n' "$time_limit"
    printf 'simplify = 0\n[planner]\n%s =\n' "$planner"
    for set in "$@"; do
        printf '[experiment]\n[problem]\nproblems = %s/problems/%s_panda\n' "$panda" "${set%%:*}"
        printf 'problems.numbers = %s\ncollision_checker = %s\n' "${set#*:}" "$checker"
    done
}
run_job() {  # CFG RANKS OUT [FLAGS...]: the wall time
    local start cfg=$1 ranks=$2 out=$3
    shift 3
    start=$(now)
    "${mpi[@]}" -n "$ranks" "$bench_mpi" "$@" --out "$out" "$cfg" >"$out.out" 2>&1 || {
        cat "$out.out" >&2
        exit 1
    }
    echo "$(now) - $start" | bc
}
sample=()
for s in "${scenarios[@]}"; do sample+=("$s:1..$per"); done
declare -A wall
for checker in vamp fcl; do
    job "$checker" rrtconnect "$limit" "${sample[@]}" >"$scratch/$checker.cfg"
    for workers in 1 2; do
        wall[$checker$workers]=$(run_job "$scratch/$checker.cfg" $((workers + 1)) "$scratch/$checker$workers")
    done
done
for workers in 1 2; do
    wall[inproc$workers]=$(run_job "$scratch/vamp.cfg" $((workers + 1)) "$scratch/inproc$workers" --in-process)
done

# The table: the demo's numbers from its times, bench_mpi's from its database (1 worker).
/usr/bin/python3 - "$scratch" "$per" "$limit" "$demo_wall1" "$demo_wall2" \
    "${wall[vamp1]}" "${wall[vamp2]}" "${wall[inproc1]}" "${wall[inproc2]}" \
    "${wall[fcl1]}" "${wall[fcl2]}" <<'PY'
import sqlite3, statistics, sys
scratch, per, limit = sys.argv[1], int(sys.argv[2]), sys.argv[3]
demo_w1, demo_w2, vamp_w1, vamp_w2, inproc_w1, inproc_w2, fcl_w1, fcl_w2 = map(float, sys.argv[4:12])
def ms(x): return f"{x * 1000:.3f}"
rows = []
demo = [l.split() for l in open(f"{scratch}/demo1.times")]
times = [float(t) for _, t in demo]
solved = [float(t) for k, t in demo if k == "solved"]
rows.append(("demo_VAMPMotionBenchmaker", len(demo), len(solved), "-",
             ms(statistics.median(solved)) if solved else "-",
             ms(statistics.mean(solved)) if solved else "-", demo_w1, demo_w2, "-"))
for name, db, w1, w2 in (("bench_mpi, collision_checker = vamp", "vamp1", vamp_w1, vamp_w2),
                         ("bench_mpi --in-process, vamp", "inproc1", inproc_w1, inproc_w2),
                         ("bench_mpi, collision_checker = fcl", "fcl1", fcl_w1, fcl_w2)):
    con = sqlite3.connect(f"{scratch}/{db}.db")
    runs = con.execute('SELECT solved, time, correct_solution FROM runs').fetchall()
    ok = [t for s, t, _ in runs if s]
    correct = sum(1 for s, _, c in runs if s and c)
    per_run = (w1 - sum(t for _, t, _ in runs)) / len(runs)
    rows.append((name, len(runs), len(ok), correct,
                 ms(statistics.median(ok)) if ok else "-", ms(statistics.mean(ok)) if ok else "-",
                 w1, w2, ms(per_run)))
print(f"RRTConnect, the first {per} problems of each of 4 Panda scenarios, time limit {limit} s, "
      "1 run each (bench_mpi: seed 2026, simplify = 0)")
print("| program | runs | solved | correct (FCL) | median ms | mean ms | wall s, 1 worker | "
      "wall s, 2 workers | bench_mpi's cost per run, ms |")
print("|---|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} | {r[5]} | {r[6]:.2f} | {r[7]:.2f} | {r[8]} |")
PY

# KPIECE1 on the first bookshelf_small problem.
/usr/bin/python3 "$here/vamp_problems_json.py" "$scratch/kpiece.json" "$joints" \
    "$panda/problems/bookshelf_small_panda:1"
mkdir -p "$scratch/kpiece.d"
start=$(now)
status=0
(cd "$scratch/kpiece.d" && timeout "$spin" "$demo" --problem-file "$scratch/kpiece.json" \
    --robot panda --planner KPIECE1 --timeout 1.0 >"$scratch/kpiece.out" 2>&1) || status=$?
kpiece_wall=$(echo "$(now) - $start" | bc)
echo
if [ "$status" -eq 124 ]; then
    echo "demo_VAMPMotionBenchmaker --planner KPIECE1 --timeout 1.0, bookshelf_small 1: still running after ${spin} s, killed (timeout's exit 124); its last line: $(tail -n1 "$scratch/kpiece.out")"
else
    echo "demo_VAMPMotionBenchmaker --planner KPIECE1 --timeout 1.0, bookshelf_small 1: exit $status after $kpiece_wall s: $(demo_times "$scratch/kpiece.out" | tr '\n' ' ')"
fi
job vamp kpiece 1.0 "bookshelf_small:1..2" >"$scratch/kpiece.cfg"
kpiece_job=$(run_job "$scratch/kpiece.cfg" 2 "$scratch/kpiece")
echo "bench_mpi, kpiece, time_limit 1.0, grace 1 (the default), vamp, bookshelf_small 1 and 2, 1 worker: job $kpiece_job s"
rows() {
    sqlite3 -batch "$1" "SELECT e.name, 'termination ' || (SELECT description FROM enums WHERE name = 'termination' AND value = r.termination), 'time ' || printf('%.3f', r.time), 'solved ' || r.solved FROM runs r JOIN experiments e ON r.experimentid = e.id ORDER BY e.id" |
        sed 's/^/  /'
}
rows "$scratch/kpiece.db"
if [ -n "$fault" ]; then
    job vamp spin 1.0 "bookshelf_small:1..2" >"$scratch/spin.cfg"
    spin_job=$(run_job "$scratch/spin.cfg" 2 "$scratch/spin" --plugin "$fault")
    echo "bench_mpi --plugin FAULT, spin (ignores its termination condition), time_limit 1.0, grace 1, vamp, bookshelf_small 1 and 2, 1 worker: job $spin_job s"
    rows "$scratch/spin.db"
fi
