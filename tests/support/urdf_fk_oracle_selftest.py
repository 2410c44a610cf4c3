#!/usr/bin/python3
"""Checks urdf_fk_oracle.py before the robot tests trust it.

Usage: /usr/bin/python3 urdf_fk_oracle_selftest.py [PANDA_URDF]

- hand-worked poses of small robots written here (a planar two-link arm, every joint type,
  mimic, rpy, default axis, collision origins, the root pose);
- the Panda (when PANDA_URDF is given and exists, else that part is skipped): its `ready`
  flange position as Franka documents it, and every link against Franka's modified
  Denavit-Hartenberg parameters, a different formulation of the same arm, at random states.
"""

import contextlib
import io
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy

HERE = os.path.dirname(os.path.abspath(__file__))
ORACLE = os.path.join(HERE, "urdf_fk_oracle.py")
sys.path.insert(0, HERE)
import urdf_fk_oracle  # noqa: E402

PANDA_URDF = None


def run_oracle(urdf_text_or_path, values, *extra, expect_status=0):
    """The oracle's --json answer (its main(), in this process), or its message."""
    if urdf_text_or_path.lstrip().startswith("<"):
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as f:
            f.write(urdf_text_or_path)
        path = f.name
    else:
        path = urdf_text_or_path
    out, err = io.StringIO(), io.StringIO()
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = urdf_fk_oracle.main([path, json.dumps(values), "--json", *extra])
    finally:
        if path != urdf_text_or_path:
            os.unlink(path)
    if status != expect_status:
        raise AssertionError(f"oracle exit {status}: {err.getvalue()}")
    return json.loads(out.getvalue()) if expect_status == 0 else err.getvalue()


def pose(report, link):
    p = next(x["pose"] for x in report["links"] if x["name"] == link)
    return numpy.array(p[:3]), numpy.array(p[3:]).reshape(3, 3)


PLANAR = """<robot name="planar">
  <link name="base"/>
  <link name="upper"><collision><origin xyz="0.5 0 0"/><geometry><box size="1 0.1 0.1"/></geometry></collision></link>
  <link name="lower"><collision><origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.6"/></geometry></collision></link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="lower"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="lower"/><child link="tip"/><origin xyz="0.6 0 0"/></joint>
</robot>"""

KINDS = """<robot name="kinds">
  <link name="base"/>
  <link name="slider"/>
  <link name="turner"/>
  <link name="tilted"/>
  <link name="default_axis"/>
  <link name="leader_finger"/>
  <link name="follower_finger"/>
  <joint name="lift" type="prismatic"><parent link="base"/><child link="slider"/>
    <origin xyz="0 0 1"/><axis xyz="0 0 2"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="roll" type="continuous"><parent link="slider"/><child link="turner"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="bolt" type="fixed"><parent link="turner"/><child link="tilted"/>
    <origin xyz="1 0 0" rpy="0.3 0.2 0.1"/></joint>
  <joint name="around_x" type="revolute"><parent link="tilted"/><child link="default_axis"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="finger" type="prismatic"><parent link="base"/><child link="leader_finger"/>
    <origin xyz="0 0.01 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
  <joint name="finger_mimic" type="prismatic"><parent link="base"/><child link="follower_finger"/>
    <origin xyz="0 -0.012 0"/><axis xyz="0 1 0"/><limit lower="-0.038" upper="0.002" effort="1" velocity="1"/>
    <mimic joint="finger" multiplier="-1" offset="0.002"/></joint>
</robot>"""


