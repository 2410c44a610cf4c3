#!/usr/bin/python3
"""Forward kinematics of a URDF robot, computed from the URDF format alone: the tests' oracle.

It shares nothing with bench_mpi's C++ (no KDL, no urdfdom): xml.etree reads the file and
numpy walks the tree, as the URDF format defines it:

- a joint's `<origin xyz rpy>` places the child frame in the parent's at joint value 0, with
  R = Rz(yaw) * Ry(pitch) * Rx(roll) (both default 0);
- `<axis xyz>` (default 1 0 0, normalised here) is in that joint frame: revolute and
  continuous joints turn about it by the value, prismatic joints slide along it, fixed joints
  do neither;
- `<mimic joint multiplier offset>`: value = multiplier * leader + offset (defaults 1 and 0);
- a `<collision>`'s `<origin>` places its geometry in its link's frame.

Usage:
    urdf_fk_oracle.py ROBOT.urdf [VALUES] [--root-pose X Y Z QX QY QZ QW] [--json]

VALUES is a JSON object {"joint name": value, ...}, or a list of them, as the argument or on
stdin when absent or '-'. Joints not named are at 0. A mimic joint may be named only with the
value its leader gives it (as MoveIt's joint states list them). --root-pose places the root
link in the world (the SRDF's virtual joint; default identity; quaternion x y z w).

Prints, for each state (after a line `state N` when VALUES is a list), one line each, fields
separated by single spaces, numbers as Python's repr (they read back exactly):
    joint NAME TYPE VALUE LOWER UPPER        every non-fixed joint (limits "none" if absent)
    link NAME X Y Z R00 R01 R02 R10 R11 R12 R20 R21 R22    every link's world pose
    collision LINK INDEX X Y Z R00 .. R22 GEOMETRY         every collision element's world pose
with GEOMETRY one of `box SX SY SZ`, `cylinder RADIUS LENGTH`, `sphere RADIUS`,
`mesh FILENAME SX SY SZ`. Links and joints come in the file's order; INDEX counts a link's
collision elements from 0. --json prints the same as one JSON document instead.

Exit status: 0, or 2 with a message on stderr for a bad file, an unknown joint, a mimic
value that disagrees with its leader, or a floating/planar joint (not supported here).
"""

import json
import math
import sys
import xml.etree.ElementTree as ElementTree

import numpy


class OracleError(Exception):
    pass


def numbers(text, count, what):
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        raise OracleError(f"{what}: not {count} numbers: {text!r}") from None
    if len(values) != count:
        raise OracleError(f"{what}: not {count} numbers: {text!r}")
    return values


def rotation_rpy(roll, pitch, yaw):
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rx = numpy.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = numpy.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = numpy.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def rotation_axis_angle(axis, angle):
    """Rodrigues: a turn by `angle` about the unit vector `axis`."""
    x, y, z = axis
    k = numpy.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return numpy.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def rotation_quaternion(qx, qy, qz, qw):
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return numpy.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def transform(rotation, translation):
    t = numpy.eye(4)
    t[:3, :3] = rotation
    t[:3, 3] = translation
    return t


def origin_transform(element, what):
    """The transform of an `<origin>` child of `element` (identity when absent)."""
    origin = element.find("origin")
    if origin is None:
        return numpy.eye(4)
    xyz = numbers(origin.get("xyz", "0 0 0"), 3, f"{what} origin xyz")
    rpy = numbers(origin.get("rpy", "0 0 0"), 3, f"{what} origin rpy")
    return transform(rotation_rpy(*rpy), xyz)


def geometry_fields(geometry, what):
    if geometry is None or len(geometry) != 1:
        raise OracleError(f"{what}: a <geometry> needs exactly one shape")
    shape = geometry[0]
    if shape.tag == "box":
        return ["box"] + numbers(shape.get("size", ""), 3, f"{what} box size")
    if shape.tag == "cylinder":
        return ["cylinder"] + numbers(shape.get("radius", ""), 1, f"{what} cylinder radius") + \
            numbers(shape.get("length", ""), 1, f"{what} cylinder length")
    if shape.tag == "sphere":
        return ["sphere"] + numbers(shape.get("radius", ""), 1, f"{what} sphere radius")
    if shape.tag == "mesh":
        filename = shape.get("filename")
        if not filename:
            raise OracleError(f"{what}: a <mesh> without filename")
        return ["mesh", filename] + numbers(shape.get("scale", "1 1 1"), 3, f"{what} mesh scale")
    raise OracleError(f"{what}: unknown geometry <{shape.tag}>")


