#!/usr/bin/python3
"""How far a robot is from its scene and from itself, measured without bench_mpi: an oracle.

    scene_clearance_oracle.py ROBOT.urdf ROBOT.srdf SCENE.yaml REQUEST.yaml [PATH]
                              [--spacing METRES] [--interpolate STEP]

Places the robot's collision geometry with urdf_fk_oracle.py (beside this file), samples its
surfaces (boxes, cylinders, spheres and the triangles of OBJ/STL meshes, `scale` applied,
`package://X/...` read as X/... beside the URDF) every `spacing` (default 0.002 m) and measures,
for the request's start state and its goal (the goal's joint constraints' positions, the other
joints as the start has them), and for each state of PATH (one state a line: the request
group's variables, that is its joints with a constraint, in the order of the constraints;
with --interpolate, also states between them, no variable changing more than STEP from one to
the next, continuous joints the short way round):

- the distance from each link to each world object: from the link's surface points to the
  object's exact shape (shape_msgs dimensions: a box's sides, a sphere's [radius], a cylinder's
  [height, radius]), 0 when the object's centre is inside a box, cylinder or sphere link;
- the distance between each checked pair of links: from one link's points to the other's exact
  shapes, or between both links' points when both are meshes (FCL tests mesh surfaces).

A pair of links is checked unless the scene's allowed_collision_matrix allows it, or the SRDF
disables it, or neither names it and a fixed joint joins the two links; a link and an object
unless the matrix allows them. Every number is the sampled
distance: it exceeds the true one by at most about `spacing` (twice it for mesh pairs), so a
margin of a few millimetres decides validity safely. Needs python3-yaml and python3-scipy.

Prints one line a state: `NAME CLEARANCE PAIR` with NAME start, goal or path:N, the least
distance and the pair it is between (`link x object` or `link x link`), then for a PATH
`path max_step R`, the largest change of any variable between consecutive states of the file. Exit 0, or
2 with a message for unreadable input.
"""

import math
import os
import sys
import xml.etree.ElementTree as ElementTree

import numpy
import yaml
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import urdf_fk_oracle  # noqa: E402


class Problem(Exception):
    pass


def mesh_triangles(path):
    """(T, 3, 3) triangles of an OBJ or ASCII STL file."""
    text = open(path).read()
    if path.lower().endswith(".stl"):
        vertices = [[float(v) for v in line.split()[1:4]] for line in text.splitlines()
                    if line.strip().startswith("vertex")]
        return numpy.array(vertices).reshape(-1, 3, 3)
    vertices, faces = [], []
    for line in text.splitlines():
        fields = line.split()
        if fields and fields[0] == "v":
            vertices.append([float(v) for v in fields[1:4]])
        elif fields and fields[0] == "f":
            corners = [int(f.split("/")[0]) for f in fields[1:]]
            corners = [c - 1 if c > 0 else len(vertices) + c for c in corners]
            faces += [(corners[0], corners[i], corners[i + 1]) for i in range(1, len(corners) - 1)]
    return numpy.array(vertices)[numpy.array(faces)]


def triangle_points(triangles, spacing):
    out = []
    for a, b, c in triangles:
        n = max(1, math.ceil(max(numpy.linalg.norm(b - a), numpy.linalg.norm(c - a),
                                 numpy.linalg.norm(c - b)) / spacing))
        for i in range(n + 1):
            for j in range(n + 1 - i):
                out.append(a + (b - a) * i / n + (c - a) * j / n)
    return numpy.array(out)


