"""Greys out the table around an object in its crop, from depth: what lies on the table plane is background.

The plane is fitted to the crop's outer ring (mostly table, by the crop's context margin) and refitted on its
inliers, so a neighbour reaching into the ring does not tilt it. Pixels at least `min_height_m` nearer the camera
than the plane are the object (dilated by a pixel to keep its outline); pixels without depth are kept. A crop
whose ring has too little depth, or whose object would be under 1 % of the crop, is left as it is.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Optional, Tuple

import cv2
import numpy as np

RING_PX = 6            # width of the outer ring the table plane is fitted to (pixels of the crop)
MIN_RING_POINTS = 40   # fewer valid ring pixels than this: no plane, no mask
INLIER_M = 0.01        # refit the plane on ring pixels within this of the first fit (m)
MIN_OBJECT_SHARE = 0.01  # a mask keeping less than this share of the crop is not used
GREY = 128             # value of masked-out pixels (the crops' padding grey)


def _planes(A: np.ndarray, outer: np.ndarray, w: np.ndarray, sel: np.ndarray) -> np.ndarray:
    """Least-squares (a, b, c) of w = a u + b v + c per crop, over that crop's selected ring points: A (R, 3) the ring's
    (u, v, 1) and `outer` its rows' outer products (R, 9), w (N, R), sel (N, R) bool -> (N, 3). By the 3x3 normal
    equations, all crops in one solve (an SVD per crop costs more); points on one line (a ring cut by the image edge)
    make them singular: then that crop's SVD minimum-norm answer."""
    m = sel.astype(np.float64)
    AtA = (m @ outer).reshape(-1, 3, 3)  # sum over the selected points of (u, v, 1)(u, v, 1)^T, one product
    Atw = (m * w) @ A
    singular = np.abs(np.linalg.det(AtA)) < 1e-9 * np.maximum(np.abs(AtA).max((1, 2)), 1.0) ** 3
    out = np.zeros((len(w), 3))
    ok = ~singular
    if ok.any():  # (an empty batch has nothing to solve)
        out[ok] = np.linalg.solve(AtA[ok], Atw[ok][..., None])[..., 0]
    for n in np.flatnonzero(singular):
        out[n] = np.linalg.lstsq(A[sel[n]], w[n, sel[n]], rcond=None)[0]
    return out


def _outer(A: np.ndarray) -> np.ndarray:
    """(R, 9): each row's outer product with itself, flattened (the normal equations' terms per point)."""
    return (A[:, :, None] * A[:, None, :]).reshape(len(A), 9)


@lru_cache(maxsize=4)
def _layout(S: int) -> Tuple[np.ndarray, np.ndarray, np.ndarray, Tuple[np.ndarray, np.ndarray]]:
    """The outer ring's pixel indices (v, u) of an S x S crop, its least-squares design (u, v, 1) and that design's
    outer products (_outer), and the pixel columns u (1, S) and rows v (S, 1): the same for every crop of a size, so
    made once (read-only)."""
    ring = np.zeros((S, S), bool)
    ring[:RING_PX], ring[-RING_PX:], ring[:, :RING_PX], ring[:, -RING_PX:] = True, True, True, True
    vv, uu = np.nonzero(ring)
    A = np.column_stack([uu, vv, np.ones(len(uu))]).astype(np.float64)
    grid = (np.arange(S, dtype=np.float64)[None, :], np.arange(S, dtype=np.float64)[:, None])  # u (1, S), v (S, 1)
    for a in (vv, uu, A, *grid, outer := _outer(A)):
        a.setflags(write=False)
    return np.stack([vv, uu]), A, outer, grid


def foregrounds(depths: np.ndarray, min_height_m: float) -> np.ndarray:
    """(N, S, S) bool: the object's pixels in each crop's depth window (N, S, S) (0 or non-finite = no reading), all
    crops at once; a crop with no mask (too few ring readings, or too small an object) is all True."""
    depths = np.asarray(depths, np.float32)
    N, S = depths.shape[:2]
    if N == 0:
        return np.ones(depths.shape, bool)
    valid = np.isfinite(depths) & (depths > 0)
    (rv, ru), A, outer, grid = _layout(S)
    sel = valid[:, rv, ru]
    has = sel.sum(1) >= MIN_RING_POINTS
    z = np.where(sel, depths[:, rv, ru], 1.0).astype(np.float64)
    # a plane's inverse depth is linear in image coordinates
    coef = np.zeros((N, 3))
    coef[has] = _planes(A, outer, 1.0 / z[has], sel[has])
    inl = sel & (np.abs(1.0 / np.maximum(coef @ A.T, 1e-6) - z) < INLIER_M)
    refit = has & (inl.sum(1) >= MIN_RING_POINTS)
    if refit.any():
        coef[refit] = _planes(A, outer, 1.0 / z[refit], inl[refit])
    u, v = grid
    plane = 1.0 / np.maximum(coef[:, 0, None, None] * u + coef[:, 1, None, None] * v + coef[:, 2, None, None], 1e-6)
    with np.errstate(invalid="ignore"):
        fg = ~valid | (plane - depths >= min_height_m)
    fg = _dilate(fg)
    has &= (fg & valid).sum((1, 2)) >= MIN_OBJECT_SHARE * S * S
    fg[~has] = True
    return fg


def _dilate(m: np.ndarray) -> np.ndarray:
    """3x3 binary dilation of each (S, S) plane of m (N, S, S); outside the crop counts as False."""
    p = np.pad(m, ((0, 0), (1, 1), (1, 1)))
    rows = p[:, :-2] | p[:, 1:-1] | p[:, 2:]
    return rows[:, :, :-2] | rows[:, :, 1:-1] | rows[:, :, 2:]


def foreground(depth: np.ndarray, min_height_m: float) -> Optional[np.ndarray]:
    """(S, S) bool: pixels of the object in one crop's depth window; None = no mask (foregrounds)."""
    d = np.asarray(depth, np.float32)[None]
    fg = foregrounds(d, min_height_m)[0]
    return None if fg.all() else fg


def apply_all(crops: np.ndarray, depths: np.ndarray, min_height_m: float) -> np.ndarray:
    """The crops (N, S, S, 3) uint8 with their backgrounds grey (written into `crops`), where a mask is found."""
    N, S = crops.shape[:2]
    if N:  # as one (N * S, S) image: OpenCV's masked copy is several times faster than numpy's masked assignment
        back = (~foregrounds(depths, min_height_m)).astype(np.uint8).reshape(N * S, S)
        crops = cv2.copyTo(np.full((N * S, S, 3), GREY, np.uint8), back, crops.reshape(N * S, S, 3)).reshape(N, S, S, 3)
    return crops


def apply(crop: np.ndarray, depth: np.ndarray, min_height_m: float) -> np.ndarray:
    """The crop (S, S, 3) uint8 with its background grey, or unchanged where no mask is found."""
    return apply_all(crop[None].copy(), np.asarray(depth)[None], min_height_m)[0]
