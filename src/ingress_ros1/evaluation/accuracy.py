"""`ingress eval`: grounding accuracy (IoU > 0.5 with the target box) per split and expression kind."""
from __future__ import annotations

import time
from collections import defaultdict
from typing import Dict, List, Optional

import numpy as np
from tqdm import tqdm

from ..errors import InputError
from ..grounding.types import GroundingRequest
from .samples import ImageStore, iou, read_dataset

METHOD_OF = {"ingress": "ingress", "s-ingress": "s-ingress", "baseline": "baseline", "exhaustive": "exhaustive"}


def evaluate(grounder, dataset: str, proposals: str = "given", method: str = "ingress", split: Optional[str] = None,
             limit: Optional[int] = None, progress: bool = True, viewpoints=None) -> Dict:
    if proposals not in ("given", "auto"):
        raise InputError(f"--proposals must be given or auto, not '{proposals}'")
    if method not in METHOD_OF:
        raise InputError(f"unknown method '{method}' (use {', '.join(METHOD_OF)})")
    root, records = read_dataset(dataset)
    records = [r for r in records if r.kind != "ambiguous"]  # fit several objects: no one right answer (interaction.py)
    if split:
        present = sorted({r.split for r in records})
        records = [r for r in records if r.split == split]
        if not records:
            raise InputError(f"no records of split '{split}' in {dataset} (its splits: {', '.join(present) or 'none'})")
    if limit is not None:
        if limit < 1:
            raise InputError("--limit must be at least 1")
        records = records[:limit]
    store = ImageStore(root)
    items, times = [], []
    for rec in tqdm(records, desc=f"eval {method}/{proposals}", disable=not progress, unit="expr"):
        rgb, depth, cam = store.get(rec)
        boxes = np.asarray(rec.boxes, np.float32) if proposals == "given" else None
        t0 = time.perf_counter()
        try:
            res = grounder.ground(GroundingRequest(rgb, rec.expression, depth, cam, boxes, viewpoints=viewpoints or {}),
                                  METHOD_OF[method])
        except InputError as e:  # refused (e.g. no known word): wrong, and the run goes on
            items.append({"id": rec.id, "split": rec.split, "kind": rec.kind or "unknown", "predicted_box": None,
                          "candidate_boxes": [], "question": "", "correct": False, "refused": str(e)})
            continue
        times.append(time.perf_counter() - t0)
        target = rec.boxes[rec.target]
        pred = res.referred_box
        items.append({"id": rec.id, "split": rec.split, "kind": rec.kind or "unknown", "predicted_box": pred,
                      "candidate_boxes": [res.boxes[i] for i in res.candidate_idxs] if res.is_ambiguous else [],
                      "question": res.question, "correct": bool(pred is not None and iou(pred, target) > 0.5)})
    return summarise(items, times, dict(dataset=str(dataset), proposals=proposals, method=method, split=split))


def summarise(items: List[Dict], times: List[float], meta: Dict) -> Dict:
    table = defaultdict(lambda: [0, 0])
    for it in items:
        for key in ((it["split"], it["kind"]), (it["split"], "all"), ("all", it["kind"]), ("all", "all")):
            table[key][0] += it["correct"]
            table[key][1] += 1
    acc = {f"{s}/{k}": {"accuracy": c / n, "correct": c, "count": n} for (s, k), (c, n) in sorted(table.items())}
    t = np.array(times) * 1000 if times else np.zeros(1)
    refused = sum(1 for it in items if it.get("refused"))
    return {**meta, "accuracy": acc, "refused": refused,
            "time_ms": {"mean": float(t.mean()), "p50": float(np.percentile(t, 50)),
                                                 "p95": float(np.percentile(t, 95))}, "items": items}


def format_table(result: Dict) -> str:
    rows = [f"{result['method']} / {result['proposals']} boxes on {result['dataset']}",
            f"{'split':8} {'kind':11} {'accuracy':>9} {'correct':>8} {'count':>6}"]
    for key, v in result["accuracy"].items():
        s, k = key.split("/")
        rows.append(f"{s:8} {k:11} {100 * v['accuracy']:8.1f}% {v['correct']:8d} {v['count']:6d}")
    if result.get("refused"):
        rows.append(f"refused: {result['refused']} of {result['accuracy']['all/all']['count']} expressions, counted as "
                    "wrong (the message is in each item's 'refused')")
    tm = result["time_ms"]
    rows.append(f"time per query: mean {tm['mean']:.1f} ms, p50 {tm['p50']:.1f} ms, p95 {tm['p95']:.1f} ms")
    return "\n".join(rows)
