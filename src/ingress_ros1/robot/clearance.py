"""Clearance from the other objects seen round the target: the arm's link axes, along a planned move, against the
depth points the perception kept as the target's neighbours.

Only what the camera saw round the box is known, so this is a check on the move planned, not a planner: a
candidate that fails it is dropped and the next one tried. A side grasp's pre-grasp lies low beside a tall object
and its wrist comes down over whatever stands between the robot and it (docs/experiments/mico.md).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from ..geometry import segment_sq_distances
from .chain import CHAIN
from .failures import BlockedByObject
from . import urdf_gen as U
from .hand import finger_face
from .trajectory import Trajectory

SEGMENTS = ((1, 2), (2, 3), (3, 4), (4, 5), (5, 6), (6, 7))  # link_2 .. link_6, end effector, TCP (chain frames)
STRIDE = 5  # every 5th point of a 100 Hz trajectory: the links move at most 4 cm between two checked ones


def check_clear(trajs: Sequence[Trajectory], points: np.ndarray, radius: float, finger_radius: float,
                finger_angle: float, tip_angle: float, table_band: float) -> None:
    """Raises BlockedByObject if any link axis of the arm comes within `radius`, or a finger's centre line (at
    proximal angle `finger_angle`, tips at `tip_angle`) within `finger_radius`, of a point higher than `table_band`
    above the table, at any checked point of `trajs`."""
    pts = np.asarray(points, float).reshape(-1, 3)
    pts = pts[pts[:, 2] > table_band]
    if not len(pts):
        return
    face = finger_face(finger_angle, tip_angle)  # inner face: (offset from the hand's centre line, depth), EE frame
    mid = face[:, 0] + U.FINGER_T / 2  # the finger's own centre line, half its thickness outside that face
    ends = [np.array([0.0, side * mid[k], face[k, 1], 1.0]) for side in (1, -1) for k in (0, -1)]
    lo, hi = pts.min(axis=0) - radius, pts.max(axis=0) + radius
    for traj in trajs:
        F = CHAIN.frames(np.r_[traj.q[::STRIDE, :6], traj.q[-1:, :6]])
        segs = [(F[:, i, :3, 3], F[:, j, :3, 3], radius) for i, j in SEGMENTS]
        fingers = [F[:, 6] @ e for e in ends]
        segs += [(fingers[0][:, :3], fingers[1][:, :3], finger_radius),
                 (fingers[2][:, :3], fingers[3][:, :3], finger_radius)]
        for a, b, r in segs:
            # segments whose bounding box misses the points' box cannot come near them
            near = np.all((np.minimum(a, b) <= hi) & (np.maximum(a, b) >= lo), axis=1)
            for k in np.flatnonzero(near):
                d = float(np.sqrt(segment_sq_distances(pts, a[k], b[k]).min()))
                if d < r:
                    raise BlockedByObject(f"the arm would pass {100 * d:.1f} cm from an object beside the target "
                                          f"(less than {100 * r:.1f} cm)")
