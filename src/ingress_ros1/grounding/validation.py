"""Checks a grounding request before any network runs; every problem becomes an InputError that names it."""
from __future__ import annotations

import unicodedata
from typing import Dict

import numpy as np

from ..errors import InputError
from .types import GroundingRequest


def clean_expression(text: str, max_chars: int) -> str:
    """Whitespace-normalised ASCII text; accents are folded ("café" -> "cafe"), other scripts refused."""
    if not isinstance(text, str) or not text.strip():
        raise InputError("the expression is empty")
    if len(text) > max_chars:
        raise InputError(f"the expression is {len(text)} characters long; at most {max_chars} are accepted")
    folded = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode()
    if any(ord(ch) > 127 and unicodedata.category(ch).startswith("L") for ch in unicodedata.normalize("NFKD", text)):
        raise InputError("the expression contains non-Latin letters; the networks read English only")
    folded = " ".join(folded.split())
    if not any(ch.isalpha() for ch in folded):
        raise InputError("the expression has no words")
    return folded


def check_request(req: GroundingRequest, cfg: Dict) -> GroundingRequest:
    rgb = np.asarray(req.rgb)
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8 or rgb.shape[0] < 8 or rgb.shape[1] < 8:
        raise InputError(f"the image must be HxWx3 uint8 RGB, got shape {rgb.shape} {rgb.dtype}")
    H, W = rgb.shape[:2]
    req.expression = clean_expression(req.expression, int(cfg["max_expression_chars"]))
    check_index_lists(req, int(cfg["max_proposals"]))
    if req.depth is not None:
        d = np.asarray(req.depth, np.float32)
        if d.shape != (H, W):
            raise InputError(f"depth is {d.shape[1]}x{d.shape[0]} but the image is {W}x{H}")
        lo, hi = (float(v) for v in cfg["depth_range_m"])
        with np.errstate(invalid="ignore"):
            d = np.where(np.isfinite(d) & (d >= lo) & (d <= hi), d, 0).astype(np.float32)
        if not (d > 0).any():
            raise InputError(f"depth has no valid readings (all zero, NaN or outside {lo:g}-{hi:g} m)")
        req.depth = d
        if req.camera is None:
            raise InputError("depth was given without camera intrinsics (fx, fy, cx, cy)")
    if req.camera is not None:
        check_intrinsics(req.camera, W, H)
    if req.boxes is not None:
        req.boxes = check_boxes(req.boxes, W, H, cfg)
    return req


def check_intrinsics(K, W: int, H: int) -> None:
    """fx, fy finite and positive (at most 1e5 px), the principal point finite and inside the image."""
    try:
        fx, fy, cx, cy = (float(v) for v in (K.fx, K.fy, K.cx, K.cy))
    except (TypeError, ValueError, AttributeError):
        raise InputError("the camera intrinsics must be numbers fx, fy, cx, cy") from None
    if not all(np.isfinite([fx, fy, cx, cy])):
        raise InputError(f"the camera intrinsics have a NaN or infinite value (fx {fx}, fy {fy}, cx {cx}, cy {cy})")
    if not (0 < fx <= 1e5 and 0 < fy <= 1e5):
        raise InputError(f"the focal lengths must be positive pixels up to 1e5, got fx {fx:g}, fy {fy:g}")
    if not (0 <= cx <= W and 0 <= cy <= H):
        raise InputError(f"the principal point ({cx:g}, {cy:g}) lies outside the {W}x{H} image")


def check_boxes(boxes, W: int, H: int, cfg: Dict) -> np.ndarray:
    try:
        b = np.asarray(boxes, np.float64)
    except (TypeError, ValueError):
        raise InputError("boxes must be numbers [x1, y1, x2, y2]") from None
    if b.size == 0:
        return np.zeros((0, 4), np.float32)
    if b.ndim == 1:
        if len(b) % 4:
            raise InputError("boxes must be a flat list of x1,y1,x2,y2 (a multiple of 4 numbers), "
                             f"got {len(b)} numbers")
        b = b.reshape(-1, 4)
    if b.ndim != 2 or b.shape[1] != 4:
        raise InputError(f"boxes must be [x1, y1, x2, y2] each, got shape {b.shape}")
    if len(b) > int(cfg["max_proposals"]):
        raise InputError(f"{len(b)} boxes given; at most {cfg['max_proposals']} are accepted")
    if not np.isfinite(b).all():
        raise InputError("boxes contain NaN or infinite numbers")
    m = float(cfg["min_box_side"])
    for i, (x1, y1, x2, y2) in enumerate(b):
        if x2 - x1 < m or y2 - y1 < m:
            raise InputError(f"box {i} [{x1:g}, {y1:g}, {x2:g}, {y2:g}] has a negative or too small size")
        if x1 < 0 or y1 < 0 or x2 > W or y2 > H:
            raise InputError(f"box {i} [{x1:g}, {y1:g}, {x2:g}, {y2:g}] lies outside the {W}x{H} image")
    return b.astype(np.float32)


def check_index_lists(req: GroundingRequest, max_len: int) -> None:
    """Candidate / excluded lists longer than `max_len` (max_proposals: every box once) are refused unread."""
    for name, idxs in (("candidate", req.candidate_idxs), ("excluded", req.excluded_idxs)):
        if idxs is not None and len(idxs) > max_len:
            raise InputError(f"the {name} list has {len(idxs)} entries; at most {max_len} (one per box) are accepted")


def check_indices(name: str, idxs, n: int) -> list:
    """The indices, each in range, duplicates dropped (first kept: a set, so repeating one changes nothing)."""
    out, seen = [], set()
    for i in ([] if idxs is None else idxs):  # (a numpy array has no truth value)
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= int(i) < n:
            raise InputError(f"{name} index {i} is out of range (there are {n} boxes)")
        if int(i) not in seen:
            seen.add(int(i))
            out.append(int(i))
    return out
