"""Perspective correction (paper IV-E): possessive words pick the user's or robot's viewpoint; boxes are moved to
where that viewpoint would see each object's 3-D centroid, scaled with distance, before relations are judged."""
from __future__ import annotations

from typing import Dict, List, Optional, Tuple

import numpy as np

from ..errors import InputError
from ..models.vocab import tokenize
from ..geometry import Intrinsics, backproject, look_at

# What a possessive becomes once its viewpoint is applied ("the apple on my left" -> "the apple on the left").
_REPLACE = {"my": "the", "our": "the", "your": "the", "mine": "", "ours": "", "yours": "", "me": "", "you": "", "i": ""}


def detect(expression: str, cfg: Dict) -> Tuple[str, str]:
    """(viewpoint, expression without the possessive words); viewpoint is "camera" when none is named."""
    words = tokenize(expression)
    user, robot = set(cfg["user_words"]), set(cfg["robot_words"])
    view = "user_view" if any(w in user for w in words) else \
        "robot_view" if any(w in robot for w in words) else "camera"
    if view == "camera":
        return view, expression
    kept = [_REPLACE.get(w, w) if w in user | robot else w for w in words]
    return view, " ".join(w for w in kept if w)


def centroids(depth: np.ndarray, K: Intrinsics, boxes: np.ndarray, inner: float) -> np.ndarray:
    """Median 3-D point (camera optical frame) of the depth readings in the central part of each box; NaN if none."""
    out = np.full((len(boxes), 3), np.nan, np.float32)
    for i, (x1, y1, x2, y2) in enumerate(boxes):
        mx, my = (x2 - x1) * (1 - inner) / 2, (y2 - y1) * (1 - inner) / 2
        r0, c0 = int(y1 + my), int(x1 + mx)
        window = depth[r0:int(np.ceil(y2 - my)), c0:int(np.ceil(x2 - mx))]
        pts = backproject(window, K, True, (r0, c0))  # only the window: a whole-image mask per box was slow
        if len(pts):
            out[i] = np.median(pts, 0)
    return out


def view_centroids(req, view: str, boxes: np.ndarray, inner: float) -> Optional[np.ndarray]:
    """(N, 3) each box's centroid (centroids) in the optical frame of the request's viewpoint `view`; None without
    depth or intrinsics."""
    if req.depth is None or req.camera is None:
        return None
    pts = centroids(req.depth, req.camera, boxes, inner)
    if view == "camera":
        return pts
    T = req.viewpoints[view]
    return pts @ T[:3, :3].T + T[:3, 3]


def to_viewpoint(boxes: np.ndarray, points: np.ndarray, K: Intrinsics, T_view_cam: np.ndarray) -> np.ndarray:
    """Boxes centred where the viewpoint (same intrinsics) sees each centroid, size scaled by distance ratio."""
    out = np.array(boxes, np.float32)
    p = np.c_[points, np.ones(len(points))] @ T_view_cam.T
    for i, ((x1, y1, x2, y2), pc, pv) in enumerate(zip(boxes, points, p[:, :3])):
        if not np.isfinite(pv).all() or pv[2] <= 0.05:
            continue
        u, v = K.fx * pv[0] / pv[2] + K.cx, K.fy * pv[1] / pv[2] + K.cy
        s = pc[2] / pv[2]
        w, h = (x2 - x1) * s, (y2 - y1) * s
        out[i] = [u - w / 2, v - h / 2, u + w / 2, v + h / 2]
    return out


def viewpoints_from_world(world_cfg: Dict, camera_offset: Optional[List[float]] = None) -> Dict[str, np.ndarray]:
    """4x4 transforms camera optical frame -> each viewpoint frame, from config/world.yaml (used offline)."""
    cam = world_cfg["camera"]
    off = camera_offset or [0.0] * 6
    Rc, tc = look_at(np.add(cam["eye"], off[:3]), np.add(cam["target"], off[3:]))
    T_wc = np.eye(4)
    T_wc[:3, :3], T_wc[:3, 3] = Rc, tc
    out = {}
    for name, vp in world_cfg["viewpoints"].items():
        Rv, tv = look_at(vp["eye"], vp["target"])
        T_wv = np.eye(4)
        T_wv[:3, :3], T_wv[:3, 3] = Rv, tv
        out[name] = np.linalg.inv(T_wv) @ T_wc
    return out


def apply(view: str, boxes: np.ndarray, depth: Optional[np.ndarray], K: Optional[Intrinsics],
          viewpoints: Dict[str, np.ndarray], cfg: Dict) -> np.ndarray:
    """The boxes as seen from `view` (unchanged for "camera")."""
    if view == "camera":
        return boxes
    if depth is None or K is None:
        raise InputError(f"the expression names a viewpoint ({view.replace('_', ' ')}): perspective needs depth, "
                         "and none was given")
    if view not in viewpoints:
        raise InputError(f"no transform to the {view} frame is known (is it in tf / config/world.yaml?)")
    return to_viewpoint(boxes, centroids(depth, K, boxes, cfg["centroid_inner"]), K, viewpoints[view])
