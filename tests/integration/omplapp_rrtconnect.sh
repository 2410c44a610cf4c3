#!/usr/bin/env bash
# Every geometric OMPL.app cfg parses, checks, and is solved by rrtconnect within its time
# limit. The cfg is rewritten (in the scratch folder) to one rrtconnect run with a fixed
# seed, meshes by absolute path. The control cfgs get one kpiece run of 5 s, which must end with a solution,
# exact or approximate (in their own 20 s limits they are rarely solved exactly).
# bugtrap (3D) is the exception: rrtconnect has not solved it within its 300 s limit here
# (nor have rrt, sbl, kpiece, bkpiece or lbkpiece in 60 s), so it is only parsed and checked.
source "$(dirname "$0")/lib.sh"
unsolved_by_rrtconnect=" bugtrap "
# A fixed seed: rrtconnect stops at its first solution, so a run is the same every time (with
# a random seed Twistycool took 5 s once and more than its 20 s limit another time).
seed=${OMPLAPP_SEED:-3}
dir=$(omplapp_dir)
for cfg in "$dir"/2D/*.cfg "$dir"/3D/*.cfg; do
    name=$(basename "$cfg" .cfg)
    planner=rrtconnect
    if grep -q '^control' "$cfg"; then planner=kpiece; fi
    expect_exit 0 "$BENCH_MPI" check "$cfg"
    if [[ "$unsolved_by_rrtconnect" == *" $name "* ]]; then
        echo "$name: parses and checks; known too hard for rrtconnect in its limit, not run"
        continue
    fi
    one="$SCRATCH/$name.cfg"
    awk -v folder="$(dirname "$cfg")" -v planner="$planner" -v seed="$seed" '
        /^\[planner\]/ { print; print planner " ="; skip = 1; next }
        /^\[/ { skip = 0 }
        skip { next }
        /^(robot|world) *=/ { split($0, kv, "="); gsub(/ /, "", kv[2]); print kv[1] "= " folder "/" kv[2]; next }
        /^run_count/ { print "run_count = 1"; print "seed = " seed; next }
        /^time_limit/ && planner == "kpiece" { print "time_limit = 5"; next }
        /^save_paths/ { next }
        { print }' "$cfg" >"$one"
    expect_exit 0 "$BENCH_MPI" --out "$SCRATCH/$name" "$one"
    if [ "$planner" = kpiece ]; then
        found=$(sql "$SCRATCH/$name.db" "SELECT solved || ' ' || approximate_solution || ' ' || solution_difference FROM runs")
        read -r exact approximate difference <<<"$found"
        [ "$exact" = 1 ] || [ "$approximate" = 1 ] || fail "$name: kpiece found no solution at all"
        echo "$name: control_KPIECE1 in 5 s: exact $exact, approximate $approximate, ${difference:-0} from the goal"
        continue
    fi
    solved=$(sql "$SCRATCH/$name.db" "SELECT solved || ' ' || time FROM runs")
    read -r ok seconds <<<"$solved"
    [ "$ok" = 1 ] || fail "$name: rrtconnect did not solve it ($seconds s)"
    echo "$name: solved by rrtconnect in $seconds s"
done
