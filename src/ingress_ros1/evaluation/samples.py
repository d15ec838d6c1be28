"""Manifest records turned into grounding requests (images, depth and camera loaded once per image)."""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Optional, Tuple

import cv2
import numpy as np

from ..corpus import manifest
from ..errors import InputError
from ..geometry import Intrinsics


class ImageStore:
    """Loads each image (and depth) of a dataset once; the evaluator visits records image by image."""

    def __init__(self, root: Path):
        self.root = root
        self._get = lru_cache(maxsize=8)(self._load)

    def _load(self, image: str, depth: Optional[str]) -> Tuple[np.ndarray, Optional[np.ndarray]]:
        bgr = cv2.imread(str(self.root / image), cv2.IMREAD_COLOR)
        if bgr is None:
            raise InputError(f"cannot read image '{self.root / image}'")
        d = np.load(self.root / depth).astype(np.float32) if depth else None
        return bgr[:, :, ::-1].copy(), d

    def get(self, rec: manifest.Record):
        rgb, depth = self._get(rec.image, rec.depth)
        cam = None
        if rec.camera:
            c = rec.camera
            cam = Intrinsics(rgb.shape[1], rgb.shape[0], c["fx"], c["fy"], c["cx"], c["cy"])
        return rgb, depth, cam


def read_dataset(path: str):
    root = Path(path)
    mpath = root / "manifest.jsonl" if root.is_dir() else root
    if not mpath.exists():
        raise InputError(f"'{path}' has no manifest.jsonl")
    return mpath.parent, manifest.read(str(mpath))


def iou(a, b) -> float:
    x1, y1, x2, y2 = max(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), min(a[3], b[3])
    inter = max(0.0, x2 - x1) * max(0.0, y2 - y1)
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0
