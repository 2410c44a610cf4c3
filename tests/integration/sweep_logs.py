"""Writes OMPL benchmark logs of a study with a problem sweep and a planner sweep, as a job with
sweeps names them, for `bench_mpi import`.

    sweep_logs.py FOLDER

One log per experiment: narrow_world=passage-W.obj_goal.theta=G for passage widths W 1.5, 2, 3
and goal angles G 0, 1.5708, with the experiment properties world STRING, passage REAL,
goal_theta REAL (the angle pooled at each width); planners "geometric_RRT range=R" for R 2, 4,
8, "geometric_RRT goal_bias=0.05 range=4" and geometric_RRTConnect, 10 runs each with random
times and successes (a fixed seed).
"""
import os
import random
import sys

STATUS = ("status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
          "Approximate solution|Exact solution|Crash|Unknown status")
PROPERTIES = ["solution length REAL", "solved BOOLEAN", "status ENUM", "time REAL"]
PLANNERS = {"geometric_RRT range=2": 2.0, "geometric_RRT range=4": 4.0,
            "geometric_RRT range=8": 8.0, "geometric_RRT goal_bias=0.05 range=4": 4.0,
            "geometric_RRTConnect": 1.0}
RUNS = 10


def log_text(rng, width, theta):
    lines = ["OMPL version 1.5.2", f"Experiment narrow_world=passage-{width:g}.obj_goal.theta={theta:g}",
             "3 experiment properties", f"goal_theta REAL = {theta:g}", f"passage REAL = {width:g}",
             f"world STRING = passage-{width:g}.obj", "Running on node1",
             "Starting at 2026-12-17 10:00:00", "<<<|", "a narrow passage", "|>>>", "<<<|",
             "Model name: Test CPU", "|>>>", "42 is the random seed", "5 seconds per run",
             "1000 MB per run", f"{RUNS} runs per planner",
             "10 seconds spent to collect the data", "1 enum type", STATUS,
             f"{len(PLANNERS)} planners"]
    for name, range_ in PLANNERS.items():
        lines += [name, "1 common properties", f"range = {range_:g}",
                  f"{len(PROPERTIES)} properties for each run", *PROPERTIES, f"{RUNS} runs"]
        for _ in range(RUNS):
            time = rng.lognormvariate(0, 0.5) * range_ / width
            solved = rng.random() < min(0.95, width / 3)
            length = rng.uniform(5, 10) if solved else None
            values = ["" if length is None else f"{length:g}", "1" if solved else "0",
                      "6" if solved else "5", f"{min(time, 5.0):g}"]
            lines.append("".join(v + "; " for v in values))
        lines.append(".")
    return "\n".join(lines) + "\n"


def main():
    folder = sys.argv[1]
    os.makedirs(folder, exist_ok=True)
    rng = random.Random(14)
    for width in (1.5, 2.0, 3.0):
        for theta in (0.0, 1.5708):
            with open(os.path.join(folder, f"narrow_{width:g}_{theta:g}.log"), "w") as log:
                log.write(log_text(rng, width, theta))


main()
