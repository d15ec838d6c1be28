"""Spatial inputs of the R-LSTM for a (referred region R, context Rc) pair, Rc = -1 meaning the whole image.

Besides the two boxes and their offsets, R is described relative to the set of relevant regions (its rank
from the left/right/front, whether it is nearest to / farthest from Rc among them), so that "the leftmost cup"
or "the second cup from the left" are binary relations between R and the rest of the set, as in the paper."""
from __future__ import annotations

from typing import Sequence

import numpy as np

SPATIAL_DIM = 8 + 8 + 9 + 6 + 1 + 13


def _onehot(k: int, n: int) -> np.ndarray:
    v = np.zeros(n, np.float32)
    v[min(k, n - 1)] = 1
    return v


def pair_features(boxes: np.ndarray, geom: np.ndarray, refs: Sequence[int], ctxs: Sequence[int],
                  relevant: Sequence[int], width: int, height: int) -> np.ndarray:
    """(P, SPATIAL_DIM) for pairs (refs[p], ctxs[p]); `relevant` are the region indices forming the set R'."""
    b = np.asarray(boxes, np.float32).reshape(-1, 4)
    cx, cy = (b[:, 0] + b[:, 2]) / 2 / width, (b[:, 1] + b[:, 3]) / 2 / height
    w, h = (b[:, 2] - b[:, 0]) / width + 1e-3, (b[:, 3] - b[:, 1]) / height + 1e-3
    has_depth = geom[:, 5] > 0
    near = np.where(has_depth, geom[:, 5], 2.0 - b[:, 3] / height)  # distance from the camera, or a proxy for it
    rel = np.asarray(relevant, int)
    out = np.zeros((len(refs), SPATIAL_DIM), np.float32)
    for p, (r, c) in enumerate(zip(refs, ctxs)):
        f = [geom[r]]
        others = rel[rel != r]
        if c >= 0:
            dx, dy = cx[c] - cx[r], cy[c] - cy[r]
            gapx = max(0.0, max(b[r, 0], b[c, 0]) - min(b[r, 2], b[c, 2])) / width
            gapy = max(0.0, max(b[r, 1], b[c, 1]) - min(b[r, 3], b[c, 3])) / height
            d_c = np.hypot(cx[np.r_[others, r]] - cx[c], cy[np.r_[others, r]] - cy[c])  # set members' distance to Rc
            d_r = np.hypot(dx, dy)
            f += [geom[c], np.array([dx, dy, near[c] - near[r], np.log(w[c] / w[r]), np.log(h[c] / h[r]), d_r,
                                     gapx, gapy, float(gapx == 0 and gapy == 0)], np.float32),
                  _onehot(int((d_c < d_r - 1e-6).sum()), 3), _onehot(int((d_c > d_r + 1e-6).sum()), 3), np.zeros(1)]
        else:
            f += [np.zeros(8 + 9 + 6, np.float32), np.ones(1)]
        n = max(len(others), 1)
        left, right = (cx[others] < cx[r]).sum(), (cx[others] > cx[r]).sum()
        front, behind = (near[others] < near[r]).sum(), (near[others] > near[r]).sum()
        f += [np.array([left / n, right / n, front / n, behind / n], np.float32), _onehot(int(left), 4), _onehot(int(right), 4),
              np.array([float(left >= 1 and right >= 1 and abs(int(left) - int(right)) <= 0)], np.float32)]
        out[p] = np.concatenate(f)
    return out
