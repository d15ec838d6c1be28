"""Pinhole camera maths shared by the simulator, grounding and the robot: intrinsics, look-at pose, projection and
back-projection (numpy only; no simulator, no ROS)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Sequence, Tuple

import numpy as np


@dataclass
class Intrinsics:
    """A pinhole camera: image size and focal lengths / principal point (pixels)."""
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    def as_dict(self) -> Dict[str, float]:
        return {"fx": self.fx, "fy": self.fy, "cx": self.cx, "cy": self.cy, "width": self.width, "height": self.height}

    def K(self) -> np.ndarray:
        return np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1.0]])


def look_at(eye: Sequence[float], target: Sequence[float],
            up: Sequence[float] = (0, 0, 1)) -> Tuple[np.ndarray, np.ndarray]:
    """(R, t) of an optical frame (z forward, x right, y down) at `eye` looking at `target`, in the parent frame."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, np.asarray(up, float))
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1), eye


def project(points_cam: np.ndarray, K: Intrinsics) -> np.ndarray:
    """Optical-frame points (N, 3) to pixel coordinates (N, 2)."""
    p = np.asarray(points_cam, float)
    return np.stack([K.fx * p[:, 0] / p[:, 2] + K.cx, K.fy * p[:, 1] / p[:, 2] + K.cy], axis=1)


def world_to_cam(points: np.ndarray, R: np.ndarray, t: np.ndarray) -> np.ndarray:
    return (np.asarray(points, float) - t) @ R


def backproject(depth: np.ndarray, K: Intrinsics, mask, origin: Tuple[int, int] = (0, 0)) -> np.ndarray:
    """Optical-frame 3-D points of the pixels in `mask` with valid depth. `depth` (and `mask`) may be a window of
    the image whose first pixel is at (row, column) = origin."""
    v, u = np.nonzero(mask & np.isfinite(depth) & (depth > 0))
    z = depth[v, u]
    v, u = v + origin[0], u + origin[1]
    return np.stack([(u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z], axis=1)


def segment_sq_distances(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N,) squared distance from each of `points` (N, 3) to the segment a-b (m^2)."""
    d = b - a
    t = np.clip(((points - a) @ d) / max(float(d @ d), 1e-12), 0.0, 1.0)
    off = points - (a + t[:, None] * d)
    return np.einsum("ij,ij->i", off, off)
