"""Writes urdf/mico.urdf from Kinova's published m1n6s200 joint table: plain cylinders, limits, masses, 2-finger hand.

Run `python -m ingress_ros1.robot.urdf_gen urdf/mico.urdf`; a unit test checks the committed file matches this output.
"""
from __future__ import annotations

import math
import sys
from typing import List, Sequence, Tuple

import numpy as np

PI = math.pi
# (name, parent, child, xyz, rpy, type, lower, upper): Kinova's published m1n6s200 joint origins.
ARM_JOINTS = [
    ("mico_joint_1", "mico_base", "mico_link_1", (0, 0, 0.15675), (0, PI, 0), "continuous", None, None),
    ("mico_joint_2", "mico_link_1", "mico_link_2", (0, 0.0016, -0.11875), (-PI / 2, 0, PI), "revolute", 0.873, 5.411),
    ("mico_joint_3", "mico_link_2", "mico_link_3", (0, -0.290, 0), (0, PI, 0), "revolute", 0.611, 5.672),
    ("mico_joint_4", "mico_link_3", "mico_link_4", (0, 0.1231, -0.0086), (-PI / 2, 0, PI), "continuous", None, None),
    ("mico_joint_5", "mico_link_4", "mico_link_5", (0, -0.03703, -0.06414), (PI / 3, 0, PI), "continuous", None, None),
    ("mico_joint_6", "mico_link_5", "mico_link_6", (0, -0.03703, -0.06414), (PI / 3, 0, PI), "continuous", None, None),
]
EE_JOINT = ((0, 0, -0.16), (PI, 0, PI / 2))  # link 6 -> end effector (fixed)
MASSES = {"mico_base": 0.468, "mico_link_1": 0.748, "mico_link_2": 0.441, "mico_link_3": 0.441,
          "mico_link_4": 0.179, "mico_link_5": 0.179, "mico_link_6": 0.363}
RADII = {"mico_base": 0.042, "mico_link_1": 0.040, "mico_link_2": 0.035, "mico_link_3": 0.032,
         "mico_link_4": 0.030, "mico_link_5": 0.030, "mico_link_6": 0.035}
# Hand, in the end-effector frame (z = approach, out of the palm; y = closing direction).
FINGER_PIVOT = (0.0, 0.027, -0.045)   # proximal joint of finger 1 (finger 2 mirrored in y)
FINGER_OPEN_ANGLE = 1.0               # outward tilt of a finger at joint angle 0 (rad)
PROX_LEN, TIP_LEN = 0.05, 0.04        # finger segment lengths (m)
FINGER_W, FINGER_T = 0.022, 0.010     # finger width (x) and thickness (y) (m)
FINGER_MAX, TIP_MAX = 1.51, 2.0       # upper limits of the proximal and tip finger joints (lower: 0) (rad)
TCP_Z = 0.02                          # tool centre point between the fingers, along the approach axis (m)
HAND_LEN = 0.105                      # palm cylinder length from the link-6 origin (m)


def _rpy_z_to(v: Sequence[float]) -> Tuple[float, float, float]:
    """rpy (URDF convention) of a frame whose z axis points along v."""
    v = np.asarray(v, float) / np.linalg.norm(v)
    pitch = math.atan2(math.hypot(v[0], v[1]), v[2])
    yaw = math.atan2(v[1], v[0])
    # R = Rz(yaw) Ry(pitch) maps z to (sin p cos y, sin p sin y, cos p)
    return 0.0, pitch, yaw


def _f(xs: Sequence[float]) -> str:
    return " ".join(f"{x:.6g}" for x in xs)


def _inertial(mass: float, r: float, length: float, xyz: Sequence[float], rpy: Sequence[float]) -> str:
    ixx = mass * (3 * r * r + length * length) / 12
    izz = mass * r * r / 2
    return (f'    <inertial><origin xyz="{_f(xyz)}" rpy="{_f(rpy)}"/><mass value="{mass}"/>'
            f'<inertia ixx="{ixx:.3e}" ixy="0" ixz="0" iyy="{ixx:.3e}" iyz="0" izz="{izz:.3e}"/></inertial>\n')


