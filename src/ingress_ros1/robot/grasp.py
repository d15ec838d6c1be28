"""From a 2-D box and a depth frame to an object estimate (base frame), and from that to ordered grasp candidates."""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence

import cv2
import numpy as np

from ..errors import InputError
from ..geometry import Intrinsics
from . import urdf_gen as U


class GoalError(InputError):
    """A goal the arm cannot act on (bad box, no depth, NaN point, out of reach); the message says why."""


class TooLarge(GoalError):
    """An object the two-finger hand cannot hold (wider than its opening and too flat for a rim): refused untried."""


@dataclass
class ObjectEstimate:
    """An object as seen from depth, in the robot base frame (z = 0 is the table top)."""
    centroid: np.ndarray     # (3,) centre of the footprint at half height (m)
    extents: np.ndarray      # (3,) length along the major axis, width along the minor axis, height (m)
    yaw: float               # angle of the major axis in the base xy plane (rad)
    top: float               # z of the highest point (m)
    n_points: int = 0
    neighbours: Optional[np.ndarray] = None  # (N, 3) other points around it above the table, base frame
    wide_z: Optional[float] = None  # height at which the object is widest (highest such band; m)
    fill: Optional[float] = None  # share of the extents' rectangle its top-view hull covers (box ~1, disc ~0.79)


@dataclass
class Grasp:
    """A grasp: where the TCP closes, how the hand is turned, and the straight lines in and out."""
    kind: str                # "pad" | "tip pinch" | "top" | "side" | "rim"
    position: np.ndarray     # (3,) TCP at closing, base frame
    approach: np.ndarray     # (3,) unit approach direction (TCP z)
    closing: np.ndarray      # (3,) unit closing direction (TCP y)
    pregrasp: np.ndarray     # (3,) TCP before the straight approach
    lift: np.ndarray         # (3,) TCP after lifting
    width: float             # object width between the fingers (m)
    open_angle: float = 0.0  # proximal finger angle to pre-shape the hand to before the approach (rad; 0 = fully open)
    tip_angle: float = 0.0   # finger-tip joint angle held through the grasp (rad; > 0 curls the pads in to stand upright)
    tcp_floor: Optional[float] = None  # lowest TCP height that keeps this hand shape's fingertips off the table (m)
    close_proximal: Optional[float] = None  # proximal angle commanded to close (None: finger_closed)
    close_tip: Optional[float] = None       # tip angle commanded to close (None: the tips hold tip_angle)

    def rotation(self) -> np.ndarray:
        z, y = self.approach, self.closing
        return np.stack([np.cross(y, z), y, z], axis=1)


def check_box(box: Sequence[float], width: int, height: int) -> tuple:
    """The box as ints (x1, y1, x2, y2), or GoalError if it is not a non-empty box inside the image."""
    if box is None or len(box) != 4 or not all(math.isfinite(float(v)) for v in box):
        raise GoalError("the box must be 4 finite numbers x1, y1, x2, y2")
    x1, y1, x2, y2 = (int(round(float(v))) for v in box)
    if x2 <= x1 or y2 <= y1:
        raise GoalError(f"the box [{x1}, {y1}, {x2}, {y2}] is empty")
    if x1 < 0 or y1 < 0 or x2 > width or y2 > height:
        raise GoalError(f"the box [{x1}, {y1}, {x2}, {y2}] is outside the {width}x{height} image")
    return x1, y1, x2, y2


def near_segments(points: np.ndarray, segments: Sequence[tuple], radius: float) -> np.ndarray:
    """Mask of points within `radius` of any of the 3-D segments (a, b): the robot's own body in the view."""
    mask = np.zeros(points.shape[:-1], bool)
    if not points.size:
        return mask
    flat = points.reshape(-1, 3)
    lo, hi = flat.min(axis=0) - radius, flat.max(axis=0) + radius
    out = mask.reshape(-1)
    for a, b in segments:
        a, b = np.asarray(a, float), np.asarray(b, float)
        if np.any(np.maximum(a, b) < lo) or np.any(np.minimum(a, b) > hi):
            continue  # this link is nowhere near the points
        d = b - a
        t = np.clip(((flat - a) @ d) / max(d @ d, 1e-12), 0, 1)
        out |= np.einsum("ij,ij->i", flat - (a + t[:, None] * d), flat - (a + t[:, None] * d)) < radius * radius
    return out.reshape(mask.shape)