def primitive_points(kind, dims, spacing):
    """Surface points of a URDF primitive: box sizes, cylinder (radius, length), sphere."""
    if kind == "box":
        half = numpy.array(dims) / 2
        axes = [numpy.linspace(-h, h, max(2, math.ceil(2 * h / spacing) + 1)) for h in half]
        faces = []
        for normal in range(3):
            u, v = [a for a in range(3) if a != normal]
            uu, vv = [g.ravel() for g in numpy.meshgrid(axes[u], axes[v], indexing="ij")]
            for side in (-1, 1):
                face = numpy.zeros((len(uu), 3))
                face[:, u], face[:, v], face[:, normal] = uu, vv, side * half[normal]
                faces.append(face)
        return numpy.concatenate(faces)
    if kind == "cylinder":
        radius, length = dims
        turns = max(8, math.ceil(2 * math.pi * radius / spacing))
        a = numpy.linspace(0, 2 * math.pi, turns, endpoint=False)
        zs = numpy.linspace(-length / 2, length / 2, max(2, math.ceil(length / spacing) + 1))
        side = numpy.stack([numpy.repeat(radius * numpy.cos(a)[None], len(zs), 0),
                            numpy.repeat(radius * numpy.sin(a)[None], len(zs), 0),
                            numpy.repeat(zs[:, None], turns, 1)], axis=-1).reshape(-1, 3)
        g = numpy.linspace(-radius, radius, max(2, math.ceil(2 * radius / spacing) + 1))
        xx, yy = [v.ravel() for v in numpy.meshgrid(g, g)]
        keep = xx * xx + yy * yy <= radius * radius
        caps = [numpy.stack([xx[keep], yy[keep], numpy.full(keep.sum(), z)], axis=1)
                for z in (-length / 2, length / 2)]
        return numpy.concatenate([side] + caps)
    radius = dims[0]
    count = max(50, int(4 * math.pi * radius * radius / spacing ** 2))
    k = numpy.arange(count) + 0.5
    polar, azimuth = numpy.arccos(1 - 2 * k / count), math.pi * (1 + 5 ** 0.5) * k
    return radius * numpy.stack([numpy.cos(azimuth) * numpy.sin(polar),
                                 numpy.sin(azimuth) * numpy.sin(polar), numpy.cos(polar)], axis=1)


def distance_to(kind, dims, points):
    """Exact distance from points (the shape's frame) to a shape of URDF dimensions."""
    if kind == "box":
        return numpy.linalg.norm(numpy.maximum(numpy.abs(points) - numpy.array(dims) / 2, 0),
                                 axis=1)
    if kind == "cylinder":
        radial = numpy.maximum(numpy.linalg.norm(points[:, :2], axis=1) - dims[0], 0)
        return numpy.hypot(radial, numpy.maximum(numpy.abs(points[:, 2]) - dims[1] / 2, 0))
    return numpy.maximum(numpy.linalg.norm(points, axis=1) - dims[0], 0)


def pose_matrix(numbers):
    t = numpy.eye(4)
    t[:3, 3] = numbers[:3]
    t[:3, :3] = numpy.array(numbers[3:]).reshape(3, 3)
    return t


def quaternion_pose(position, orientation):
    t = numpy.eye(4)
    t[:3, :3] = urdf_fk_oracle.rotation_quaternion(*orientation)
    t[:3, 3] = position
    return t


class Robot:
    def __init__(self, urdf, srdf, spacing):
        self.urdf, self.folder = urdf, os.path.dirname(os.path.abspath(urdf))
        try:
            self.model = urdf_fk_oracle.Robot(urdf)
        except urdf_fk_oracle.OracleError as error:
            raise Problem(str(error)) from None
        self.samples = {}  # (link, index) -> points in the geometry's frame
        for link, elements in self.model.collisions.items():
            for index, (_, geometry) in enumerate(elements):
                self.samples[(link, index)] = self.geometry_points(geometry, spacing)
        self.disabled = set()
        try:
            root = ElementTree.parse(srdf).getroot()
        except (OSError, ElementTree.ParseError) as error:
            raise Problem(f"{srdf}: {error}") from None
        for pair in root.findall("disable_collisions"):
            self.disabled.add(frozenset((pair.get("link1"), pair.get("link2"))))
        self.fixed_pairs = {frozenset((j["parent"], j["child"])) for j in self.model.joints
                            if j["type"] == "fixed"}

    def mesh_file(self, filename):
        if filename.startswith("package://"):
            return os.path.join(self.folder, filename[len("package://"):])
        if filename.startswith("file://"):
            return filename[len("file://"):]
        return os.path.join(self.folder, filename)

    def geometry_points(self, geometry, spacing):
        kind = geometry[0]
        if kind == "mesh":
            path = self.mesh_file(geometry[1])
            if not os.path.exists(path):
                raise Problem(f"{self.urdf}: no mesh {path}")
            return triangle_points(mesh_triangles(path) * numpy.array(geometry[2:5]), spacing)
        return primitive_points(kind, geometry[1:], spacing)

    def placed(self, values, root_pose):
        """{link: [(4x4 world pose, geometry, points in the world)]}."""
        poses = self.model.link_poses(self.model.joint_values(values), root_pose)
        out = {}
        for link, elements in self.model.collisions.items():
            out[link] = []
            for index, (local, geometry) in enumerate(elements):
                t = poses[link] @ local
                points = self.samples[(link, index)] @ t[:3, :3].T + t[:3, 3]
                out[link].append((t, geometry, points))
        return out


