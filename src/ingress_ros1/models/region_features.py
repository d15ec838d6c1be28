"""Per-region network inputs: a square RGB crop (with context margin) and a geometry vector (box, metric size)."""
from __future__ import annotations

from typing import Optional, Sequence

import cv2
import numpy as np

from . import crop_mask

CROP = 64          # crop side in pixels fed to the CNN
MARGIN = 0.15      # context margin around the box, as a share of its larger side
GEOM_DIM = 8
GEOM_METRIC_WIDTH, GEOM_METRIC_HEIGHT = 6, 7  # geometry's columns of the box's width and height at its depth (dm)


def crops(rgb: np.ndarray, boxes: np.ndarray, size: int = CROP, depth: Optional[np.ndarray] = None,
          mask_height_m: float = 0.0) -> np.ndarray:
    """(N, size, size, 3) uint8 square crops centred on each box, padded with grey outside the image.

    With depth and mask_height_m > 0 the table around each object is greyed (crop_mask.py), so the encoder sees
    the object and not the table's colour, texture or light."""
    masking = depth is not None and mask_height_m > 0
    depth32 = np.asarray(depth, np.float32) if masking else None  # once, not per box
    H, W = rgb.shape[:2]
    out = np.empty((len(boxes), size, size, 3), np.uint8)
    windows = np.empty((len(boxes), size, size), np.float32) if masking else None
    for i, (x1, y1, x2, y2) in enumerate(np.asarray(boxes, float)):
        side = max(x2 - x1, y2 - y1) * (1 + 2 * MARGIN) + 2
        cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
        # affine map from the square window to the crop; out-of-image pixels become grey
        s = size / side
        M = np.array([[s, 0, size / 2 - s * cx], [0, s, size / 2 - s * cy]], np.float32)
        out[i] = cv2.warpAffine(rgb, M, (size, size), flags=cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=(crop_mask.GREY,) * 3)
        if masking:
            windows[i] = cv2.warpAffine(depth32, M, (size, size), flags=cv2.INTER_NEAREST,
                                        borderMode=cv2.BORDER_CONSTANT, borderValue=0.0)
    return crop_mask.apply_all(out, windows, mask_height_m) if masking else out


def geometry(boxes: np.ndarray, width: int, height: int, depth: Optional[np.ndarray] = None,
             fx: Optional[float] = None, fy: Optional[float] = None) -> np.ndarray:
    """(N, GEOM_DIM): normalised box, area, and (with depth) median distance and metric width/height + a flag."""
    b = np.asarray(boxes, np.float32).reshape(-1, 4)
    g = np.zeros((len(b), GEOM_DIM), np.float32)
    g[:, 0] = b[:, 0] / width
    g[:, 1] = b[:, 1] / height
    g[:, 2] = b[:, 2] / width
    g[:, 3] = b[:, 3] / height
    g[:, 4] = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1]) / (width * height) * 10
    if depth is not None and fx and fy:
        for i, (x1, y1, x2, y2) in enumerate(b.astype(int)):
            z = depth[max(y1, 0):max(y2, y1 + 1), max(x1, 0):max(x2, x1 + 1)]
            z = z[np.isfinite(z) & (z > 0)]
            if len(z):
                d = float(np.median(z))
                g[i, 5] = d
                g[i, GEOM_METRIC_WIDTH] = (x2 - x1) * d / fx * 10  # metric width (dm)
                g[i, GEOM_METRIC_HEIGHT] = (y2 - y1) * d / fy * 10
    return g


def normalise_crops(c: np.ndarray) -> np.ndarray:
    """uint8 NHWC -> float32 NCHW in [-1, 1]."""
    return (np.asarray(c, np.float32).transpose(0, 3, 1, 2) / 127.5) - 1.0


def whole_image(rgb: np.ndarray, size: int = CROP) -> np.ndarray:
    """The whole image squashed to one crop: the "context = whole image" input of the R-LSTM."""
    return cv2.resize(rgb, (size, size), interpolation=cv2.INTER_AREA)[None]


def boxes_array(boxes: Sequence[Sequence[float]]) -> np.ndarray:
    return np.asarray(boxes, np.float32).reshape(-1, 4)
