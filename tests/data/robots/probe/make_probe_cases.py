#!/usr/bin/python3
"""Writes the probe's scenes and requests (cases/ and bad/ beside this script), and its broken
URDFs and SRDFs (bad_*.urdf, bad_*.srdf).

    /usr/bin/python3 tests/data/robots/probe/make_probe_cases.py

Every number is worked out by hand in README.md, which gives each case's expected answer.
cases/ is a problem set in MotionBenchMaker's layout (sceneNNNN.yaml + requestNNNN.yaml);
bad/ and bad_* hold one broken input a file. probe.urdf, probe.srdf and meshes/ are written by
hand. Needs python3-yaml. Writes the same bytes every time.
"""

import math
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
JOINTS = ["slider_joint", "turn_joint", "left_pad_joint", "right_pad_joint"]
LINKS = ["base", "left_pad", "right_pad", "slider", "turner"]  # the matrix leaves out `tip`
ALLOWED = {("base", "slider"), ("left_pad", "slider"), ("right_pad", "slider"),
           ("slider", "turner"), ("base", "left_pad"), ("base", "right_pad"),
           ("base", "turner"), ("left_pad", "right_pad")}  # the SRDF's pairs among LINKS
IDENTITY = {"translation": [0, 0, 0], "rotation": [0, 0, 0, 1]}
TURNED = {"translation": [1, 0.5, 0], "rotation": [0, 0, math.sqrt(0.5), math.sqrt(0.5)]}
HOME = {"slider_joint": 0.1, "turn_joint": 0, "left_pad_joint": 0.02}
BACK = {"slider_joint": 0, "turn_joint": math.pi}  # the goal of every case


def robot_state(values, root=IDENTITY):
    """A joint state naming `values` (right_pad_joint, the mimic, as its leader makes it,
    unless `values` names it or says None)."""
    values = dict(values)
    if "right_pad_joint" not in values:
        values["right_pad_joint"] = -2 * values["left_pad_joint"] + 0.01
    names = [j for j in JOINTS + sorted(set(values) - set(JOINTS)) if values.get(j) is not None]
    return {"joint_state": {"name": names, "position": [values[j] for j in names]},
            "multi_dof_joint_state": {"joint_names": ["virtual_joint"], "transforms": [root],
                                      "twist": [], "wrench": []}}


def matrix(links=LINKS, also_allowed=()):
    allowed = ALLOWED | set(also_allowed)
    return {"entry_names": list(links),
            "entry_values": [[(a, b) in allowed or (b, a) in allowed for b in links]
                             for a in links]}


def box(name, centre, size=(0.1, 0.1, 0.1)):
    return {"id": name, "primitives": [{"type": "box", "dimensions": list(size)}],
            "primitive_poses": [{"position": list(centre), "orientation": [0, 0, 0, 1]}]}


def cylinder(name, centre, height, radius):
    return {"id": name, "primitives": [{"type": "cylinder", "dimensions": [height, radius]}],
            "primitive_poses": [{"position": list(centre), "orientation": [0, 0, 0, 1]}]}


def sphere(name, centre, radius):
    return {"id": name, "primitives": [{"type": "sphere", "dimensions": [radius]}],
            "primitive_poses": [{"position": list(centre), "orientation": [0, 0, 0, 1]}]}


def scene(objects=(), acm=None, state=HOME, root=IDENTITY):
    return {"name": "", "robot_model_name": "probe",
            "robot_state": robot_state(state, root),
            "allowed_collision_matrix": acm or matrix(),
            "fixed_frame_transforms": [{"child_frame_id": "world", "transform": IDENTITY}],
            "world": {"collision_objects": list(objects)}}


def request(start=HOME, goal=BACK, root=IDENTITY, group="probe", tolerances=True):
    constraints = []
    for name, value in goal.items():
        c = {"joint_name": name, "position": value}
        if tolerances:
            c.update({"tolerance_above": 0.001, "tolerance_below": 0.001, "weight": 1})
        constraints.append(c)
    return {"group_name": group, "start_state": robot_state(start, root),
            "goal_constraints": [{"joint_constraints": constraints}],
            "allowed_planning_time": 5, "num_planning_attempts": 1,
            "planner_id": "RRTConnectkConfigDefault",
            "workspace_parameters": {"header": {"frame_id": ""}, "min_corner": [-1, -1, -1],
                                     "max_corner": [1, 1, 1]},
            "max_velocity_scaling_factor": 0, "max_acceleration_scaling_factor": 0}