def world_objects(scene):
    objects = []
    for obj in scene.get("world", {}).get("collision_objects", []) or []:
        if obj.get("meshes") or obj.get("planes"):
            raise Problem(f"object {obj['id']}: meshes and planes are not supported here")
        shapes = []
        for primitive, pose in zip(obj.get("primitives", []), obj.get("primitive_poses", [])):
            kind, dims = primitive["type"], [float(d) for d in primitive["dimensions"]]
            expected = {"box": 3, "sphere": 1, "cylinder": 2}.get(kind)
            if expected is None or len(dims) != expected:
                raise Problem(f"object {obj['id']}: primitive {kind} {dims} not supported here")
            urdf_dims = (dims[1], dims[0]) if kind == "cylinder" else tuple(dims)
            shapes.append((kind, urdf_dims, quaternion_pose(pose["position"], pose["orientation"])))
        objects.append((obj["id"], shapes))
    return objects


def matrix_entries(scene):
    """{frozenset(a, b): allowed} of the scene's allowed_collision_matrix."""
    matrix = scene.get("allowed_collision_matrix", {}) or {}
    names = matrix.get("entry_names", []) or []
    values = matrix.get("entry_values", []) or []
    return {frozenset((a, b)): bool(values[i][j])
            for i, a in enumerate(names) for j, b in enumerate(names)}


def checked_pairs(robot, scene):
    named = matrix_entries(scene)
    links = [link for link in robot.model.links if robot.model.collisions[link]]
    pairs = []
    for i, a in enumerate(links):
        for b in links[i + 1:]:
            key = frozenset((a, b))
            if named.get(key) or key in robot.disabled:
                continue
            if key not in named and key in robot.fixed_pairs:
                continue
            pairs.append((a, b))
    return pairs


def inside_primitive(kind, dims, t, point):
    local = t[:3, :3].T @ (point - t[:3, 3])
    if kind == "box":
        return bool(numpy.all(numpy.abs(local) <= numpy.array(dims) / 2))
    if kind == "cylinder":
        return bool(numpy.hypot(local[0], local[1]) <= dims[0] and abs(local[2]) <= dims[1] / 2)
    if kind == "sphere":
        return bool(numpy.linalg.norm(local) <= dims[0])
    return False


def link_to_shapes(placed_link, shapes, best=math.inf):
    """Least distance from a link's geometry to shapes [(kind, dims, 4x4)], or `best` if that
    is less."""
    for kind, dims, t in shapes:
        for link_t, geometry, points in placed_link:
            if inside_primitive(geometry[0], geometry[1:], link_t, t[:3, 3]):
                return 0.0
            centre = points.mean(axis=0)
            radius = numpy.linalg.norm(points - centre, axis=1).max()
            if distance_to(kind, dims, ((centre - t[:3, 3]) @ t[:3, :3])[None])[0] - radius \
                    >= best:
                continue  # a ball holding the points is no nearer than `best`
            local = (points - t[:3, 3]) @ t[:3, :3]
            best = min(best, float(distance_to(kind, dims, local).min()))
    return best


