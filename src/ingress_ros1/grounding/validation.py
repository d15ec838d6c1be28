"""Checks a grounding request before any network runs; every problem becomes an InputError that names it."""
from __future__ import annotations

import unicodedata
from typing import Dict, Optional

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
    if req.depth is not None:
        d = np.asarray(req.depth, np.float32)
        if d.shape != (H, W):
            raise InputError(f"depth is {d.shape[1]}x{d.shape[0]} but the image is {W}x{H}")
        d = np.where(np.isfinite(d) & (d > 0), d, 0).astype(np.float32)
        if not (d > 0).any():
            raise InputError("depth has no valid readings (all zero or NaN)")
        req.depth = d
        if req.camera is None:
            raise InputError("depth was given without camera intrinsics (fx, fy, cx, cy)")
    if req.boxes is not None:
        req.boxes = check_boxes(req.boxes, W, H, cfg)
    return req


def check_boxes(boxes, W: int, H: int, cfg: Dict) -> np.ndarray:
    b = np.asarray(boxes, np.float64)
    if b.size == 0:
        return np.zeros((0, 4), np.float32)
    if b.ndim == 1:
        if len(b) % 4:
            raise InputError(f"boxes must be a flat list of x1,y1,x2,y2 (a multiple of 4 numbers), got {len(b)} numbers")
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


def check_indices(name: str, idxs, n: int) -> list:
    out = []
    for i in idxs:
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= int(i) < n:
            raise InputError(f"{name} index {i} is out of range (there are {n} boxes)")
        out.append(int(i))
    return out
