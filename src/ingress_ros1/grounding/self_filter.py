"""Robot self-filter for the camera's depth: points near the robot's own links are not objects on the table.

The arm is often in view (resting beside the table, pointing, holding what it picked); without this its links
become object proposals ("the big plate"). The links come as 3-D segments in the camera frame (from tf)."""
from __future__ import annotations

from typing import Sequence, Tuple

import numpy as np

from ..geometry import Intrinsics

Segment = Tuple[np.ndarray, np.ndarray]


def robot_pixels(depth: np.ndarray, K: Intrinsics, segments: Sequence[Segment], radius: float) -> np.ndarray:
    """Mask of the pixels whose back-projected point lies within `radius` (m) of any segment (camera frame)."""
    valid = np.isfinite(depth) & (depth > 0)
    v, u = np.nonzero(valid)
    z = depth[v, u].astype(np.float64)
    pts = np.stack([(u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z], 1)
    near = np.zeros(len(pts), bool)
    for a, b in segments:
        a, b = np.asarray(a, float), np.asarray(b, float)
        lo, hi = np.minimum(a, b) - radius, np.maximum(a, b) + radius
        idx = np.nonzero(np.all((pts >= lo) & (pts <= hi), axis=1))[0]  # only points in the segment's box
        p, d = pts[idx], b - a
        t = np.clip(((p - a) @ d) / max(float(d @ d), 1e-12), 0.0, 1.0)
        r = p - (a + t[:, None] * d)
        near[idx[np.einsum("ij,ij->i", r, r) < radius * radius]] = True
    mask = np.zeros(depth.shape, bool)
    mask[v[near], u[near]] = True
    return mask


def remove_robot(depth: np.ndarray, K: Intrinsics, segments: Sequence[Segment], radius: float) -> np.ndarray:
    """A copy of the depth with the robot's pixels set to 0 (no reading), so proposals and 3-D points skip them."""
    out = np.array(depth, np.float32, copy=True)
    if len(segments):
        out[robot_pixels(out, K, segments, radius)] = 0.0
    return out