def clearance(robot, objects, pairs, allowed, values, root_pose):
    placed = robot.placed(values, root_pose)
    best = (math.inf, "nothing")
    for link, elements in placed.items():
        if not elements:
            continue
        for name, shapes in objects:
            if allowed.get(frozenset((link, name))):
                continue
            d = link_to_shapes(elements, shapes, best[0])
            if d < best[0]:
                best = (d, f"{link} x {name}")
    for a, b in pairs:
        if any(g[0] == "mesh" for _, g, _ in placed[b]):
            a, b = b, a  # b's exact shapes, when one side has no mesh
        b_shapes = [(g[0], g[1:], t) for t, g, _ in placed[b] if g[0] != "mesh"]
        if len(b_shapes) == len(placed[b]):
            d = link_to_shapes(placed[a], b_shapes, best[0])
        else:
            a_points = numpy.concatenate([p for _, _, p in placed[a]])
            b_points = numpy.concatenate([p for _, _, p in placed[b]])
            d = float(cKDTree(b_points).query(a_points, distance_upper_bound=best[0])[0].min())
        if d < best[0]:
            best = (d, f"{a} x {b}")
    return best


def read_yaml(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as error:
        raise Problem(f"{path}: {error}") from None


def state_values(robot_state):
    joints = robot_state.get("joint_state", {}) or {}
    values = dict(zip(joints.get("name", []), (float(v) for v in joints.get("position", []))))
    root = numpy.eye(4)
    multi = robot_state.get("multi_dof_joint_state", {}) or {}
    for transform in multi.get("transforms", []) or []:
        root = quaternion_pose(transform["translation"], transform["rotation"])
    return values, root


def main(argv):
    spacing, interpolate = 0.002, 0.0
    for flag in ("--spacing", "--interpolate"):
        if flag in argv:
            i = argv.index(flag)
            if flag == "--spacing":
                spacing = float(argv[i + 1])
            else:
                interpolate = float(argv[i + 1])
            argv = argv[:i] + argv[i + 2:]
    if len(argv) not in (4, 5):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    urdf, srdf, scene_file, request_file = argv[:4]
    try:
        robot = Robot(urdf, srdf, spacing)
        scene, request = read_yaml(scene_file), read_yaml(request_file)
        objects, pairs = world_objects(scene), checked_pairs(robot, scene)
        start, root = state_values(request["start_state"])
        constraints = request["goal_constraints"][0]["joint_constraints"]
        group = [c["joint_name"] for c in constraints]
        goal = dict(start, **{c["joint_name"]: float(c["position"]) for c in constraints})
        states = [("start", start), ("goal", goal)]
        path = []
        if len(argv) == 5:
            path = [[float(v) for v in line.split()] for line in open(argv[4]) if line.strip()]
            turning = numpy.array([robot.model.joint_by_name[j]["type"] == "continuous"
                                   for j in group])
            steps = [differences(a, b, turning) for a, b in zip(path, path[1:])]
            for n, q in enumerate(interpolated(path, steps, interpolate)):
                states.append((f"path:{n}", dict(start, **dict(zip(group, q)))))
        for name, values in states:
            for joint in robot.model.joints:  # mimic joints follow their leaders here
                if joint["mimic"]:
                    values.pop(joint["name"], None)
            d, pair = clearance(robot, objects, pairs, matrix_entries(scene), values, root)
            print(f"{name} {d:.6f} {pair}")
    except (Problem, urdf_fk_oracle.OracleError, KeyError, IndexError, TypeError) as error:
        print(f"scene_clearance_oracle.py: {error!r}", file=sys.stderr)
        return 2
    if path:
        print(f"path max_step {max((numpy.abs(d).max() for d in steps), default=0):.6f}")
    return 0


def differences(a, b, turning):
    """b - a, continuous joints the short way round."""
    d = numpy.array(b) - numpy.array(a)
    d[turning] = (d[turning] + math.pi) % (2 * math.pi) - math.pi
    return d


def interpolated(path, steps, most):
    """The path's states, with states between them so that no variable changes by more than
    `most` (none when 0), continuous joints turning the short way."""
    if not path:
        return []
    out = [numpy.array(path[0])]
    for a, d in zip(path, steps):
        count = max(1, math.ceil(numpy.abs(d).max() / most)) if most > 0 else 1
        out += [numpy.array(a) + d * k / count for k in range(1, count + 1)]
    return out


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
