#!/usr/bin/env bash
# The optimizing-planner job records convergence: progress rows for every run of every
# planner, sampled at the job's progress_interval, and best cost never gets worse.
source "$(dirname "$0")/lib.sh"
out="$SCRATCH/opt"
expect_exit 0 "$BENCH_MPI" --out "$out" "$SOURCE_DIR/jobs/optimizing2d.cfg"
runs_without=$(sql "$out.db" "SELECT COUNT(*) FROM runs WHERE id NOT IN (SELECT runid FROM progress)")
[ "$runs_without" -eq 0 ] || fail "$runs_without runs have no progress rows"
# 1.5 s runs sampled every 0.1 s: about 14 samples each.
per_run=$(sql "$out.db" "SELECT MIN(n) || ' ' || MAX(n) FROM (SELECT COUNT(*) AS n FROM progress GROUP BY runid)")
read -r min max <<<"$per_run"
[ "$min" -ge 12 ] && [ "$max" -le 16 ] || fail "samples per run between $min and $max, expected about 14"
worse=$(sql "$out.db" "SELECT COUNT(*) FROM progress a JOIN progress b ON a.runid = b.runid AND b.time > a.time WHERE b.best_cost > a.best_cost + 1e-9")
[ "$worse" -eq 0 ] || fail "best cost got worse $worse times"
echo "progress: $min..$max samples per run"
