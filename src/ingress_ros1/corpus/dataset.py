"""Renders corpus scenes with SimWorld (in parallel) and writes images, depth, ground truth and manifest.jsonl."""
from __future__ import annotations

import json
import multiprocessing as mp
import sys
import time
from collections import Counter
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Sequence, Tuple

import cv2
import numpy as np
from tqdm import tqdm

from . import manifest
from .attributes import candidates
from .facts import facts_from_truth
from .generate import GenCfg, ambiguous_for_scene, expressions_for_scene
from .scenes import scene_for, split_of
from ..world import looks


@dataclass(frozen=True)
class Job:
    """Everything a worker needs to render scenes on its own (picklable)."""
    out: str
    seed: int
    world_cfg: Dict[str, Any]
    corpus_cfg: Dict[str, Any]
    depth: bool = True
    look: str = "standard"  # how scenes are drawn (config/corpus.yaml looks; world/looks.py)


@dataclass
class SceneResult:
    index: int
    split: str
    records: List[manifest.Record]
    templates: List[str] = field(default_factory=list)


def scene_dir(index: int) -> str:
    return f"scenes/{index:06d}"


def _render_chunk(args: Tuple[Job, Sequence[int]]) -> List[SceneResult]:
    """Worker: one pybullet DIRECT world renders a chunk of scene indices and writes their files."""
    job, indices = args
    from ..world.sim_world import SimWorld
    world = SimWorld(job.world_cfg)
    try:
        return [_render_scene(world, job, i) for i in indices]
    finally:
        world.close()


def _render_scene(world, job: Job, index: int) -> SceneResult:
    cc = job.corpus_cfg
    split = split_of(index, job.seed, cc["split_cycle"])
    spec = scene_for(index, job.seed, split, job.world_cfg, cc)
    spec.look = looks.sample(job.look, cc, len(spec.objects), np.random.default_rng([job.seed, index, 13]))
    world.load(spec)
    frame = world.render()
    truth = world.ground_truth(frame)
    rel_dir = scene_dir(index)
    d = Path(job.out) / rel_dir
    d.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(d / "rgb.png"), frame.rgb[:, :, ::-1])
    if job.depth:
        np.save(d / "depth.npy", frame.depth.astype(np.float32))
    (d / "scene.json").write_text(spec.to_json())
    box_of: Dict[int, int] = {}
    boxes: List[List[float]] = []
    objects = []
    for i, o in enumerate(truth):
        x1, y1, x2, y2 = o.box
        if o.visible_pixels > 0 and x2 > x1 and y2 > y1:
            box_of[i] = len(boxes)
            boxes.append([int(v) for v in o.box])
        od = asdict(o)
        od.pop("body_id")
        od["box_index"] = box_of.get(i)
        objects.append(od)
    (d / "objects.json").write_text(json.dumps(objects, indent=1))
    objs = facts_from_truth(truth, frame.R, frame.t)
    rng = np.random.default_rng([job.seed, index, 7])
    gen = GenCfg.from_dict(cc)
    exprs = [e for e in expressions_for_scene(objs, gen, rng) if e.target in box_of]
    if split in cc["ambiguous_splits"]:  # drawn after the others, from a stream of their own: those stay as they were
        exprs += ambiguous_for_scene(objs, gen, np.random.default_rng([job.seed, index, 11]),
                                     int(cc["ambiguous_per_scene"]), list(box_of))
    K = frame.K
    cam = {"fx": K.fx, "fy": K.fy, "cx": K.cx, "cy": K.cy}
    records = [manifest.Record(f"{index:06d}_{e.target}_{k}", f"{rel_dir}/rgb.png",
                               f"{rel_dir}/depth.npy" if job.depth else None,
                               cam, boxes, box_of[e.target], e.text, split, e.kind,
                               sorted(box_of[i] for i in e.fits) if e.fits else [box_of[e.target]])
               for k, e in enumerate(exprs)]
    notes = expression_notes([r.id for r in records], exprs, objs, box_of)
    (d / "expressions.json").write_text(json.dumps(notes, indent=1))
    return SceneResult(index, split, records, [e.template for e in exprs])


