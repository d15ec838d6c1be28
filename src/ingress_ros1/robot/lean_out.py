"""Far top grasps leaned out from the robot about the horizontal axis across the line of reach.

A top grasp tilts about its own closing axis (grasp.tilted), which leans the hand away from the robot only when the
fingers close across the line of reach. An object lying side-on (a banana, a marker, its long axis across that
line) is pinched along the line of reach, so that tilt leans the hand sideways and a top-down hand does not reach
past about 0.5 m. These candidates turn the whole hand, closing axis included, about the horizontal axis across
the line of reach: the outer finger rises and the inner one comes lower, which a round section (a banana, a marker
on its side) still meets on a line through its axis.
"""
from __future__ import annotations

import math
from typing import Any, Dict, List

import numpy as np
from scipy.spatial.transform import Rotation

from . import urdf_gen as U
from .hand import finger_face, tip_drop

SWEEP = 0.8  # the fingers' lowest point is taken over this much closing past the pre-shape (rad)


def lowest_below_tcp(q: float, lean: float) -> float:
    """How far below the TCP the fingers' lowest point lies, proximal angle q, tips straight, the hand and its
    closing axis leaned by `lean` (m)."""
    f = finger_face(q, 0.0)
    depth = f[:, 1] + U.FINGER_T / 2 - U.TCP_Z
    return float(np.max(f[:, 0] * math.sin(lean) + depth * math.cos(lean)))


def leaned_out(tops: List, radial: np.ndarray, top: float, cfg: Dict[str, Any]) -> List:
    """Copies of the untilted top grasps in `tops`, leaned out by each of cfg lean_out_tilts, each with the TCP
    floor that keeps its lower finger finger_table_clearance above the table (raised to it if lower). Dropped where
    that raise puts the fingertips' meeting point more than half a finger's thickness above the object's `top`:
    they would close over it (a marker lying flat)."""
    from .grasp import Grasp
    axis = np.cross([0.0, 0.0, 1.0], radial)  # horizontal, across the line of reach
    out = []
    for lean in cfg["lean_out_tilts"]:
        R = Rotation.from_rotvec(-float(lean) * axis).as_matrix()  # turns "down" away from the robot
        for g in tops:
            approach, closing = R @ np.array([0.0, 0.0, -1.0]), R @ g.closing
            qs = np.linspace(g.open_angle, min(g.open_angle + SWEEP, float(cfg["finger_closed"])), 6)
            floor = float(cfg["finger_table_clearance"]) + max(lowest_below_tcp(q, float(lean)) for q in qs)
            p = g.position.copy()
            p[2] = max(p[2], floor)
            if p[2] + approach[2] * tip_drop(g.width / 2) > top + U.FINGER_T / 2:
                continue
            out.append(Grasp("top", p, approach, closing, p - approach * float(cfg["pregrasp_height"]),
                             p + (g.lift - g.position), g.width, g.open_angle, 0.0, floor))
    return out
