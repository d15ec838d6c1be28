"""The MICO hand's finger geometry from its joint angles (urdf_gen's link sizes): the fingers' inner faces, the gap
between the tips, where a held object sits, and the finger shapes that grasps pre-shape and close to."""
from __future__ import annotations

import functools
import math
from typing import Any, Dict, Optional

import numpy as np

from . import urdf_gen as U


PALM_RADIUS = U.RADII["mico_link_6"]
PALM_BEHIND_TCP = U.TCP_Z - U.EE_JOINT[0][2] - U.HAND_LEN  # the palm's flat end lies this far behind the TCP (m)


def palm_low(tcp: np.ndarray, approach: np.ndarray, centre: np.ndarray, radius: float) -> Optional[float]:
    """Height of the lowest point of the palm's flat end that lies within `radius` of `centre` (xy) seen from above,
    the TCP at `tcp` and the hand's approach axis `approach` (unit); None if none of it does (the palm passes beside
    the object)."""
    z = np.asarray(approach, float)
    x = np.cross(z, [0.0, 0.0, 1.0]) if abs(z[2]) < 0.999 else np.array([1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    c = np.asarray(tcp, float) - z * PALM_BEHIND_TCP
    pts = c + PALM_RADIUS * (_DISC[:, :1] * x + _DISC[:, 1:] * y)
    inside = np.hypot(pts[:, 0] - centre[0], pts[:, 1] - centre[1]) <= radius
    return float(pts[inside, 2].min()) if inside.any() else None


_DISC = np.array([[0.0, 0.0]] + [[f * math.cos(a), f * math.sin(a)] for f in (0.5, 1.0)
                                 for a in np.linspace(0, 2 * math.pi, 16, endpoint=False)])


def finger_face(q: float, tip: float, n: int = 12) -> np.ndarray:
    """(n, 2) points on the inner face of one finger in its closing plane, end-effector frame: (offset from the hand's
    centre line towards its own side, depth along the approach). q = proximal angle, tip = tip joint angle (rad)."""
    t1 = U.FINGER_OPEN_ANGLE - q          # outward lean of the proximal segment from the approach axis
    t2 = t1 - tip                         # ... and of the tip segment
    pivot = np.array([U.FINGER_PIVOT[1], U.FINGER_PIVOT[2]])
    knuckle = pivot + U.PROX_LEN * np.array([math.sin(t1), math.cos(t1)])
    end = knuckle + U.TIP_LEN * np.array([math.sin(t2), math.cos(t2)])
    s = np.linspace(0, 1, n)[:, None]
    prox = pivot + s * (knuckle - pivot) + U.FINGER_T / 2 * np.array([-math.cos(t1), math.sin(t1)])
    dist = knuckle + s * (end - knuckle) + U.FINGER_T / 2 * np.array([-math.cos(t2), math.sin(t2)])
    return np.vstack([prox, dist])


def finger_gap(q1: float, q2: float, tip1: float = 0.0, tip2: float = 0.0) -> float:
    """Smallest distance between the two finger tips' inner faces at equal depth along the approach (m; < 0 if they
    cross: nothing between them). Computed from the joint angles only, as a real gripper's driver would."""
    n = 12  # the tip segments only: the proximal links are always closer together near the palm, never the contact
    a, b = finger_face(q1, tip1, n)[n:], finger_face(q2, tip2, n)[n:]
    lo, hi = max(a[:, 1].min(), b[:, 1].min()), min(a[:, 1].max(), b[:, 1].max())
    if hi <= lo:
        return math.inf
    zs = np.linspace(lo, hi, 25)
    ia, ib = np.argsort(a[:, 1]), np.argsort(b[:, 1])
    return float(np.min(np.interp(zs, a[ia, 1], a[ia, 0]) + np.interp(zs, b[ib, 1], b[ib, 0])))


def held_offset(q1: float, q2: float, tip1: float = 0.0, tip2: float = 0.0) -> float:
    """Where the held object's centre sits along the closing axis (TCP y, + towards finger 1) from the finger angles:
    halfway between the two tip links' innermost points (m). A grasp that pushed the object off-centre shows here."""
    n = 12
    y1 = float(finger_face(q1, tip1, n)[n:, 0].min())
    y2 = float(finger_face(q2, tip2, n)[n:, 0].min())
    return (y1 - y2) / 2


def pad_shape(half_width: float) -> Optional[tuple]:
    """(proximal angle, tip angle) at which the tip segments stand parallel to the approach with their inner faces
    `half_width` from the centre line (a parallel-jaw grasp), or None if the fingers cannot span it that way."""
    s = (half_width + U.FINGER_T / 2 - U.FINGER_PIVOT[1]) / U.PROX_LEN
    if not 0.0 <= s <= math.sin(U.FINGER_OPEN_ANGLE):
        return None
    t1 = math.asin(s)
    return U.FINGER_OPEN_ANGLE - t1, t1


def pad_open_angle(half_width: float, tip: float) -> float:
    """Proximal angle that puts the knuckles (the innermost point of upright-or-outward-leaning pads) `half_width`
    from the centre line with the tips held at `tip`; 0 (fully open) if that is wider than the hand opens."""
    s = (half_width + U.FINGER_T / 2 - U.FINGER_PIVOT[1]) / U.PROX_LEN
    if s >= math.sin(U.FINGER_OPEN_ANGLE):
        return 0.0
    return float(max(0.0, U.FINGER_OPEN_ANGLE - math.asin(max(s, 0.0))))


def pad_below_tcp(q: float, tip: float) -> float:
    """How far along the approach the lowest point of the fingers lies beyond the TCP (m) at these joint angles."""
    return float(finger_face(q, tip)[:, 1].max() + U.FINGER_T / 2 - U.TCP_Z)


def depth_limit(half_width: float) -> float:
    """How far below an object's top the TCP may go before the open fingers' inner faces would land on it."""
    tilt = U.FINGER_OPEN_ANGLE
    reach = U.TCP_Z - U.FINGER_PIVOT[2]
    return reach - (half_width + 0.005 - U.FINGER_PIVOT[1] + U.FINGER_T / 2 / math.cos(tilt)) / math.tan(tilt)


def preshape_angle(half_width: float, depth: float, margin: float) -> float:
    """The largest proximal finger angle (least open hand) whose inner faces still pass `margin` outside an object of
    this half-width at `depth` below its top: a narrower hand touches fewer neighbours."""
    reach = U.TCP_Z - U.FINGER_PIVOT[2]
    for q in np.linspace(U.FINGER_OPEN_ANGLE, 0.0, 41):  # q = closing from fully open
        tilt = U.FINGER_OPEN_ANGLE - q
        if tilt <= 0.05:
            continue
        face = U.FINGER_PIVOT[1] + (reach - depth) * math.tan(tilt) - U.FINGER_T / 2 / math.cos(tilt)
        tip = U.FINGER_PIVOT[1] + (U.PROX_LEN + U.TIP_LEN) * math.sin(tilt) - U.FINGER_T / 2
        if face >= half_width + margin and tip >= half_width + margin:
            return float(q)
    return 0.0


def tip_drop(half_width: float) -> float:
    """How far below the TCP the fingertips are when they touch an object of this half-width (m)."""
    reach = U.PROX_LEN + U.TIP_LEN
    sin_t = np.clip((half_width + U.FINGER_T / 2 - U.FINGER_PIVOT[1]) / reach, -1, 1)
    return reach * math.sqrt(1 - sin_t ** 2) - (U.TCP_Z - U.FINGER_PIVOT[2])


@functools.lru_cache(maxsize=8)
def tip_inner(q: float, n: int) -> np.ndarray:
    """The tip link's inner face 3/4 of the way to its end (where a rim meets it) for tip angles 0..1.6 rad in 161
    steps, proximal at q: the same for every object, so worked out once."""
    out = np.array([float(finger_face(q, t, n)[n + 3 * n // 4, 0]) for t in np.linspace(0.0, 1.6, 161)])
    out.setflags(write=False)
    return out


def hand_span(cfg: Dict[str, Any]) -> float:
    """The widest object the fully opened tips pass round with tip_pinch_margin to spare on each side (m)."""
    return 2 * (float(tip_inner(float(cfg["finger_open"]), 12)[0]) - float(cfg["tip_pinch_margin"]))