class Robot:
    def __init__(self, path):
        try:
            root = ElementTree.parse(path).getroot()
        except (OSError, ElementTree.ParseError) as error:
            raise OracleError(f"{path}: {error}") from None
        if root.tag != "robot":
            raise OracleError(f"{path}: the root element is <{root.tag}>, not <robot>")
        self.links = []  # names, in file order
        self.collisions = {}  # link -> [(transform in the link, geometry fields)]
        for link in root.findall("link"):
            name = link.get("name")
            if not name or name in self.collisions:
                raise OracleError(f"{path}: a link without a name, or twice: {name!r}")
            self.links.append(name)
            self.collisions[name] = [
                (origin_transform(c, f"link {name}"), geometry_fields(c.find("geometry"),
                                                                      f"link {name}"))
                for c in link.findall("collision")]
        self.joints = []  # dicts, in file order
        self.joint_of_child = {}
        for element in root.findall("joint"):
            joint = self.read_joint(element)
            if joint["child"] in self.joint_of_child:
                raise OracleError(f"{path}: link {joint['child']} has two parent joints")
            self.joint_of_child[joint["child"]] = joint
            self.joints.append(joint)
        self.joint_by_name = {j["name"]: j for j in self.joints}
        if len(self.joint_by_name) != len(self.joints):
            raise OracleError(f"{path}: two joints of the same name")
        for joint in self.joints:
            for end in ("parent", "child"):
                if joint[end] not in self.collisions:
                    raise OracleError(f"joint {joint['name']}: no link {joint[end]}")
            if joint["mimic"] and joint["mimic"][0] not in self.joint_by_name:
                raise OracleError(f"joint {joint['name']} mimics an unknown joint")
        roots = [name for name in self.links if name not in self.joint_of_child]
        if len(roots) != 1:
            raise OracleError(f"{path}: not one root link: {roots}")
        self.root = roots[0]

    @staticmethod
    def read_joint(element):
        name = element.get("name")
        kind = element.get("type")
        what = f"joint {name}"
        if kind in ("floating", "planar"):
            raise OracleError(f"{what}: {kind} joints are not supported by this oracle")
        if kind not in ("revolute", "continuous", "prismatic", "fixed"):
            raise OracleError(f"{what}: unknown type {kind!r}")
        parent, child = element.find("parent"), element.find("child")
        if parent is None or child is None:
            raise OracleError(f"{what}: needs <parent> and <child>")
        axis_element = element.find("axis")
        axis = numpy.array(numbers(axis_element.get("xyz", "1 0 0") if axis_element is not None
                                   else "1 0 0", 3, f"{what} axis"))
        if kind != "fixed":
            norm = numpy.linalg.norm(axis)
            if norm == 0:
                raise OracleError(f"{what}: a zero axis")
            axis = axis / norm
        limit = element.find("limit")
        limits = None
        if limit is not None and kind in ("revolute", "prismatic"):
            limits = (float(limit.get("lower", "0")), float(limit.get("upper", "0")))
        mimic_element = element.find("mimic")
        mimic = None
        if mimic_element is not None:
            mimic = (mimic_element.get("joint"), float(mimic_element.get("multiplier", "1")),
                     float(mimic_element.get("offset", "0")))
        return {"name": name, "type": kind, "parent": parent.get("link"),
                "child": child.get("link"), "origin": origin_transform(element, what),
                "axis": axis, "limits": limits, "mimic": mimic}

    def joint_values(self, given):
        for name in given:
            if name not in self.joint_by_name:
                raise OracleError(f"no joint {name!r} in the robot")
        values = {}

        def value(name, depth=0):
            if depth > len(self.joints):
                raise OracleError(f"joint {name}: a cycle of mimic joints")
            joint = self.joint_by_name[name]
            if joint["mimic"] is None:
                return float(given.get(name, 0.0))
            leader, multiplier, offset = joint["mimic"]
            return multiplier * value(leader, depth + 1) + offset

        for joint in self.joints:
            if joint["type"] == "fixed":
                continue
            values[joint["name"]] = value(joint["name"])
            if joint["mimic"] and joint["name"] in given and \
                    abs(float(given[joint["name"]]) - values[joint["name"]]) > 1e-9:
                raise OracleError(f"joint {joint['name']} mimics {joint['mimic'][0]}: its value "
                                  f"is {values[joint['name']]!r}, not {given[joint['name']]!r}")
        return values

    @staticmethod
    def motion(joint, value):
        if joint["type"] in ("revolute", "continuous"):
            return transform(rotation_axis_angle(joint["axis"], value), [0, 0, 0])
        if joint["type"] == "prismatic":
            return transform(numpy.eye(3), joint["axis"] * value)
        return numpy.eye(4)

    def link_poses(self, values, root_pose):
        poses = {}

        def pose(link):
            if link not in poses:
                joint = self.joint_of_child.get(link)
                if joint is None:
                    poses[link] = root_pose
                else:
                    poses[link] = pose(joint["parent"]) @ joint["origin"] @ \
                        self.motion(joint, values.get(joint["name"], 0.0))
            return poses[link]

        for link in self.links:
            pose(link)
        return poses


