"""From a 2-D box and a depth frame to the object's 3-D points in the robot base frame (and the points around it),
with the table, the robot's own links and neighbours across depth edges cut away."""
from __future__ import annotations

import math
from typing import Any, Dict, Sequence

import cv2
import numpy as np

from ..geometry import Intrinsics, segment_sq_distances
from .failures import GoalError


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
        out |= segment_sq_distances(flat, a, b) < radius * radius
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
