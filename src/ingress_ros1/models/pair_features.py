"""Spatial inputs of the R-LSTM for a (referred region R, context Rc) pair, Rc = -1 meaning the whole image.

Besides the two boxes and their offsets, R is described relative to the set of relevant regions (its rank
from the left/right/front, whether it is nearest to / farthest from Rc among them), so that "the leftmost cup"
or "the second cup from the left" are binary relations between R and the rest of the set, as in the paper.

Where the geometry vectors carry depth (median distance and metric width, region_features.geometry), offsets
and distances are also measured on the table in metres (the corpus's relations are metric: "left of" needs 4 cm,
"near" a gap under 7 cm); the boxes are back-projected with the focal length that the metric width implies.
Without depth the same slots hold image-plane proxies. Small offsets that decide a relation are also given
squashed (tanh of a scaled offset), so that their sign is as visible to the network as the region features."""
from __future__ import annotations

from typing import Dict, Sequence

import numpy as np

# feature blocks in order: name -> width (pair_features checks the total)
BLOCKS = (("ref_geom", 8), ("ctx_geom", 8), ("offsets", 9), ("metric", 8), ("closer", 3), ("farther", 3),
          ("between", 2), ("whole_image", 1), ("set_frac", 4), ("left_rank", 4), ("right_rank", 4),
          ("front_rank", 4), ("behind_rank", 4), ("middle", 1), ("set_size", 1))
LAYOUT: Dict[str, slice] = {}
_o = 0
for _name, _w in BLOCKS:
    LAYOUT[_name] = slice(_o, _o + _w)
    _o += _w
SPATIAL_DIM = _o
PAIR_BLOCKS = ("ctx_geom", "offsets", "metric", "closer", "farther", "between")  # zero when Rc is the whole image


def _onehots(k: np.ndarray, n: int) -> np.ndarray:
    return np.eye(n, dtype=np.float32)[np.minimum(k, n - 1)]


def table_positions(b: np.ndarray, geom: np.ndarray, width: int, height: int):
    """(lateral, depth, has_depth) per box: metres on the table where depth is known, image proxies elsewhere."""
    cx = (b[:, 0] + b[:, 2]) / 2
    d = geom[:, 5]
    has = (d > 0) & (geom[:, 6] > 0) & (b[:, 2] > b[:, 0])
    fx = np.where(has, (b[:, 2] - b[:, 0]) * d * 10 / np.maximum(geom[:, 6], 1e-6), 1.0)  # geom[6] = width dm
    lat = np.where(has, (cx - width / 2) * d / fx, cx / width - 0.5)
    dep = np.where(has, d, 1.5 - b[:, 3] / height)  # no depth: lower in the image = nearer
    return lat.astype(np.float32), dep.astype(np.float32), has


