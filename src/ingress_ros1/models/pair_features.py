"""Spatial inputs of the R-LSTM for a (referred region R, context Rc) pair, Rc = -1 meaning the whole image.

Besides the two boxes and their offsets, R is described relative to the set of relevant regions (its rank
from the left/right/front, whether it is nearest to / farthest from Rc among them), so that "the leftmost cup"
or "the second cup from the left" are binary relations between R and the rest of the set, as in the paper."""
from __future__ import annotations

from typing import Sequence

import numpy as np

SPATIAL_DIM = 8 + 8 + 9 + 6 + 1 + 13


def _onehots(k: np.ndarray, n: int) -> np.ndarray:
    return np.eye(n, dtype=np.float32)[np.minimum(k, n - 1)]


def pair_features(boxes: np.ndarray, geom: np.ndarray, refs: Sequence[int], ctxs: Sequence[int],
                  relevant: Sequence[int], width: int, height: int) -> np.ndarray:
    """(P, SPATIAL_DIM) for pairs (refs[p], ctxs[p]); `relevant` are the region indices forming the set R'.
    All pairs at once (numpy), since the R stage scores every pair of every query."""
    b = np.asarray(boxes, np.float32).reshape(-1, 4)
    r, c = np.asarray(refs, int), np.asarray(ctxs, int)
    P = len(r)
    cx, cy = (b[:, 0] + b[:, 2]) / 2 / width, (b[:, 1] + b[:, 3]) / 2 / height
    w, h = (b[:, 2] - b[:, 0]) / width + 1e-3, (b[:, 3] - b[:, 1]) / height + 1e-3
    near = np.where(geom[:, 5] > 0, geom[:, 5], 2.0 - b[:, 3] / height)  # distance from the camera, or a proxy
    S = np.asarray(relevant, int)
    in_set = (S[None, :] != r[:, None])  # (P, |S|): set members other than the referent
    has_c = c >= 0
    cc = np.where(has_c, c, 0)
    dx, dy = cx[cc] - cx[r], cy[cc] - cy[r]
    gapx = np.maximum(0.0, np.maximum(b[r, 0], b[cc, 0]) - np.minimum(b[r, 2], b[cc, 2])) / width
    gapy = np.maximum(0.0, np.maximum(b[r, 1], b[cc, 1]) - np.minimum(b[r, 3], b[cc, 3])) / height
    d_r = np.hypot(dx, dy)
    d_sc = np.hypot(cx[S][None, :] - cx[cc][:, None], cy[S][None, :] - cy[cc][:, None])  # set members to Rc
    closer = ((d_sc < d_r[:, None] - 1e-6) & in_set).sum(1)
    farther = ((d_sc > d_r[:, None] + 1e-6) & in_set).sum(1)
    pair = np.concatenate([geom[cc], np.stack([dx, dy, near[cc] - near[r], np.log(w[cc] / w[r]), np.log(h[cc] / h[r]),
                                               d_r, gapx, gapy, ((gapx == 0) & (gapy == 0)).astype(np.float32)], 1),
                           _onehots(closer, 3), _onehots(farther, 3)], 1) * has_c[:, None]
    n = np.maximum(in_set.sum(1), 1)
    left = ((cx[S][None, :] < cx[r][:, None]) & in_set).sum(1)
    right = ((cx[S][None, :] > cx[r][:, None]) & in_set).sum(1)
    front = ((near[S][None, :] < near[r][:, None]) & in_set).sum(1)
    behind = ((near[S][None, :] > near[r][:, None]) & in_set).sum(1)
    middle = ((left >= 1) & (right >= 1) & (left == right)).astype(np.float32)
    out = np.concatenate([geom[r], pair, (~has_c).astype(np.float32)[:, None],
                          np.stack([left / n, right / n, front / n, behind / n], 1), _onehots(left, 4),
                          _onehots(right, 4), middle[:, None]], 1)
    assert out.shape == (P, SPATIAL_DIM)
    return out.astype(np.float32)