def _cyl_link(name: str, seg: Sequence[float], r: float, mass: float, rgba: str) -> str:
    seg = np.asarray(seg, float)
    length = float(np.linalg.norm(seg))
    xyz, rpy = seg / 2, _rpy_z_to(seg)
    geo = (f'<origin xyz="{_f(xyz)}" rpy="{_f(rpy)}"/>'
           f'<geometry><cylinder radius="{r}" length="{length:.6g}"/></geometry>')
    return (f'  <link name="{name}">\n{_inertial(mass, r, length, xyz, rpy)}'
            f'    <visual>{geo}<material name="{rgba}"/></visual>\n    <collision>{geo}</collision>\n  </link>\n')


def _box_link(name: str, length: float, mass: float) -> str:
    xyz = (0, 0, length / 2)
    geo = f'<origin xyz="{_f(xyz)}" rpy="0 0 0"/><geometry><box size="{FINGER_W} {FINGER_T} {length}"/></geometry>'
    return (f'  <link name="{name}">\n{_inertial(mass, FINGER_T, length, xyz, (0, 0, 0))}'
            f'    <visual>{geo}<material name="finger"/></visual>\n    <collision>{geo}</collision>\n  </link>\n')


def _joint(name: str, parent: str, child: str, xyz, rpy, jtype: str, lo=None, hi=None, axis="0 0 1",
           effort=30.0, vel=1.0) -> str:
    s = f'  <joint name="{name}" type="{jtype}">\n    <parent link="{parent}"/><child link="{child}"/>\n'
    s += f'    <origin xyz="{_f(xyz)}" rpy="{_f(rpy)}"/>\n'
    if jtype != "fixed":
        s += f'    <axis xyz="{axis}"/>\n'
        lim = f'lower="{lo}" upper="{hi}" ' if lo is not None else ""
        s += f'    <limit {lim}effort="{effort}" velocity="{vel}"/>\n'
    return s + "  </joint>\n"


def _virtual_link(name: str) -> str:
    """A frame-only link; a tiny inertial keeps pybullet from giving it its default 1 kg."""
    return (f'  <link name="{name}"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/>'
            f'<inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial></link>\n')


def build() -> str:
    """The URDF text."""
    out: List[str] = ['<?xml version="1.0"?>\n',
                      "<!-- Generated by ingress_ros1.robot.urdf_gen from Kinova's m1n6s200 kinematic table. -->\n",
                      '<robot name="mico">\n',
                      '  <material name="arm"><color rgba="0.15 0.15 0.17 1"/></material>\n',
                      '  <material name="finger"><color rgba="0.6 0.6 0.62 1"/></material>\n']
    segs = {j[1]: j[3] for j in ARM_JOINTS}
    segs["mico_link_6"] = (0, 0, -HAND_LEN)
    for link in MASSES:
        out.append(_cyl_link(link, segs[link], RADII[link], MASSES[link], "arm"))
    for name, parent, child, xyz, rpy, jtype, lo, hi in ARM_JOINTS:
        effort = 40.0 if name[-1] in "123" else 20.0
        out.append(_joint(name, parent, child, xyz, rpy, jtype, lo, hi, effort=effort))
    out.append(_virtual_link("mico_end_effector"))
    out.append(_joint("mico_joint_end_effector", "mico_link_6", "mico_end_effector", EE_JOINT[0], EE_JOINT[1], "fixed"))
    out.append(_virtual_link("mico_tcp"))
    out.append(_joint("mico_joint_tcp", "mico_end_effector", "mico_tcp", (0, 0, TCP_Z), (0, 0, 0), "fixed"))
    for i, sign, yaw in ((1, 1, 0.0), (2, -1, PI)):
        px, py, pz = FINGER_PIVOT
        prox, tip = f"mico_link_finger_{i}", f"mico_link_finger_tip_{i}"
        out.append(_box_link(prox, PROX_LEN, 0.01))
        out.append(_box_link(tip, TIP_LEN, 0.01))
        out.append(_joint(f"mico_joint_finger_{i}", "mico_end_effector", prox, (px, sign * py, pz),
                          (-FINGER_OPEN_ANGLE, 0, yaw), "revolute", 0.0, FINGER_MAX, axis="1 0 0", effort=2.0, vel=1.0))
        out.append(_joint(f"mico_joint_finger_tip_{i}", prox, tip, (0, 0, PROX_LEN), (0, 0, 0), "revolute", 0.0,
                          TIP_MAX, axis="1 0 0", effort=2.0, vel=1.0))
    out.append("</robot>\n")
    return "".join(out)


if __name__ == "__main__":
    path = sys.argv[1] if len(sys.argv) > 1 else "urdf/mico.urdf"
    with open(path, "w") as f:
        f.write(build())
