"""Ordered grasp candidates for an object estimate: side, upright pads, tip pinch, fingertips or rim, each with its
hand pre-shape, the straight lines in and out, and the hand's floor above the table."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional

import numpy as np

from . import urdf_gen as U
from .estimate import ObjectEstimate, is_round
from .failures import TooLarge
from .lean_out import leaned_out
from .hand import depth_limit, pad_below_tcp, pad_open_angle, pad_shape, palm_low, preshape_angle, tip_drop, \
    tip_inner, hand_span, finger_face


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
    tip_angle: float = 0.0   # finger-tip joint angle held through the grasp (rad; > 0 curls the pads in upright)
    tcp_floor: Optional[float] = None  # lowest TCP height that keeps this hand shape's fingertips off the table (m)
    close_proximal: Optional[float] = None  # proximal angle commanded to close (None: finger_closed)
    close_tip: Optional[float] = None       # tip angle commanded to close (None: the tips hold tip_angle)

    def rotation(self) -> np.ndarray:
        z, y = self.approach, self.closing
        return np.stack([np.cross(y, z), y, z], axis=1)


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
    """Closing directions to try, clearest of neighbours first: across the narrow side, or any way round a round
    object."""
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
    lim = top + U.TIP_LEN / 2 - float(cfg["pad_min_overlap"])  # higher, the pads would not cover enough of it
    r = float(max(est.extents[:2])) / 2
    for tilt in cfg["top_tilts"]:
        for yaw in yaws:
            closing = np.array([math.cos(yaw), math.sin(yaw), 0.0])
            a = tilted(down, closing, radial, float(tilt))
            p = pc - a * below
            # a tall object (a bottle) would meet the palm before the pads reach its widest part: the pads go higher
            low = palm_low(p, a, pc, r)
            if low is not None and low < top + float(cfg["palm_clearance"]):
                p = p + [0.0, 0.0, top + float(cfg["palm_clearance"]) - low]
                if p[2] + a[2] * below > lim:
                    continue
            out.append(Grasp("pad", p, a, closing, p - a * pre, p + lift, width, q_open, tip, floor))
    return out


def _tip_pinch_grasps(est: ObjectEstimate, width: float, minor_yaw: float, down: np.ndarray, radial: np.ndarray,
                      lift: np.ndarray, pre: float, cfg: Dict[str, Any]) -> List[Grasp]:
    """Objects too wide for upright pads (bowls, small plates, big books): the hand fully open, the knuckles above the
    object's top, and only the tip links swing in to pinch its outer wall just below the rim, nearly upright (a
    straight finger would lean out ~35 degrees there and squeeze the rim out downwards). [] if even that cannot span
    it."""
    if est.top < float(cfg["tip_pinch_min_height"]):
        return []  # a plate's rim leaves the tip ends no wall to press on: the rim grasp below
    hw = width / 2
    q = float(cfg["finger_open"])
    margin = float(cfg["tip_pinch_margin"])
    n = 12

    taus = np.linspace(0.0, 1.6, 161)
    inner = tip_inner(q, n)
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
        # a level hand reaches low only about as far out as the object: nearer the robot it is often out of reach, so
        # the grasp is come down to from above the object's top, the open fingers either side of it, or else
        # straight in from nearer the robot
        above = np.array([p[0], p[1], float(est.top) + float(cfg["side_drop_height"])])
        for start in (above, p - radial * float(cfg["side_standoff"])):
            side.append(Grasp("side", p, radial.copy(), closing, start, p + lift, float(min(est.extents[:2]))))
    if h >= float(cfg["side_grasp_min_height"]):  # tall objects: the side grasp first
        return _top_candidates(est, cfg, side, c, down, lift, floor, pre, h, radial)
    # shorter ones: a side grasp is the last resort (for far ones, which a top-down hand cannot reach)
    return (_top_candidates(est, cfg, out, c, down, lift, floor, pre, h, radial)
            + _far_pads(est, cfg, down, radial, lift, pre) + side)


def _far_pads(est: ObjectEstimate, cfg: Dict[str, Any], down: np.ndarray, radial: np.ndarray, lift: np.ndarray,
              pre: float) -> List[Grasp]:
    """Far objects: pads closing across the radial direction, so that the hand can lean away from the robot (seen
    from behind the robot, a round object's unseen far half makes its narrow side look radial)."""
    c = est.centroid
    if math.hypot(c[0], c[1]) < float(cfg["far_reach"]) or not cfg["pad_grasps"]:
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
    pads = _pad_grasps(est, width, minor_yaw, down, radial, lift, pre, cfg) if cfg["pad_grasps"] else []
    if not pads and round_ and cfg["pad_grasps"] \
            and est.extents[0] >= float(cfg["minor_pad_ratio"]) * max(float(est.extents[1]), 1e-6):
        # too wide for the pads along its long side, but clearly longer than wide (a large teddy bear, not a bowl
        # whose far half is unseen): the pads across its short side
        pads = _pad_grasps(est, float(est.extents[1]), minor_yaw, down, radial, lift, pre, cfg,
                           [minor_yaw, minor_yaw + math.pi])
    if pads:
        return out + pads
    wide = (_tip_pinch_grasps(est, width, minor_yaw, down, radial, lift, pre, cfg)
            if cfg["tip_pinch_grasps"] else [])
    if wide:
        return out + wide
    width = float(est.extents[1])
    depth = min(float(cfg["grasp_depth"]), depth_limit(width / 2), h - 0.008)
    # a round object this wide (a plate) is too wide for fingertips closing across it: they would meet a low edge
    # 7 cm from the TCP with nothing upright to press on; its rim is gripped instead
    rim_only = (float(est.extents[0]) >= float(cfg["rim_round_width"])
                and est.extents[0] <= float(cfg["rim_round_ratio"]) * max(est.extents[1], 1e-6))
    if width <= float(cfg["max_grasp_width"]) and (depth > 0.004 or h < floor) and not rim_only:
        z = max(est.top - max(depth, 0.0), floor)
        if h < float(cfg["low_object_height"]):  # low objects: fingertips meet them just above half height
            z = max(z, 0.55 * h + tip_drop(width / 2))
        p = np.array([c[0], c[1], z])
        opening = preshape_angle(width / 2, est.top - z, float(cfg["preshape_margin"]))
        yaws = _clear_yaws(est, minor_yaw, width, opening, z, cfg)
        for tilt in cfg["top_tilts"]:
            for yaw in yaws:
                closing = np.array([math.cos(yaw), math.sin(yaw), 0.0])
                out.append(Grasp("top", p, tilted(down, closing, radial, float(tilt)), closing,
                                 p - tilted(down, closing, radial, float(tilt)) * pre, p + lift, width, opening))
        if math.hypot(c[0], c[1]) >= float(cfg["far_reach"]):  # far: the whole hand leaned out (robot/lean_out.py)
            out += leaned_out([Grasp("top", p, down, np.array([math.cos(y), math.sin(y), 0.0]), p - down * pre,
                                     p + lift, width, opening) for y in yaws], radial, est.top, cfg)
    if out and out[-1].kind == "top":
        return out
    r = float(max(est.extents[:2])) / 2
    z = max(est.top - float(cfg["rim_depth"]), floor)
    for a in cfg["rim_angles"]:  # round the rim from the side nearest the robot (a wide plate near the base: far side)
        u = -np.array([math.cos(a) * radial[0] - math.sin(a) * radial[1],
                       math.sin(a) * radial[0] + math.cos(a) * radial[1], 0.0])
        rim = np.array([c[0], c[1], 0.0]) + u * (r - float(cfg["rim_inset"]))
        p = np.array([rim[0], rim[1], z])
        out.append(Grasp("rim", p, down, -u, p + [0, 0, pre], p + lift, 2 * float(cfg["rim_inset"])))
    return out
