"""An object's pose and size estimated from its depth points: footprint centre, extents, yaw, top, the height where
it is widest, and whether it may be gripped from any side (round)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, Optional

import cv2
import numpy as np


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
                          float(math.atan2(major[1], major[0])), top, len(points),
                          wide_z=_widest_height(points, a, top), fill=fill)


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
