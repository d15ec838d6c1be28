"""Finding an object just put down in a fresh depth frame, to check where it landed (PutIt's placement check).

A plate or bowl held by its rim hangs from the fingers and tips over as it is set down, landing several
centimetres from where it was aimed (docs/BENCHMARKS.md). The executor therefore looks again after letting go:
the placed object is the depth blob near the target whose size matches the object it held."""
from __future__ import annotations

from typing import Any, Dict, Optional, Sequence

import cv2
import numpy as np

from ..geometry import Intrinsics
from .estimate import ObjectEstimate, estimate
from .failures import GoalError
from .segmentation import segment_with_surroundings
from .round_footprint import complete_round


def search_box(target: np.ndarray, radius: float, height: float, K: Intrinsics, T_base_cam: np.ndarray,
               width: int, rows: int) -> Optional[tuple]:
    """The image box (x1, y1, x2, y2) that holds a square of half-side `radius` round `target` on the table, up to
    `height`; None if none of it is in front of the camera or inside the image."""
    g = np.array([[dx, dy, dz] for dx in (-radius, radius) for dy in (-radius, radius) for dz in (0.0, height)])
    pts = g + [target[0], target[1], 0.0]
    T = np.linalg.inv(T_base_cam)
    pc = pts @ T[:3, :3].T + T[:3, 3]
    pc = pc[pc[:, 2] > 1e-3]
    if not len(pc):
        return None
    u, v = K.fx * pc[:, 0] / pc[:, 2] + K.cx, K.fy * pc[:, 1] / pc[:, 2] + K.cy
    x1, y1 = int(max(0, np.floor(u.min()))), int(max(0, np.floor(v.min())))
    x2, y2 = int(min(width, np.ceil(u.max()))), int(min(rows, np.ceil(v.max())))
    return (x1, y1, x2, y2) if x2 > x1 and y2 > y1 else None


def find_placed(depth: np.ndarray, K: Intrinsics, T_base_cam: np.ndarray, target: np.ndarray, size: float,
                cfg: Dict[str, Any], robot: Sequence[tuple] = ()) -> Optional[ObjectEstimate]:
    """The estimate of the object of footprint width `size` (m) that was just put down near `target` (base frame),
    or None if no blob within `place_check_radius` of the target is that wide (within place_check_size_tolerance).
    Blobs are the depth-edge components of the search box (grasp.segment_with_surroundings), widest match first."""
    radius = float(cfg["place_check_radius"]) + size / 2
    box = search_box(target, radius, float(cfg["place_check_height"]), K, T_base_cam, depth.shape[1], depth.shape[0])
    if box is None:
        return None
    tol = float(cfg["place_check_size_tolerance"])
    best, best_err = None, tol
    mask = np.zeros(depth.shape, bool)  # pixels of blobs already tried
    for _ in range(int(cfg["place_check_blobs"])):
        try:
            pts, _ = segment_with_surroundings(np.where(mask, np.nan, depth), K, box, T_base_cam, cfg, robot, 0)
        except GoalError:
            break
        mask |= _pixels(pts, K, T_base_cam, depth.shape)
        est = estimate(pts, int(cfg["extent_trim_points"]))
        est = complete_round(pts, est, T_base_cam[:2, 3], cfg) or est
        if float(max(est.extents[:2])) > size * (1 + tol):  # one blob with a neighbour it touches: find its disc
            est = _disc_in(pts, size, cfg) or est
        err = abs(float(max(est.extents[:2])) - size) / max(size, 1e-6)
        near = np.hypot(*(est.centroid[:2] - target[:2])) <= radius
        if near and err < best_err:
            best, best_err = est, err
    return best


def _disc_in(pts: np.ndarray, size: float, cfg: Dict[str, Any]) -> Optional[ObjectEstimate]:
    """A round object of diameter `size` inside a wider blob (a plate lying against a box): the disc of that size
    whose top-view cells are most filled with the blob's points, if at least place_check_disc_fill of them are and
    at least place_check_disc_free of a ring just outside it is empty.
    Filled cells, not point counts, because a nearer or taller neighbour has denser points."""
    cell = float(cfg["place_check_cell"])
    lo = pts[:, :2].min(axis=0) - size
    ij = np.floor((pts[:, :2] - lo) / cell).astype(int)
    grid = np.zeros(tuple(ij.max(axis=0) + int(size / cell) + 2), np.float32)
    grid[ij[:, 0], ij[:, 1]] = 1.0
    k = int(round(size / 2 / cell))
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    disc = ((xx ** 2 + yy ** 2) <= k * k).astype(np.float32)
    fill = cv2.filter2D(grid, -1, disc / disc.sum(), borderType=cv2.BORDER_CONSTANT)
    best = float(fill.max())
    if best < float(cfg["place_check_disc_fill"]):
        return None
    at = np.argwhere(fill >= best - 1e-3).mean(axis=0)  # ties: the middle of the best spots
    # the object's own edge: most of a ring just outside the disc must be empty (a disc inside a larger flat object
    # is filled all round)
    r2 = k + 2
    yy2, xx2 = np.mgrid[-r2:r2 + 1, -r2:r2 + 1]
    ring = (((xx2 ** 2 + yy2 ** 2) <= r2 * r2) & ((xx2 ** 2 + yy2 ** 2) > (k + 0.5) ** 2)).astype(np.float32)
    i, j = int(round(at[0])), int(round(at[1]))
    pad = np.pad(grid, r2)
    around = float((pad[i:i + 2 * r2 + 1, j:j + 2 * r2 + 1] * ring).sum() / ring.sum())
    if 1.0 - around < float(cfg["place_check_disc_free"]):
        return None
    centre = lo + (at + 0.5) * cell
    inside = np.hypot(*(pts[:, :2] - centre).T) <= size / 2
    est = estimate(pts[inside], int(cfg["extent_trim_points"]))
    est.centroid[:2] = centre
    est.extents[:2] = size
    return est


def _pixels(pts: np.ndarray, K: Intrinsics, T_base_cam: np.ndarray, shape) -> np.ndarray:
    """Image mask of base-frame points (dilated by a pixel, so that a blob's own border goes with it)."""
    T = np.linalg.inv(T_base_cam)
    pc = pts @ T[:3, :3].T + T[:3, 3]
    u = np.clip(np.round(K.fx * pc[:, 0] / pc[:, 2] + K.cx).astype(int), 0, shape[1] - 1)
    v = np.clip(np.round(K.fy * pc[:, 1] / pc[:, 2] + K.cy).astype(int), 0, shape[0] - 1)
    m = np.zeros(shape, np.uint8)
    m[v, u] = 1
    return cv2.dilate(m, np.ones((3, 3), np.uint8)).astype(bool)
