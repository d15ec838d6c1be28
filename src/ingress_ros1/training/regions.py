"""Loads a manifest dataset into per-image region tensors (crops, geometry) and per-region ground truth, cached."""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional

import cv2
import numpy as np
from tqdm import tqdm

from ..corpus import manifest
from ..errors import InputError
from ..models import region_features as RF


@dataclass
class ImageRegions:
    """All annotated regions of one image; `first` indexes them in the dataset-wide region arrays."""
    image: str
    split: str
    width: int
    height: int
    boxes: np.ndarray
    first: int
    truth: Optional[List[Dict]] = None  # per box: category, colour, size, label (when objects.json exists)
    records: List[manifest.Record] = field(default_factory=list)
    # per record id: the corpus's expressions.json row (relation, pool)
    notes: Dict[str, Dict] = field(default_factory=dict)


def oracle_set(im: ImageRegions, rec: manifest.Record) -> List[int]:
    """R' of a perfect first stage: the expression's description pool where the corpus recorded it ("the blue
    item" -> every blue object), else the target's category, else every region (RefCOCO without categories)."""
    pool = im.notes.get(rec.id, {}).get("pool")
    if pool and rec.target in pool:
        return list(pool)
    if not im.truth:
        return list(range(len(im.boxes)))
    cat = im.truth[rec.target]["category"]
    return [i for i, o in enumerate(im.truth) if o["category"] == cat]


@dataclass
class RegionSet:
    images: List[ImageRegions]
    crops: np.ndarray  # (R, 64, 64, 3) uint8
    geom: np.ndarray  # (R, GEOM_DIM) float32
    whole: np.ndarray  # (I, 64, 64, 3) uint8: each image squashed, the R-LSTM's whole-image context
    whole_geom: np.ndarray  # (I, GEOM_DIM)


def _truth_for(img_path: Path, n_boxes: int) -> Optional[List[Dict]]:
    """Ground truth per box from the objects.json the corpus writes beside each image (None elsewhere)."""
    p = img_path.parent / "objects.json"
    if not p.exists():
        return None
    out: List[Optional[Dict]] = [None] * n_boxes
    for o in json.loads(p.read_text()):
        if o.get("box_index") is not None and o["box_index"] < n_boxes:
            out[o["box_index"]] = o
    return out if all(o is not None for o in out) else None


def _notes_for(img_path: Path) -> Dict[str, Dict]:
    """The corpus's notes per expression id (relation, landmarks, pool) from expressions.json; empty elsewhere."""
    p = img_path.parent / "expressions.json"
    return {e["id"]: e for e in json.loads(p.read_text())} if p.exists() else {}


def load(data_dir: str, splits: Optional[List[str]] = None, cache: bool = True, progress: bool = True,
         mask_height_m: float = 0.0) -> RegionSet:
    """The regions of a manifest's images; crops with their table greyed when mask_height_m > 0 (crop_mask.py)."""
    root = Path(data_dir)
    mpath = root / "manifest.jsonl"
    if not mpath.exists():
        raise InputError(f"'{data_dir}' has no manifest.jsonl (make one with ./ingress dataset)")
    records = manifest.read(str(mpath))
    if splits:
        records = [r for r in records if r.split in splits]
    if not records:
        raise InputError(f"no records of split(s) {splits} in {mpath}")
    by_image: Dict[str, List[manifest.Record]] = {}
    for r in records:
        by_image.setdefault(r.image, []).append(r)
    key = hashlib.sha1((str(mpath.stat().st_mtime_ns) + "|" + ",".join(sorted(by_image)) +
                        (f"|mask{mask_height_m}" if mask_height_m else "")).encode()).hexdigest()[:12]
    cache_path = root / ".cache" / f"regions_{key}.npz"
    images: List[ImageRegions] = []
    first = 0
    for img, recs in by_image.items():
        boxes = RF.boxes_array(recs[0].boxes)
        images.append(ImageRegions(img, recs[0].split, 0, 0, boxes, first, _truth_for(root / img, len(boxes)), recs,
                                   _notes_for(root / img)))
        first += len(boxes)
    if cache and cache_path.exists():
        z = np.load(cache_path)
        for im, wh in zip(images, z["sizes"]):
            im.width, im.height = int(wh[0]), int(wh[1])
        return RegionSet(images, z["crops"], z["geom"], z["whole"], z["whole_geom"])
    crops, geom, whole, whole_geom, sizes = [], [], [], [], []
    for im in tqdm(images, desc="cropping regions", disable=not progress, unit="img"):
        bgr = cv2.imread(str(root / im.image))
        if bgr is None:
            raise InputError(f"cannot read image '{root / im.image}'")
        rgb = bgr[:, :, ::-1]
        im.height, im.width = rgb.shape[:2]
        rec = im.records[0]
        depth = np.load(root / rec.depth) if rec.depth else None
        fx = rec.camera["fx"] if rec.camera else None
        fy = rec.camera["fy"] if rec.camera else None
        crops.append(RF.crops(rgb, im.boxes, depth=depth, mask_height_m=mask_height_m))
        geom.append(RF.geometry(im.boxes, im.width, im.height, depth, fx, fy))
        whole.append(RF.whole_image(rgb))
        whole_geom.append(RF.geometry(np.array([[0, 0, im.width, im.height]]), im.width, im.height))
        sizes.append((im.width, im.height))
    rs = RegionSet(images, np.concatenate(crops), np.concatenate(geom), np.concatenate(whole),
                   np.concatenate(whole_geom))
    if cache:
        cache_path.parent.mkdir(exist_ok=True)
        np.savez(cache_path, crops=rs.crops, geom=rs.geom, whole=rs.whole, whole_geom=rs.whole_geom,
                 sizes=np.array(sizes))
    return rs
