"""Object proposals: given boxes (the paper's HGT protocol), or automatic from RGB-D (table plane + clusters) or RGB."""
from __future__ import annotations

from typing import Dict, Optional, Tuple

import cv2
import numpy as np

from ..geometry import Intrinsics, backproject


def iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of box a (4,) against boxes b (N, 4)."""
    x1, y1 = np.maximum(a[0], b[:, 0]), np.maximum(a[1], b[:, 1])
    x2, y2 = np.minimum(a[2], b[:, 2]), np.minimum(a[3], b[:, 3])
    inter = np.clip(x2 - x1, 0, None) * np.clip(y2 - y1, 0, None)
    area = lambda r: (r[..., 2] - r[..., 0]) * (r[..., 3] - r[..., 1])
    return inter / np.maximum(area(a) + area(b) - inter, 1e-9)


def nms(boxes: np.ndarray, scores: np.ndarray, iou_thr: float, score_thr: float) -> np.ndarray:
    """Indices kept by greedy non-maximum suppression, after dropping scores below the final threshold."""
    order = [i for i in np.argsort(-scores) if scores[i] >= score_thr]
    keep = []
    while order:
        i = order.pop(0)
        keep.append(i)
        order = [j for j in order if iou(boxes[i], boxes[j:j + 1])[0] <= iou_thr]
    return np.array(keep, int)


def fit_plane(points: np.ndarray, dist: float, iters: int, rng: np.random.Generator) -> Tuple[np.ndarray, float]:
    """RANSAC plane n.x + d = 0 (all hypotheses scored at once), refined on its inliers; n points at the camera."""
    tri = points[rng.integers(0, len(points), (iters, 3))]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(n, axis=1)
    ok = norm > 1e-9
    n, tri = n[ok] / norm[ok, None], tri[ok]
    d = -np.einsum("ij,ij->i", n, tri[:, 0])
    counts = (np.abs(points @ n.T + d) < dist).sum(0)
    best = int(np.argmax(counts))
    inl = points[np.abs(points @ n[best] + d[best]) < dist]
    c = inl.mean(0)
    nb = np.linalg.svd(inl - c, full_matrices=False)[2][-1]
    db = -nb @ c
    if db < 0:  # the camera (origin) must be on the positive side
        nb, db = -nb, -db
    return nb, float(db)


def _components(mask: np.ndarray, min_pixels: int):
    """(boxes, fill-ratio scores, label image, component ids) of the connected regions of `mask`."""
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    boxes, scores, ids = [], [], []
    for k in range(1, n):
        x, y, w, h, area = stats[k]
        if area >= min_pixels:
            boxes.append([x, y, x + w, y + h])
            scores.append(area / float(w * h))  # fill ratio: thin slivers and stray edges score low
            ids.append(k)
    return np.array(boxes, np.float32).reshape(-1, 4), np.array(scores, np.float32), labels, ids


def _merge_parts(boxes, scores, labels, ids, pts_img: np.ndarray, n: np.ndarray, merge_m: float):
    """Joins regions whose 3-D centres lie within `merge_m` on the table plane: the rim and body of a cup that
    a depth edge split, for instance; distinct objects stand further apart in an uncluttered scene."""
    centres = []
    for k in ids:
        p = pts_img[labels == k]
        c = np.median(p, 0)
        centres.append(c - (c @ n) * n)  # drop the height: compare footprints on the plane
    groups = list(range(len(ids)))
    for i in range(len(ids)):
        for j in range(i + 1, len(ids)):
            if np.linalg.norm(centres[i] - centres[j]) < merge_m:
                gi, gj = groups[i], groups[j]
                groups = [gi if g == gj else g for g in groups]
    out_b, out_s = [], []
    for g in sorted(set(groups)):
        m = [i for i in range(len(ids)) if groups[i] == g]
        b = boxes[m]
        out_b.append([b[:, 0].min(), b[:, 1].min(), b[:, 2].max(), b[:, 3].max()])
        out_s.append(scores[m].max())
    return np.array(out_b, np.float32).reshape(-1, 4), np.array(out_s, np.float32)


def from_rgbd(depth: np.ndarray, K: Intrinsics, cfg: Dict, seed: int = 0) -> np.ndarray:
    """Boxes of the point clusters standing on the dominant plane (the table), split at depth edges."""
    H, W = depth.shape
    valid = (depth > 0) & (depth < cfg["max_depth_m"])
    pts = backproject(depth, K, valid)
    if len(pts) < 100:
        return np.zeros((0, 4), np.float32)
    rng = np.random.default_rng(seed)
    sample = pts[rng.choice(len(pts), min(len(pts), 2000), replace=False)]
    n, d = fit_plane(sample, cfg["plane_distance_m"], int(cfg["plane_iterations"]), rng)
    v, u = np.nonzero(valid)
    height = np.zeros((H, W), np.float32)
    height[v, u] = pts @ n + d
    mask = valid & (height > cfg["min_height_m"]) & (height < cfg["max_height_m"])
    gy, gx = np.gradient(np.where(valid, depth, 0))
    mask &= np.hypot(gx, gy) < cfg["edge_m"]  # cut at depth edges so touching objects at different depths separate
    mask = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)).astype(bool)
    boxes, scores, labels, ids = _components(mask, int(cfg["min_pixels"]))
    if not len(boxes):
        return boxes
    pts_img = np.zeros((H, W, 3), np.float32)
    pts_img[v, u] = pts
    boxes, scores = _merge_parts(boxes, scores, labels, ids, pts_img, n, cfg["merge_m"])
    keep = nms(boxes, scores, cfg["nms_iou"], cfg["score_threshold"])
    return boxes[np.sort(keep)]


def from_rgb(rgb: np.ndarray, cfg: Dict) -> np.ndarray:
    """RGB only: pixels far (in Lab) from the dominant surface colour form the objects; large regions are dropped."""
    lab = cv2.cvtColor(rgb, cv2.COLOR_RGB2LAB).astype(np.float32)
    H, W = lab.shape[:2]
    small = cv2.resize(lab, (W // 4, H // 4)).reshape(-1, 3)
    q = np.round(small / 8)
    vals, counts = np.unique(q, axis=0, return_counts=True)
    surface = vals[np.argmax(counts)] * 8  # the most frequent colour: the table top in a tabletop image
    dist = np.linalg.norm(lab - surface, axis=2)
    mask = dist > cfg["rgb_colour_distance"]
    b = int(cfg["rgb_border_px"])
    mask[:b], mask[-b:], mask[:, :b], mask[:, -b:] = False, False, False, False
    mask = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, np.ones((5, 5), np.uint8))
    boxes, scores, _, _ = _components(mask, int(cfg["min_pixels"]))
    if not len(boxes):
        return boxes
    area = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    ok = area < 0.15 * H * W  # floor, walls and the table's edge are not objects
    boxes, scores = boxes[ok], scores[ok]
    keep = nms(boxes, scores, cfg["nms_iou"], cfg["score_threshold"])
    return boxes[np.sort(keep)]


def propose(rgb: np.ndarray, depth: Optional[np.ndarray], K: Optional[Intrinsics], cfg: Dict) -> np.ndarray:
    if depth is not None and K is not None:
        return from_rgbd(depth, K, cfg)
    return from_rgb(rgb, cfg)
