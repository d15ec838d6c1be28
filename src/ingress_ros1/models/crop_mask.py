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


def _plane(A: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Least-squares (a, b, c) of w = a u + b v + c, by the 3x3 normal equations (an SVD per crop costs more);
    points on one line (a ring cut by the image edge) make them singular: then the SVD's minimum-norm answer."""
    try:
        return np.linalg.solve(A.T @ A, A.T @ w)
    except np.linalg.LinAlgError:
        return np.linalg.lstsq(A, w, rcond=None)[0]


@lru_cache(maxsize=4)
def _layout(S: int) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The outer-ring mask and the pixel grid (v, u) of an S x S crop: the same for every crop of a size, so made
    once (read-only)."""
    ring = np.zeros((S, S), bool)
    ring[:RING_PX], ring[-RING_PX:], ring[:, :RING_PX], ring[:, -RING_PX:] = True, True, True, True
    gv, gu = np.mgrid[0:S, 0:S]
    for a in (ring, gv, gu):
        a.setflags(write=False)
    return ring, gv, gu


def foreground(depth: np.ndarray, min_height_m: float) -> Optional[np.ndarray]:
    """(S, S) bool: pixels of the object in a crop's depth window (0 or non-finite = no reading); None = no mask."""
    S = depth.shape[0]
    valid = np.isfinite(depth) & (depth > 0)
    ring, gv, gu = _layout(S)
    vv, uu = np.nonzero(ring & valid)
    if len(uu) < MIN_RING_POINTS:
        return None
    # a plane's inverse depth is linear in image coordinates
    A = np.column_stack([uu, vv, np.ones(len(uu))]).astype(np.float64)
    z = depth[vv, uu].astype(np.float64)
    coef = _plane(A, 1.0 / z)
    inl = np.abs(1.0 / np.maximum(A @ coef, 1e-6) - z) < INLIER_M
    if inl.sum() >= MIN_RING_POINTS:
        coef = _plane(A[inl], 1.0 / z[inl])
    plane = 1.0 / np.maximum(coef[0] * gu + coef[1] * gv + coef[2], 1e-6)
    with np.errstate(invalid="ignore"):
        fg = ~valid | (plane - depth >= min_height_m)
    fg = cv2.dilate(fg.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    if (fg & valid).sum() < MIN_OBJECT_SHARE * S * S:
        return None
    return fg


def apply(crop: np.ndarray, depth: np.ndarray, min_height_m: float) -> np.ndarray:
    """The crop (S, S, 3) uint8 with its background grey, or unchanged where no mask is found."""
    fg = foreground(depth, min_height_m)
    if fg is None:
        return crop
    out = crop.copy()
    out[~fg] = GREY
    return out