def pose_numbers(t):
    return [float(x) for x in t[:3, 3]] + [float(x) for x in t[:3, :3].reshape(9)]


def state_report(robot, given, root_pose):
    values = robot.joint_values(given)
    poses = robot.link_poses(values, root_pose)
    return {
        "joints": [{"name": j["name"], "type": j["type"], "value": values[j["name"]],
                    "limits": list(j["limits"]) if j["limits"] else None}
                   for j in robot.joints if j["type"] != "fixed"],
        "links": [{"name": link, "pose": pose_numbers(poses[link])} for link in robot.links],
        "collisions": [{"link": link, "index": i, "pose": pose_numbers(poses[link] @ local),
                        "geometry": geometry}
                       for link in robot.links
                       for i, (local, geometry) in enumerate(robot.collisions[link])],
    }


def text_lines(report):
    def fields(items):
        return " ".join(x if isinstance(x, str) else repr(float(x)) for x in items)

    for j in report["joints"]:
        limits = j["limits"] if j["limits"] else ["none", "none"]
        yield fields(["joint", j["name"], j["type"], j["value"]] + list(limits))
    for link in report["links"]:
        yield fields(["link", link["name"]] + link["pose"])
    for c in report["collisions"]:
        yield fields(["collision", c["link"], str(c["index"])] + c["pose"] + c["geometry"])


def parse_arguments(argv):
    urdf, values_text, root_pose, as_json = None, None, numpy.eye(4), False
    i = 0
    while i < len(argv):
        arg = argv[i]
        if arg == "--json":
            as_json = True
        elif arg == "--root-pose":
            if i + 7 >= len(argv):
                raise OracleError("--root-pose needs 7 numbers: X Y Z QX QY QZ QW")
            p = [float(v) for v in argv[i + 1:i + 8]]
            root_pose = transform(rotation_quaternion(*p[3:]), p[:3])
            i += 7
        elif urdf is None:
            urdf = arg
        elif values_text is None:
            values_text = arg
        else:
            raise OracleError(f"unexpected argument {arg!r}")
        i += 1
    if urdf is None:
        raise OracleError("usage: urdf_fk_oracle.py ROBOT.urdf [VALUES] [--root-pose X Y Z QX QY "
                          "QZ QW] [--json]")
    if values_text is None or values_text == "-":
        values_text = sys.stdin.read()
    try:
        values = json.loads(values_text) if values_text.strip() else {}
    except json.JSONDecodeError as error:
        raise OracleError(f"VALUES: not JSON: {error}") from None
    return urdf, values, root_pose, as_json


def main(argv):
    try:
        urdf, values, root_pose, as_json = parse_arguments(argv)
        robot = Robot(urdf)
        states = values if isinstance(values, list) else [values]
        if not all(isinstance(s, dict) for s in states):
            raise OracleError("VALUES: a JSON object {joint: value} or a list of them")
        reports = [state_report(robot, s, root_pose) for s in states]
    except OracleError as error:
        print(f"urdf_fk_oracle.py: {error}", file=sys.stderr)
        return 2
    if as_json:
        print(json.dumps(reports if isinstance(values, list) else reports[0], indent=1))
        return 0
    for n, report in enumerate(reports):
        if isinstance(values, list):
            print(f"state {n}")
        for line in text_lines(report):
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