HALF_PI = math.pi / 2
# (scene, request) of cases/NNNN, in README.md's order.
CASES = [
    # 1, 2: a box 1 mm into the bar's top face (z 0.24), 1 mm above it.
    (scene([box("probe_box", (0.3, 0, 0.289))]), request()),
    (scene([box("probe_box", (0.3, 0, 0.291))]), request()),
    # 3, 4: a box 1 mm into the scaled mesh's +x face (x 0.51), 1 mm beyond it.
    (scene([box("probe_box", (0.559, 0, 0.22))]), request()),
    (scene([box("probe_box", (0.561, 0, 0.22))]), request()),
    # 5, 6: cylinders [height, radius] that would hit the bar with the two swapped.
    (scene([cylinder("post", (0.3, 0.1, 0.22), 0.4, 0.02)]), request()),
    (scene([cylinder("disc", (0.3, 0, 0.35), 0.02, 0.4)]), request()),
    # 7, 8: the bar turned onto the left pad: a pair the matrix names and does not allow,
    # then allows.
    (scene(), request(start=dict(HOME, turn_joint=HALF_PI))),
    (scene(acm=matrix(also_allowed={("left_pad", "turner")})),
     request(start=dict(HOME, turn_joint=HALF_PI))),
    # 9: the same turn plus a whole turn (continuous: the same pose).
    (scene(), request(start=dict(HOME, turn_joint=HALF_PI + 2 * math.pi))),
    # 10: the matrix names `tip` and does not allow tip x turner, joined by a fixed joint.
    (scene(acm=matrix(LINKS + ["tip"])), request()),
    # 11, 12: a box 1 mm into the right pad's outer face (y -0.10), 1 mm beyond it; the
    # states do not list the mimic joint.
    (scene([box("mimic_box", (0.1, -0.149, 0.2))], state=dict(HOME, right_pad_joint=None)),
     request(start=dict(HOME, right_pad_joint=None))),
    (scene([box("mimic_box", (0.1, -0.151, 0.2))], state=dict(HOME, right_pad_joint=None)),
     request(start=dict(HOME, right_pad_joint=None))),
    # 13: the slider at 0.3 puts the cube's face at x 0.71: a box 1 mm into it.
    (scene([box("probe_box", (0.759, 0, 0.22))]), request(start=dict(HOME, slider_joint=0.3))),
    # 14: the robot's root 1 m along x, 0.5 along y, turned 90 degrees about z: the bar spans
    # world y 0.6..1.0 at x 0.98..1.02; a box 1 mm into its top.
    (scene([box("probe_box", (1, 0.8, 0.289))], root=TURNED), request(root=TURNED)),
    # 15: case 1's box, the matrix allowing turner x probe_box (MoveIt's matrix names world
    # objects too).
    (scene([box("probe_box", (0.3, 0, 0.289))],
           acm=matrix(LINKS + ["probe_box"], {("turner", "probe_box")})), request()),
    # 16, 17: the slider 5e-6 beyond its upper limit (at the limit), then 2e-5 beyond.
    (scene(), request(start=dict(HOME, slider_joint=0.500005))),
    (scene(), request(start=dict(HOME, slider_joint=0.50002))),
    # 18: case 1 without goal tolerances (as MotionBenchMaker's files).
    (scene([box("probe_box", (0.3, 0, 0.289))]), request(tolerances=False)),
    # 19, 20: a sphere [radius 0.05] 1 mm into the bar's top, 1 mm above it.
    (scene([sphere("ball", (0.3, 0, 0.289), 0.05)]), request()),
    (scene([sphere("ball", (0.3, 0, 0.291), 0.05)]), request()),
]