def _depth_edges(z: np.ndarray, jump: float) -> np.ndarray:
    """Pixels whose depth differs from a 4-neighbour's by more than `jump` (m)."""
    e = np.zeros(z.shape, bool)
    dy = np.abs(np.diff(z, axis=0)) > jump
    dx = np.abs(np.diff(z, axis=1)) > jump
    e[1:] |= dy
    e[:-1] |= dy
    e[:, 1:] |= dx
    e[:, :-1] |= dx
    return e


def _same_object(labels: np.ndarray, n: int, points: np.ndarray, gap: float) -> np.ndarray:
    """The largest depth-edge component plus every component that comes within `gap` of it in 3-D: the outer
    wall and the visible inside of a cup are split by the rim's depth jump but are one object."""
    sizes = np.bincount(labels.ravel(), minlength=n)[1:]
    order = 1 + np.argsort(-sizes)
    keep = labels == order[0]
    from scipy.spatial import cKDTree
    tree = cKDTree(points[keep][::2])
    for k in order[1:]:
        other = points[labels == k]
        if len(other) and np.isfinite(tree.query(other[::2], distance_upper_bound=gap)[0]).any():
            keep |= labels == k
    return keep


def segment(depth: np.ndarray, K: Intrinsics, box: Sequence[float], T_base_cam: np.ndarray,
            cfg: Dict[str, Any], robot: Sequence[tuple] = ()) -> np.ndarray:
    """Base-frame points of the object inside the box (see `segment_with_surroundings`)."""
    return segment_with_surroundings(depth, K, box, T_base_cam, cfg, robot, 0)[0]


