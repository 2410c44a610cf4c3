#!/usr/bin/python3
"""Writes MotionBenchMaker problems (sceneNNNN.yaml + requestNNNN.yaml) as the problems JSON that
OMPL 2's demo_VAMPMotionBenchmaker reads, as VAMP's own converter writes it: each object's
first primitive at its pose, the orientation as static-xyz Euler angles, the request's start
and first goal in the robot's joint order; every problem marked valid (the demo skips others).

    vamp_problems_json.py OUT.json JOINTS SCENARIO_FOLDER:NUMBERS...

JOINTS: the joint names, comma-separated; NUMBERS: comma-separated problem numbers."""
import json
import math
import sys

import numpy as np
import yaml


def pose_matrix(pose):
    x, y, z, w = pose["orientation"]  # MoveIt's YAML: [x, y, z, w]
    rotation = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    matrix = np.identity(4)
    matrix[:3, :3] = rotation
    matrix[:3, 3] = pose["position"]
    return matrix


def euler_sxyz(m):
    """Static-frame x, y, z angles: R = Rz(c) Ry(b) Rx(a)."""
    cy = math.hypot(m[0, 0], m[1, 0])
    if cy > 1e-12:
        return [math.atan2(m[2, 1], m[2, 2]), math.atan2(-m[2, 0], cy),
                math.atan2(m[1, 0], m[0, 0])]
    return [math.atan2(-m[1, 2], m[1, 1]), math.atan2(-m[2, 0], cy), 0.0]


def scene_objects(scene):
    objects = {"sphere": [], "cylinder": [], "box": []}
    for co in scene["world"]["collision_objects"]:
        base = pose_matrix(co["pose"]) if "pose" in co else np.identity(4)
        primitive = co["primitives"][0]
        pose = base @ pose_matrix(co["primitive_poses"][0])
        kind = primitive["type"]
        dims = primitive["dimensions"]
        obj = {"name": co["id"], "position": pose[:3, 3].tolist(),
               "orientation_euler_xyz": euler_sxyz(pose)}
        if kind == "sphere":
            obj["radius"] = dims[0]
        elif kind == "cylinder":
            obj.update(length=dims[0], radius=dims[1])
        elif kind == "box":
            obj["half_extents"] = [d / 2 for d in dims]
        else:
            sys.exit(f"{co['id']}: primitive {kind} has no place in the demo's problems")
        objects[kind].append(obj)
    return objects


def request_states(request, joints):
    state = request["start_state"]["joint_state"]
    start = [state["position"][state["name"].index(j)] for j in joints]
    goal = {c["joint_name"]: c["position"]
            for c in request["goal_constraints"][0]["joint_constraints"]}
    return {"start": start, "goals": [[goal[j] for j in joints]]}


def main():
    out, joints = sys.argv[1], sys.argv[2].split(",")
    problems = {}
    for arg in sys.argv[3:]:
        folder, numbers = arg.rsplit(":", 1)
        name = folder.rstrip("/").rsplit("/", 1)[-1].replace("_panda", "")
        for number in numbers.split(","):
            n = f"{int(number):04d}"
            with open(f"{folder}/scene{n}.yaml") as f:
                scene = yaml.load(f, Loader=yaml.CSafeLoader)
            with open(f"{folder}/request{n}.yaml") as f:
                request = yaml.load(f, Loader=yaml.CSafeLoader)
            problem = scene_objects(scene) | request_states(request, joints)
            problem.update(index=int(number), problem=name, valid=True)
            problems.setdefault(name, []).append(problem)
    with open(out, "w") as f:
        json.dump({"robot": "panda", "joints": joints, "problems": problems}, f)


main()