def bad_files():
    """{file name: text} of broken inputs, each otherwise like cases/0001."""
    good_scene, good_request = CASES[1]
    out = {}

    def scene_with(objects):
        return dump(dict(good_scene, world={"collision_objects": objects}))

    out["unknown_primitive.scene.yaml"] = scene_with([{
        "id": "ring", "primitives": [{"type": "torus", "dimensions": [0.1, 0.02]}],
        "primitive_poses": [{"position": [0.3, 0, 0.5], "orientation": [0, 0, 0, 1]}]}])
    out["box_two_dimensions.scene.yaml"] = scene_with([box("probe_box", (0.3, 0, 0.5),
                                                           (0.1, 0.1))])
    out["cylinder_one_dimension.scene.yaml"] = scene_with([{
        "id": "post", "primitives": [{"type": "cylinder", "dimensions": [0.4]}],
        "primitive_poses": [{"position": [0.3, 0.1, 0.22], "orientation": [0, 0, 0, 1]}]}])
    out["poses_fewer_than_primitives.scene.yaml"] = scene_with([{
        "id": "pair", "primitives": [{"type": "box", "dimensions": [0.1, 0.1, 0.1]},
                                     {"type": "box", "dimensions": [0.1, 0.1, 0.1]}],
        "primitive_poses": [{"position": [0.3, 0, 0.5], "orientation": [0, 0, 0, 1]}]}])
    out["unknown_joint_state.scene.yaml"] = dump(dict(
        good_scene, robot_state=robot_state(dict(HOME, elbow_joint=0.5))))
    out["unknown_group.request.yaml"] = dump(dict(good_request, group_name="arm"))
    out["unknown_joint_state.request.yaml"] = dump(dict(
        good_request, start_state=robot_state(dict(HOME, elbow_joint=0.5))))
    out["unknown_joint_goal.request.yaml"] = dump(request(goal=dict(BACK, elbow_joint=0.5)))
    out["goal_outside_limits.request.yaml"] = dump(request(goal=dict(BACK, slider_joint=0.6)))
    # A flow sequence closed twice ("illegal flow end" at that line, README.md gives it).
    for name, document, key in (("malformed.scene.yaml", good_scene, "entry_names:"),
                                 ("malformed.request.yaml", good_request, "position: [")):
        text = dump(document).splitlines()
        line = next(i for i, t in enumerate(text) if key in t)
        text[line] += "]"
        out[name] = "\n".join(text) + "\n"
    return out


class Dumper(yaml.SafeDumper):
    """Lists of numbers or names inline, as MotionBenchMaker writes them; no YAML aliases."""

    def ignore_aliases(self, data):
        return True


Dumper.add_representer(list, lambda dumper, data: dumper.represent_sequence(
    "tag:yaml.org,2002:seq", data,
    flow_style=all(not isinstance(v, (dict, list)) for v in data)))


def bad_descriptions():
    """{file name: text} of broken URDFs and SRDFs, each otherwise probe.urdf or probe.srdf
    (beside them, so that package://meshes/ resolves as theirs does)."""
    urdf, srdf = (HERE / "probe.urdf").read_text(), (HERE / "probe.srdf").read_text()

    def changed(text, old, new):
        assert old in text, old
        return text.replace(old, new, 1)

    mesh = "package://meshes/cube_20mm.stl"
    return {
        "bad_missing_mesh.urdf": changed(urdf, mesh, "package://meshes/no_such_mesh.stl"),
        "bad_package.urdf": changed(urdf, mesh, "package://no_such_package/cube_20mm.stl"),
        "bad_xml.urdf": changed(urdf, '<link name="slider">', '<link name=slider>'),
        "bad_xml.srdf": changed(srdf, '<group name="pads">', "<group name=pads>"),
        "bad_chain.srdf": changed(srdf, 'tip_link="tool"', 'tip_link="no_such_link"'),
        "bad_state_joint.srdf": changed(srdf, '<joint name="turn_joint" value="0"/>',
                                        '<joint name="elbow_joint" value="0"/>'),
    }


def dump(document):
    return yaml.dump(document, Dumper=Dumper, sort_keys=False, width=100)


def main():
    for n, (s, r) in enumerate(CASES, start=1):
        (HERE / "cases").mkdir(exist_ok=True)
        (HERE / "cases" / f"scene{n:04d}.yaml").write_text(dump(s))
        (HERE / "cases" / f"request{n:04d}.yaml").write_text(dump(r))
    (HERE / "bad").mkdir(exist_ok=True)
    for name, text in bad_files().items():
        (HERE / "bad" / name).write_text(text)
    for name, text in bad_descriptions().items():
        (HERE / name).write_text(text)


if __name__ == "__main__":
    main()