def segment_with_surroundings(depth: np.ndarray, K: Intrinsics, box: Sequence[float], T_base_cam: np.ndarray,
                              cfg: Dict[str, Any], robot: Sequence[tuple] = (), pad: int = 0):
    """(object points, neighbour points) in the base frame. Object: inside the box, valid depth, above the table,
    not the robot's own links (`robot` = segments of its body), largest connected blob. Neighbours: every other
    point above the table within `pad` pixels of the box (what the fingers could land on)."""
    if depth is None or getattr(depth, "ndim", 0) != 2 or depth.size == 0:
        raise GoalError("no depth image came with the goal")
    x1, y1, x2, y2 = check_box(box, depth.shape[1], depth.shape[0])
    if not (np.isfinite(depth[y1:y2, x1:x2]) & (depth[y1:y2, x1:x2] > 0)).any():
        raise GoalError("the depth image has no valid depth inside the box")
    wx1, wy1 = max(0, x1 - pad), max(0, y1 - pad)
    wx2, wy2 = min(depth.shape[1], x2 + pad), min(depth.shape[0], y2 + pad)
    crop = np.asarray(depth[wy1:wy2, wx1:wx2], np.float64)
    valid = np.isfinite(crop) & (crop > 0)
    v, u = np.mgrid[wy1:wy2, wx1:wx2]
    z = np.where(valid, crop, 0.0)
    pc = np.stack([(u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z], axis=-1)
    pb_ = pc @ T_base_cam[:3, :3].T + T_base_cam[:3, 3]
    above = valid & (pb_[..., 2] > float(cfg["table_band"]))
    if len(robot):
        above[above] = ~near_segments(pb_[above], robot, float(cfg["self_filter_radius"]))
    inbox = (u >= x1) & (u < x2) & (v >= y1) & (v < y2)
    obj = above & inbox & ~_depth_edges(z, float(cfg["depth_edge"]))  # edges split objects touching in the image
    n, labels = cv2.connectedComponents(obj.astype(np.uint8), connectivity=8)
    if n <= 1:
        raise GoalError("there is no object above the table inside the box")
    keep = _same_object(labels, n, pb_, float(cfg["segment_merge_gap"]))
    if keep.sum() < int(cfg["segment_min_points"]):
        raise GoalError(f"only {int(keep.sum())} object pixels inside the box: too few to grasp")
    near = cv2.dilate(keep.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)  # the object's own rim
    return pb_[keep], pb_[above & ~near]


def _trimmed(v: np.ndarray, k: int) -> tuple:
    """(k-th smallest, k-th largest) of v (k capped so that small point sets keep most of their spread)."""
    k = int(min(max(k, 0), max(len(v) // 50, 0)))
    s = np.partition(v, [k, len(v) - 1 - k])
    return float(s[k]), float(s[len(v) - 1 - k])


def estimate(points: np.ndarray, trim: int = 3, rect_ratio: float = 0.0) -> ObjectEstimate:
    """Footprint centre, extents and major-axis yaw from the points' xy spread (PCA; `trim` points dropped at each
    end), top from the highest points. Where the smallest rectangle round the footprint is under `rect_ratio` of the
    PCA-aligned one, its sides give the axes: a large book seen nearer on one side has its points denser there,
    which turned the PCA axes by up to 30 degrees and read it 22 x 17 cm instead of 19 x 14."""
    xy = points[:, :2]
    mean = xy.mean(axis=0)
    w, vecs = np.linalg.eigh(np.cov((xy - mean).T) + 1e-12 * np.eye(2))
    major = vecs[:, int(np.argmax(w))]
    minor = np.array([-major[1], major[0]])
    a, b = (xy - mean) @ major, (xy - mean) @ minor
    # trimmed extremes: the 1st/99th percentiles of a round footprint's points lie ~4 % of its radius inside its
    # edge (a 14 cm bowl measured 12.7 cm); a fixed count of points per side only drops stray edge pixels
    lo_a, hi_a = _trimmed(a, trim)
    lo_b, hi_b = _trimmed(b, trim)
    if rect_ratio > 0 and len(xy) >= 3:
        corners = cv2.boxPoints(cv2.minAreaRect((xy - mean).astype(np.float32)))
        e1, e2 = corners[1] - corners[0], corners[2] - corners[1]
        l1, l2 = float(np.linalg.norm(e1)), float(np.linalg.norm(e2))
        if l1 * l2 < rect_ratio * (hi_a - lo_a) * (hi_b - lo_b) and min(l1, l2) > 0:
            major = (e1 / l1 if l1 >= l2 else e2 / l2).astype(float)
            minor = np.array([-major[1], major[0]])
            a, b = (xy - mean) @ major, (xy - mean) @ minor
            lo_a, hi_a = _trimmed(a, trim)
            lo_b, hi_b = _trimmed(b, trim)
    top = float(np.percentile(points[:, 2], 99.5))
    c = mean + major * (lo_a + hi_a) / 2 + minor * (lo_b + hi_b) / 2
    hull = cv2.convexHull(np.stack([a, b], axis=1).astype(np.float32))
    fill = float(cv2.contourArea(hull)) / max((hi_a - lo_a) * (hi_b - lo_b), 1e-9)
    return ObjectEstimate(np.array([c[0], c[1], top / 2]), np.array([hi_a - lo_a, hi_b - lo_b, top]),
                          float(math.atan2(major[1], major[0])), top, len(points), wide_z=_widest_height(points, a, top),
                          fill=fill)


def is_round(est: ObjectEstimate, cfg: Dict[str, Any]) -> bool:
    """May be gripped from any side, its far half unseen: a footprint at most round_ratio elongated, unless it is a
    flat box (a book, whose 1.36 ratio reads 1.3 at times: across its long side it is too wide for the pads)."""
    if est.extents[0] > float(cfg["round_ratio"]) * max(est.extents[1], 1e-6):
        return False
    flat_box = est.top < float(cfg["flat_box_height"]) and (est.fill or 0.0) >= float(cfg["box_fill"])
    return not flat_box


def _widest_height(points: np.ndarray, along: np.ndarray, top: float, band: float = 0.005) -> float:
    """The highest height band whose spread along the major axis is within 5 % of the widest band's: where pads
    should press (the equator of a ball, the top of a can, the rim of a bowl)."""
    z = points[:, 2]
    edges = np.arange(0.0, top + band, band)
    widths = []
    for lo in edges:
        sel = (z >= lo) & (z < lo + band)
        if sel.sum() >= 8:
            p = np.percentile(along[sel], [2, 98])
            widths.append((float(p[1] - p[0]), lo + band / 2))
    if not widths:
        return top / 2
    w_max = max(w for w, _ in widths)
    return max(zb for w, zb in widths if w >= 0.95 * w_max)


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


def _depth_limit(half_width: float) -> float:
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


def _tip_drop(half_width: float) -> float:
    """How far below the TCP the fingertips are when they touch an object of this half-width (m)."""
    reach = U.PROX_LEN + U.TIP_LEN
    sin_t = np.clip((half_width + U.FINGER_T / 2 - U.FINGER_PIVOT[1]) / reach, -1, 1)
    return reach * math.sqrt(1 - sin_t ** 2) - (U.TCP_Z - U.FINGER_PIVOT[2])


def tilted(down: np.ndarray, closing: np.ndarray, radial: np.ndarray, tilt: float) -> np.ndarray:
    """The approach `down` leaned by `tilt` about the closing axis, away from the robot (for far objects)."""
    side = np.cross(closing, down)
    if side @ radial < 0:
        side = -side
    return math.cos(tilt) * down + math.sin(tilt) * side


def finger_zone_hits(est: ObjectEstimate, closing: np.ndarray, width: float, open_angle: float, tcp_z: float) -> int:
    """Neighbour points where the pre-shaped fingers would come down (beside the object along `closing`)."""
    if est.neighbours is None or not len(est.neighbours):
        return 0
    tilt = U.FINGER_OPEN_ANGLE - open_angle
    reach = U.FINGER_PIVOT[1] + (U.PROX_LEN + U.TIP_LEN) * math.sin(tilt) + U.FINGER_T
    d = est.neighbours[:, :2] - est.centroid[:2]
    along = np.abs(d @ closing[:2])
    across = np.abs(d @ np.array([-closing[1], closing[0]]))
    low = est.neighbours[:, 2] > tcp_z - (U.PROX_LEN + U.TIP_LEN)  # anything the fingertips could reach
    hit = (along > width / 2) & (along < reach + 0.01) & (across < U.FINGER_W / 2 + 0.012) & low
    return int(hit.sum())


def _clear_yaws(est: ObjectEstimate, minor_yaw: float, width: float, opening: float, z: float,
                cfg: Dict[str, Any]) -> List[float]:
    """Closing directions to try, clearest of neighbours first: across the narrow side, or any way round a round object."""
    ext = est.extents
    round_ = is_round(est, cfg)
    steps = [k * math.pi / 6 for k in range(6)] if round_ else [0.0]
    scored = []
    for k, off in enumerate(steps):
        yaw = minor_yaw + off
        closing = np.array([math.cos(yaw), math.sin(yaw), 0.0])
        w = width if off == 0.0 else float(ext[0])
        scored.append((finger_zone_hits(est, closing, w, opening, z), k, yaw))
    scored.sort()
    out = []
    for hits, _, yaw in scored[:2]:
        out += [yaw, yaw + math.pi]
    return out


def _pad_grasps(est: ObjectEstimate, width: float, minor_yaw: float, down: np.ndarray, radial: np.ndarray,
                lift: np.ndarray, pre: float, cfg: Dict[str, Any], yaws: Optional[List[float]] = None) -> List[Grasp]:
    """Top grasps with the finger tips curled in so that they stand upright at the object's width: a parallel-jaw
    pinch with flat pads, centred on the height where the object is widest. [] if the width is outside what the
    pads can span (thin objects: fingertips; wide ones: open fingers)."""
    hw = width / 2
    shape = pad_shape(hw)
    if shape is None:
        return []
    qc, tip = shape
    q_open = pad_open_angle(hw + float(cfg["preshape_margin"]), tip)
    # the fingers' lowest point over the closing sweep (open -> a little past contact) sets the TCP's floor
    sweep = np.linspace(q_open, min(qc + float(cfg["pad_sweep_slack"]), float(cfg["finger_closed"])), 8)
    floor = float(cfg["finger_table_clearance"]) + max(pad_below_tcp(q, tip) for q in sweep)
    k = U.FINGER_PIVOT[2] + U.PROX_LEN * math.cos(tip)  # knuckle depth along the approach at contact
    below = k + U.TIP_LEN / 2 - U.TCP_Z                  # pad centre lies this far beyond the TCP
    top = est.top
    zc = float(est.wide_z if est.wide_z is not None else top / 2)
    zc = min(zc, top + U.TIP_LEN / 2 - float(cfg["pad_min_overlap"]))  # the pad covers the object's top part
    zc = max(zc, floor - below)                                       # ... but the fingers stay off the table
    pc = np.array([est.centroid[0], est.centroid[1], zc])
    yaws = _clear_yaws(est, minor_yaw, width, q_open, zc, cfg) if yaws is None else yaws
    out = []
    for tilt in cfg["top_tilts"]:
        for yaw in yaws:
            closing = np.array([math.cos(yaw), math.sin(yaw), 0.0])
            a = tilted(down, closing, radial, float(tilt))
            p = pc - a * below
            out.append(Grasp("pad", p, a, closing, p - a * pre, p + lift, width, q_open, tip, floor))
    return out


@functools.lru_cache(maxsize=8)
def _tip_inner(q: float, n: int) -> np.ndarray:
    """The tip link's inner face 3/4 of the way to its end (where a rim meets it) for tip angles 0..1.6 rad in 161
    steps, proximal at q: the same for every object, so worked out once."""
    out = np.array([float(finger_face(q, t, n)[n + 3 * n // 4, 0]) for t in np.linspace(0.0, 1.6, 161)])
    out.setflags(write=False)
    return out


def _tip_pinch_grasps(est: ObjectEstimate, width: float, minor_yaw: float, down: np.ndarray, radial: np.ndarray,
                      lift: np.ndarray, pre: float, cfg: Dict[str, Any]) -> List[Grasp]:
    """Objects too wide for upright pads (bowls, small plates, big books): the hand fully open, the knuckles above the
    object's top, and only the tip links swing in to pinch its outer wall just below the rim, nearly upright (a
    straight finger would lean out ~35 degrees there and squeeze the rim out downwards). [] if even that cannot span it."""
    if est.top < float(cfg["tip_pinch_min_height"]):
        return []  # a plate's rim leaves the tip ends no wall to press on: the rim grasp below
    hw = width / 2
    q = float(cfg["finger_open"])
    margin = float(cfg["tip_pinch_margin"])
    n = 12

    taus = np.linspace(0.0, 1.6, 161)
    inner = _tip_inner(q, n)
    if inner[0] < hw + margin:
        return []  # the hand cannot open wide enough
    tip_open = float(taus[np.flatnonzero(inner >= hw + margin)[-1]])
    hits = np.flatnonzero(inner <= hw)
    if not len(hits):
        return []
    tip_c = float(taus[hits[0]])
    if tip_c - tip_open < 0.05:
        return []
    sweep = np.linspace(tip_open, min(tip_c + float(cfg["pad_sweep_slack"]), 2.0), 8)
    floor = float(cfg["finger_table_clearance"]) + max(pad_below_tcp(q, t) for t in sweep)
    end_depth = float(finger_face(q, tip_c, n)[-1, 1] - U.TCP_Z)  # tip end beyond the TCP at contact
    z_end = max(est.top - float(cfg["tip_pinch_depth"]), float(cfg["finger_table_clearance"]) + U.FINGER_T)
    z = max(z_end + end_depth, floor)
    pc = np.array([est.centroid[0], est.centroid[1], z])
    yaws = _clear_yaws(est, minor_yaw, width, q, z, cfg)
    out = []
    for tilt in cfg["top_tilts"]:
        for yaw in yaws:
            closing = np.array([math.cos(yaw), math.sin(yaw), 0.0])
            a = tilted(down, closing, radial, float(tilt))
            p = pc.copy()
            out.append(Grasp("tip pinch", p, a, closing, p - a * pre, p + lift, width, q, tip_open, floor,
                             close_proximal=q, close_tip=min(tip_c + float(cfg["tip_pinch_squeeze"]), 2.0)))
    return out


def radial_of(c: np.ndarray) -> np.ndarray:
    """Unit horizontal direction from the robot base to `c`."""
    r = np.array([c[0], c[1], 0.0])
    return r / max(float(np.linalg.norm(r)), 1e-9)


def hand_span(cfg: Dict[str, Any]) -> float:
    """The widest object the fully opened tips pass round with tip_pinch_margin to spare on each side (m)."""
    return 2 * (float(_tip_inner(float(cfg["finger_open"]), 12)[0]) - float(cfg["tip_pinch_margin"]))


def check_size(est: ObjectEstimate, cfg: Dict[str, Any]) -> None:
    """TooLarge if the object's narrow side is wider than the open hand spans and it has no rim to pinch (a round
    plate or bowl is held by its rim whatever its width)."""
    w, span = float(est.extents[1]), hand_span(cfg)
    if w > span and not is_round(est, cfg):
        raise TooLarge(f"the object is {100 * w:.1f} cm across its narrow side: wider than the {100 * span:.1f} cm "
                       "the open hand spans, with no rim to pinch; not tried")


def candidates(est: ObjectEstimate, cfg: Dict[str, Any]) -> List[Grasp]:
    """Grasps to try, best first: a side grasp for tall objects, then top-down: upright pads, a tip pinch for wide
    objects, fingertips for thin ones, else a rim grasp; a side grasp last for objects of medium height. TooLarge for
    objects the hand cannot take."""
    check_size(est, cfg)
    out: List[Grasp] = []
    c = est.centroid
    down = np.array([0.0, 0.0, -1.0])
    # lift up and back towards the robot: far objects stay in reach, and the object clears its neighbours
    lift = np.array([0.0, 0.0, float(cfg["lift_height"])]) - radial_of(c) * float(cfg["lift_back"])
    floor = float(cfg["min_tcp_height"])
    pre = float(cfg["pregrasp_height"])
    h = float(est.extents[2])
    radial = np.array([c[0], c[1], 0.0])
    radial /= max(np.linalg.norm(radial), 1e-9)
    side: List[Grasp] = []
    if h >= float(cfg["side_grasp_fallback_height"]):
        p = np.array([c[0], c[1], max(h * float(cfg["side_grasp_height_ratio"]), floor + 0.03)])
        closing = np.array([-radial[1], radial[0], 0.0])
        side.append(Grasp("side", p, radial.copy(), closing, p - radial * float(cfg["side_standoff"]), p + lift,
                          float(min(est.extents[:2]))))
    if h >= float(cfg["side_grasp_min_height"]):  # tall objects: the side grasp first
        return _top_candidates(est, cfg, side, c, down, lift, floor, pre, h, radial)
    # shorter ones: a side grasp is the last resort (for far ones, which a top-down hand cannot reach)
    return _top_candidates(est, cfg, out, c, down, lift, floor, pre, h, radial) + _far_pads(est, cfg, down, radial, lift, pre) + side


def _far_pads(est: ObjectEstimate, cfg: Dict[str, Any], down: np.ndarray, radial: np.ndarray, lift: np.ndarray,
              pre: float) -> List[Grasp]:
    """Far objects: pads closing across the radial direction, so that the hand can lean away from the robot (seen
    from behind the robot, a round object's unseen far half makes its narrow side look radial)."""
    c = est.centroid
    if math.hypot(c[0], c[1]) < float(cfg["far_reach"]) or not cfg.get("pad_grasps", True):
        return []
    yaw = math.atan2(radial[1], radial[0]) + math.pi / 2
    return _pad_grasps(est, float(est.extents[0]), yaw, down, radial, lift, pre, cfg, [yaw, yaw + math.pi])


def _top_candidates(est: ObjectEstimate, cfg: Dict[str, Any], out: List[Grasp], c: np.ndarray, down: np.ndarray,
                    lift: np.ndarray, floor: float, pre: float, h: float, radial: np.ndarray) -> List[Grasp]:
    """The top-down candidates after `out` (pads, tip pinch, fingertips, or a rim grasp for wide objects)."""
    minor_yaw = est.yaw + math.pi / 2
    width = float(est.extents[1])
    round_ = is_round(est, cfg)
    if round_:  # the far side of a round object is unseen: its across-view spread (the major axis) is the better width
        width = float(est.extents[0])
    pads = _pad_grasps(est, width, minor_yaw, down, radial, lift, pre, cfg) if cfg.get("pad_grasps", True) else []
    if pads:
        return out + pads
    wide = _tip_pinch_grasps(est, width, minor_yaw, down, radial, lift, pre, cfg) if cfg.get("tip_pinch_grasps", True) else []
    if wide:
        return out + wide
    width = float(est.extents[1])
    depth = min(float(cfg["grasp_depth"]), _depth_limit(width / 2), h - 0.008)
    # a round object this wide (a plate) is too wide for fingertips closing across it: they would meet a low edge
    # 7 cm from the TCP with nothing upright to press on; its rim is gripped instead
    rim_only = (float(est.extents[0]) >= float(cfg["rim_round_width"])
                and est.extents[0] <= float(cfg["rim_round_ratio"]) * max(est.extents[1], 1e-6))
    if width <= float(cfg["max_grasp_width"]) and (depth > 0.004 or h < floor) and not rim_only:
        z = max(est.top - max(depth, 0.0), floor)
        if h < float(cfg["low_object_height"]):  # low objects: fingertips meet them just above half height
            z = max(z, 0.55 * h + _tip_drop(width / 2))
        p = np.array([c[0], c[1], z])
        opening = preshape_angle(width / 2, est.top - z, float(cfg["preshape_margin"]))
        yaws = _clear_yaws(est, minor_yaw, width, opening, z, cfg)
        for tilt in cfg["top_tilts"]:
            for yaw in yaws:
                closing = np.array([math.cos(yaw), math.sin(yaw), 0.0])
                out.append(Grasp("top", p, tilted(down, closing, radial, float(tilt)), closing,
                                 p - tilted(down, closing, radial, float(tilt)) * pre, p + lift, width, opening))
    if out and out[-1].kind == "top":
        return out
    r = float(max(est.extents[:2])) / 2
    z = max(est.top - float(cfg["rim_depth"]), floor)
    for a in cfg["rim_angles"]:  # round the rim from the side nearest the robot (a wide plate near the base: its far side)
        u = -np.array([math.cos(a) * radial[0] - math.sin(a) * radial[1], math.sin(a) * radial[0] + math.cos(a) * radial[1], 0.0])
        rim = np.array([c[0], c[1], 0.0]) + u * (r - float(cfg["rim_inset"]))
        p = np.array([rim[0], rim[1], z])
        out.append(Grasp("rim", p, down, -u, p + [0, 0, pre], p + lift, 2 * float(cfg["rim_inset"])))
    return out