class HandWorked(unittest.TestCase):
    def test_planar_two_link_arm(self):
        # shoulder 30 degrees, elbow 60: the elbow at (cos 30, sin 30), the tip 0.6 further
        # at 90 degrees from x.
        r = run_oracle(PLANAR, {"shoulder": math.pi / 6, "elbow": math.pi / 3})
        c30, s30 = math.cos(math.pi / 6), math.sin(math.pi / 6)
        xyz, rot = pose(r, "lower")
        numpy.testing.assert_allclose(xyz, [c30, s30, 0], atol=1e-12)
        numpy.testing.assert_allclose(rot, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-12)
        xyz, _ = pose(r, "tip")
        numpy.testing.assert_allclose(xyz, [c30, s30 + 0.6, 0], atol=1e-12)
        # The box's centre is half-way along the upper arm, the cylinder's 0.3 along the
        # lower arm; the cylinder's axis (its z, turned onto the link's x) points along +y.
        box = next(c for c in r["collisions"] if c["link"] == "upper")
        numpy.testing.assert_allclose(box["pose"][:3], [0.5 * c30, 0.5 * s30, 0], atol=1e-12)
        self.assertEqual(box["geometry"], ["box", 1.0, 0.1, 0.1])
        cylinder = next(c for c in r["collisions"] if c["link"] == "lower")
        numpy.testing.assert_allclose(cylinder["pose"][:3], [c30, s30 + 0.3, 0], atol=1e-12)
        axis = numpy.array(cylinder["pose"][3:]).reshape(3, 3)[:, 2]
        numpy.testing.assert_allclose(axis, [0, 1, 0], atol=1e-12)
        self.assertEqual(cylinder["geometry"], ["cylinder", 0.05, 0.6])

    def test_every_joint_kind(self):
        r = run_oracle(KINDS, {"lift": 0.25, "roll": math.pi / 2, "around_x": 0.5,
                               "finger": 0.03})
        # The prismatic axis (0 0 2) is normalised: 0.25 along z, not 0.5.
        numpy.testing.assert_allclose(pose(r, "slider")[0], [0, 0, 1.25], atol=1e-12)
        # The continuous joint turns the fixed joint's offset (1 0 0) onto +y.
        xyz, rot_tilted = pose(r, "tilted")
        numpy.testing.assert_allclose(xyz, [0, 1, 1.25], atol=1e-12)
        # rpy = (0.3, 0.2, 0.1) is Rz(0.1) Ry(0.2) Rx(0.3), after the turn Rz(pi/2).
        def rx(a): return numpy.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
        def ry(a): return numpy.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])
        def rz(a): return numpy.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
        numpy.testing.assert_allclose(rot_tilted, rz(math.pi / 2) @ rz(0.1) @ ry(0.2) @ rx(0.3),
                                      atol=1e-12)
        # No <axis>: about x of the joint frame.
        numpy.testing.assert_allclose(pose(r, "default_axis")[1], rot_tilted @ rx(0.5), atol=1e-12)
        # Mimic: -1 * 0.03 + 0.002 = -0.028, from -0.012: the follower at y = -0.04, as far
        # out as the leader (0.01 + 0.03).
        numpy.testing.assert_allclose(pose(r, "leader_finger")[0], [0, 0.04, 0], atol=1e-12)
        numpy.testing.assert_allclose(pose(r, "follower_finger")[0], [0, -0.04, 0], atol=1e-12)
        values = {j["name"]: j["value"] for j in r["joints"]}
        self.assertAlmostEqual(values["finger_mimic"], -0.028, places=12)
        limits = {j["name"]: j["limits"] for j in r["joints"]}
        self.assertIsNone(limits["roll"])
        self.assertEqual(limits["lift"], [0.0, 0.5])

    def test_root_pose(self):
        # The root 1 m up x and turned 90 degrees about z: the elbow at shoulder 0 is at (1, 1, 0).
        r = run_oracle(PLANAR, {}, "--root-pose", "1", "0", "0", "0", "0",
                       str(math.sin(math.pi / 4)), str(math.cos(math.pi / 4)))
        numpy.testing.assert_allclose(pose(r, "lower")[0], [1, 1, 0], atol=1e-12)

    def test_errors(self):
        self.assertIn("no joint 'nope'", run_oracle(PLANAR, {"nope": 1}, expect_status=2))
        self.assertIn("mimics finger", run_oracle(KINDS, {"finger": 0.01, "finger_mimic": 0.01},
                                                   expect_status=2))
        # A mimic joint named with its leader's value for it is accepted.
        run_oracle(KINDS, {"finger": 0.01, "finger_mimic": -0.008})
        self.assertIn("line 1", run_oracle("<robot><link", {}, expect_status=2))

    def test_text_output(self):  # the program itself, as tests run it
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as f:
            f.write(PLANAR)
        try:
            out = subprocess.run([sys.executable, ORACLE, f.name, '{"elbow": 1}'],
                                 capture_output=True, text=True, check=True).stdout.splitlines()
        finally:
            os.unlink(f.name)
        self.assertEqual(out[0].split(), ["joint", "shoulder", "revolute", "0.0", "-3.0", "3.0"])
        self.assertEqual(out[1].split()[:2], ["joint", "elbow"])
        tip = next(line.split() for line in out if line.startswith("link tip "))
        self.assertEqual(len(tip), 14)
        numpy.testing.assert_allclose([float(v) for v in tip[2:5]],
                                      [1 + 0.6 * math.cos(1), 0.6 * math.sin(1), 0], atol=1e-12)


def modified_dh(a, d, alpha, theta):
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    return numpy.array([[ct, -st, 0, a], [st * ca, ct * ca, -sa, -d * sa],
                        [st * sa, ct * sa, ca, d * ca], [0, 0, 0, 1]])


# Franka's published modified DH parameters of the Panda: (a, d, alpha) per joint, then the
# flange (panda_link8) 0.107 along the last z.
PANDA_DH = [(0, 0.333, 0), (0, 0, -math.pi / 2), (0, 0.316, math.pi / 2),
            (0.0825, 0, math.pi / 2), (-0.0825, 0.384, -math.pi / 2), (0, 0, math.pi / 2),
            (0.088, 0, math.pi / 2)]


class Panda(unittest.TestCase):
    def setUp(self):
        if not PANDA_URDF or not os.path.exists(PANDA_URDF):
            self.skipTest("no Panda URDF given")

    def test_ready_flange(self):
        ready = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
        r = run_oracle(PANDA_URDF, {f"panda_joint{i + 1}": q for i, q in enumerate(ready)})
        xyz, rot = pose(r, "panda_link8")
        # Franka's "ready" pose: the flange 0.307 m ahead, 0.590 m up, pointing down.
        numpy.testing.assert_allclose(xyz, [0.307, 0, 0.5903], atol=5e-4)
        numpy.testing.assert_allclose(rot[:, 2], [0, 0, -1], atol=2e-3)

    def test_against_denavit_hartenberg(self):
        rng = numpy.random.RandomState(20)
        states = [list(rng.uniform(-2.5, 2.5, 7)) for _ in range(20)]
        reports = run_oracle(PANDA_URDF, [{f"panda_joint{i + 1}": q for i, q in enumerate(s)}
                                          for s in states])
        for state, r in zip(states, reports):
            t = numpy.eye(4)
            for i, ((a, d, alpha), q) in enumerate(zip(PANDA_DH, state)):
                t = t @ modified_dh(a, d, alpha, q)
                xyz, rot = pose(r, f"panda_link{i + 1}")
                numpy.testing.assert_allclose(xyz, t[:3, 3], atol=1e-9)
                numpy.testing.assert_allclose(rot, t[:3, :3], atol=1e-9)
            t = t @ modified_dh(0, 0.107, 0, 0)
            numpy.testing.assert_allclose(pose(r, "panda_link8")[0], t[:3, 3], atol=1e-9)


if __name__ == "__main__":
    if len(sys.argv) > 1:
        PANDA_URDF = sys.argv.pop(1)
    unittest.main()
