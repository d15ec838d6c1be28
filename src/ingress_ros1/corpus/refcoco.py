"""Converts the public RefCOCO annotations (refs(unc).p + COCO instances.json + images) into the corpus manifest."""
from __future__ import annotations

import json
import os
import pickle
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any, Dict, List

from ..errors import InputError
from . import manifest


def _load_refs(path: str) -> List[Dict[str, Any]]:
    try:
        with open(path, "rb") as f:
            refs = pickle.load(f, encoding="latin1")
    except OSError as e:
        raise InputError(f"cannot read RefCOCO refs '{path}': {e.strerror or e}") from None
    except Exception as e:  # a file that is not a pickle raises many kinds of error
        raise InputError(f"'{path}' is not a RefCOCO refs pickle ({type(e).__name__})") from None
    if not isinstance(refs, list) or not all(isinstance(r, dict) for r in refs):
        raise InputError(f"'{path}' does not hold a list of refs")
    return refs


def _load_instances(path: str) -> Dict[str, Any]:
    try:
        with open(path) as f:
            inst = json.load(f)
    except OSError as e:
        raise InputError(f"cannot read COCO instances '{path}': {e.strerror or e}") from None
    except json.JSONDecodeError as e:
        raise InputError(f"'{path}' is not valid JSON ({e.msg})") from None
    if not isinstance(inst, dict) or "images" not in inst or "annotations" not in inst:
        raise InputError(f"'{path}' has no 'images' and 'annotations' (not a COCO instances file)")
    return inst


def convert(refs_path: str, instances_path: str, images_dir: str, out_dir: str) -> Dict[str, Any]:
    """Writes out_dir/manifest.jsonl (one line per sentence) and info.json; returns the info."""
    if not Path(images_dir).is_dir():
        raise InputError(f"images folder '{images_dir}' does not exist")
    refs, inst = _load_refs(refs_path), _load_instances(instances_path)
    try:
        images = {im["id"]: im for im in inst["images"]}
        anns_of: Dict[Any, List[Dict[str, Any]]] = defaultdict(list)
        for a in inst["annotations"]:
            anns_of[a["image_id"]].append(a)
    except (KeyError, TypeError) as e:
        raise InputError(f"'{instances_path}' is malformed: {e}") from None
    out = Path(out_dir)
    records: List[manifest.Record] = []
    skipped: Counter = Counter()
    used_images = set()
    for ref in refs:
        try:
            image_id, ann_id, split = ref["image_id"], ref["ann_id"], str(ref["split"])
            sents = [s["sent"] for s in ref["sentences"]]
        except (KeyError, TypeError) as e:
            raise InputError(f"'{refs_path}': a ref lacks {e}") from None
        if not manifest.SPLIT_NAME.match(split):  # RefCOCOg's 'test' and any other one-word split are kept
            skipped["split " + split] += 1
            continue
        im = images.get(image_id)
        if im is None:
            skipped["image not in instances"] += 1
            continue
        path = Path(images_dir) / im["file_name"]
        if not path.exists():
            skipped["image file missing"] += 1
            continue
        anns = sorted(anns_of[image_id], key=lambda a: a["id"])
        boxes = [[float(x), float(y), float(x) + float(w), float(y) + float(h)]
                 for x, y, w, h in (a["bbox"] for a in anns)]
        keep = [i for i, b in enumerate(boxes) if b[2] > b[0] and b[3] > b[1]]
        index = {anns[i]["id"]: k for k, i in enumerate(keep)}
        if ann_id not in index:
            skipped["target annotation missing"] += 1
            continue
        rel = os.path.relpath(os.path.abspath(path), os.path.abspath(out))
        used_images.add(image_id)
        for k, sent in enumerate(sents):
            if not str(sent).strip():
                continue
            records.append(manifest.Record(f"refcoco_{ref.get('ref_id', ann_id)}_{k}", rel, None, None,
                                           [boxes[i] for i in keep], index[ann_id], str(sent).strip(), split, None))
    if not records:
        raise InputError("no usable RefCOCO expressions "
                         f"({', '.join(f'{k}: {v}' for k, v in skipped.items()) or 'no refs'})")
    manifest.write(str(out / "manifest.jsonl"), records)
    info = {"source": "refcoco", "refs": os.path.abspath(refs_path), "instances": os.path.abspath(instances_path),
            "images_dir": os.path.abspath(images_dir), "images": len(used_images), "expressions": len(records),
            "expressions_per_split": dict(Counter(r.split for r in records)), "skipped_refs": dict(skipped),
            "vocabulary_size": len({w for r in records for w in r.expression.split()})}
    (out / "info.json").write_text(json.dumps(info, indent=1))
    return info