def expression_notes(ids: Sequence[str], exprs, objs, box_of: Dict[int, int]) -> List[Dict]:
    """expressions.json rows: template, relation, landmark boxes, and the pool (the boxes that the referent's own
    description matches: the set that "leftmost" or "closest to" counts over, R' of an oracle first stage)."""
    return [{"id": i, "template": e.template, "relation": e.meaning.relation,
             "landmarks": [box_of.get(candidates(d, objs)[0].index) for d in e.meaning.landmarks],
             "pool": sorted(box_of[o.index] for o in candidates(e.meaning.target, objs) if o.index in box_of)}
            for i, e in zip(ids, exprs)]


def build(job: Job, scenes: int, workers: int = 1, chunk: int = 4, progress: bool = True,
          splits: Sequence[str] = ()) -> Dict[str, Any]:
    """Renders scenes 0..scenes-1 into job.out (only those of `splits`, if given, e.g. a held-out test set);
    the manifest's order does not depend on the number of workers."""
    out = Path(job.out)
    indices = [i for i in range(scenes) if not splits or split_of(i, job.seed, job.corpus_cfg["split_cycle"]) in splits]
    chunks = [(job, indices[s:s + chunk]) for s in range(0, len(indices), chunk)]
    scenes = len(indices)
    t0 = time.time()
    splits, kinds, tmpl, words = Counter(), Counter(), Counter(), set()
    scene_splits: Counter = Counter()
    n_rec = 0
    tmp = out / "manifest.jsonl.tmp"
    with open(tmp, "w") as f, tqdm(total=scenes, unit="scene", disable=not progress, file=sys.stderr) as bar:
        if workers > 1:
            ctx = mp.get_context("spawn")
            with ctx.Pool(workers) as pool:
                for results in pool.imap(_render_chunk, chunks):
                    n_rec += _collect(f, results, splits, kinds, tmpl, words, scene_splits)
                    bar.update(len(results))
        else:
            for c in chunks:
                results = _render_chunk(c)
                n_rec += _collect(f, results, splits, kinds, tmpl, words, scene_splits)
                bar.update(len(results))
    tmp.replace(out / "manifest.jsonl")
    elapsed = time.time() - t0
    info = {
        "command": " ".join(["ingress"] + sys.argv[1:]),
        "seed": job.seed, "scenes": scenes, "workers": workers, "depth": job.depth, "look": job.look,
        "expressions": n_rec, "seconds": round(elapsed, 1), "scenes_per_second": round(scenes / max(elapsed, 1e-9), 3),
        "scenes_per_split": dict(scene_splits), "expressions_per_split": dict(splits),
        "expressions_per_kind": dict(kinds), "vocabulary_size": len(words),
        "largest_template_share": round(max(tmpl.values()) / max(n_rec, 1), 4) if tmpl else 0.0,
        "template_shares": {k: round(v / max(n_rec, 1), 4) for k, v in tmpl.most_common()},
        "objects_json": "scenes/{scene:06d}/objects.json (per object: category, colour, size, label, position, yaw, "
                        "box, visible_pixels, box_index = index into the manifest's boxes or null)",
        "expressions_json": "scenes/{scene:06d}/expressions.json (per manifest id: template, relation, landmarks = box "
                            "indices of the context objects the expression names, pool = box indices that the "
                            "referent's own description matches: the set that superlatives count over)",
        "manifest": "manifest.jsonl", "vocabulary": sorted(words),
    }
    (out / "info.json").write_text(json.dumps(info, indent=1))
    return info


def _collect(f, results: List[SceneResult], splits: Counter, kinds: Counter, tmpl: Counter, words: set,
             scene_splits: Counter) -> int:
    n = 0
    for r in results:
        manifest.append(f, r.records)
        scene_splits[r.split] += 1
        for rec in r.records:
            splits[rec.split] += 1
            kinds[rec.kind] += 1
            words.update(rec.expression.replace(",", " ").split())
        tmpl.update(r.templates)
        n += len(r.records)
    return n