def pair_features(boxes: np.ndarray, geom: np.ndarray, refs: Sequence[int], ctxs: Sequence[int],
                  relevant: Sequence[int], width: int, height: int) -> np.ndarray:
    """(P, SPATIAL_DIM) for pairs (refs[p], ctxs[p]); `relevant` are the region indices forming the set R'.
    All pairs at once (numpy), since the R stage scores every pair of every query."""
    b = np.asarray(boxes, np.float32).reshape(-1, 4)
    geom = np.asarray(geom, np.float32)
    r, c = np.asarray(refs, int), np.asarray(ctxs, int)
    P, N = len(r), len(b)
    cx, cy = (b[:, 0] + b[:, 2]) / 2 / width, (b[:, 1] + b[:, 3]) / 2 / height
    w, h = (b[:, 2] - b[:, 0]) / width + 1e-3, (b[:, 3] - b[:, 1]) / height + 1e-3
    lat, dep, has_d = table_positions(b, geom, width, height)
    near = np.where(geom[:, 5] > 0, geom[:, 5], 2.0 - b[:, 3] / height)  # distance from the camera, or a proxy
    rad = np.where(has_d, geom[:, 6] / 20, w / 2)  # footprint radius: half the metric width (m)
    S = np.asarray(relevant, int)
    has_c = c >= 0
    cc = np.where(has_c, c, 0)
    in_set = (S[None, :] != r[:, None])  # (P, |S|): set members other than the referent
    in_set_c = in_set & (S[None, :] != np.where(has_c, c, -2)[:, None])  # ... and other than the context
    dx, dy = cx[cc] - cx[r], cy[cc] - cy[r]
    gapx = np.maximum(0.0, np.maximum(b[r, 0], b[cc, 0]) - np.minimum(b[r, 2], b[cc, 2])) / width
    gapy = np.maximum(0.0, np.maximum(b[r, 1], b[cc, 1]) - np.minimum(b[r, 3], b[cc, 3])) / height
    d_img = np.hypot(dx, dy)
    dlat, ddep = lat[cc] - lat[r], dep[cc] - dep[r]
    dist = np.hypot(dlat, ddep)  # table distance R-Rc (m, or image proxy)
    gap = dist - rad[r] - rad[cc]
    d_sc = np.hypot(lat[S][None, :] - lat[cc][:, None], dep[S][None, :] - dep[cc][:, None])  # set members to Rc
    closer = ((d_sc < dist[:, None] - 1e-6) & in_set_c).sum(1)
    farther = ((d_sc > dist[:, None] + 1e-6) & in_set_c).sum(1)
    # "between": R on the stretch from Rc to some third region k (the best k over all regions)
    bt = np.zeros((P, 2), np.float32)
    if N >= 3:
        ks = np.arange(N)
        vx, vy = lat[None, :] - lat[cc][:, None], dep[None, :] - dep[cc][:, None]  # Rc -> k, (P, N)
        L2 = np.maximum(vx ** 2 + vy ** 2, 1e-9)
        ax, ay = (-dlat)[:, None], (-ddep)[:, None]  # Rc -> R
        s = (ax * vx + ay * vy) / L2
        perp = np.abs(ax * vy - ay * vx) / np.sqrt(L2)
        ok = (ks[None, :] != r[:, None]) & (ks[None, :] != cc[:, None])
        inside = ok & (s > 0.15) & (s < 0.85)
        scale = np.where(has_d[r], 0.07, 0.05)[:, None]
        score = np.where(inside, np.exp(-(perp / scale) ** 2), 0.0)
        bt[:, 0] = score.max(1)
        bt[:, 1] = (score > 0.37).sum(1) > 0
    sq = lambda v, k: np.tanh(v * k)
    metric = np.stack([sq(dlat, 25), sq(ddep, 25), dlat * 5, ddep * 5, dist * 5, sq(gap, 15), gap * 5,
                       (gap < 0.07).astype(np.float32)], 1)
    offsets = np.stack([dx, dy, near[cc] - near[r], np.log(w[cc] / w[r]), np.log(h[cc] / h[r]), d_img, gapx, gapy,
                        ((gapx == 0) & (gapy == 0)).astype(np.float32)], 1)
    pair = np.concatenate([geom[cc], offsets, metric, _onehots(closer, 3), _onehots(farther, 3), bt], 1) \
        * has_c[:, None]
    n = np.maximum(in_set.sum(1), 1)
    left = ((lat[S][None, :] < lat[r][:, None]) & in_set).sum(1)
    right = ((lat[S][None, :] > lat[r][:, None]) & in_set).sum(1)
    front = ((dep[S][None, :] < dep[r][:, None]) & in_set).sum(1)  # set members nearer the camera than R
    behind = ((dep[S][None, :] > dep[r][:, None]) & in_set).sum(1)
    middle = ((left >= 1) & (right >= 1) & (left == right)).astype(np.float32)
    out = np.concatenate([geom[r], pair, (~has_c).astype(np.float32)[:, None],
                          np.stack([left / n, right / n, front / n, behind / n], 1), _onehots(left, 4),
                          _onehots(right, 4), _onehots(front, 4), _onehots(behind, 4), middle[:, None],
                          (in_set.sum(1) / 8.0)[:, None]], 1)
    assert out.shape == (P, SPATIAL_DIM)
    return out.astype(np.float32)
