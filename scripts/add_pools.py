"""Adds each expression's description pool to an existing corpus's expressions.json files (corpora written
before `ingress dataset` recorded it). The pool is the set of boxes that the referent's own description
("the blue item", "the cup") matches: the set R' that superlatives and ordinals count over.

    .venv/bin/python scripts/add_pools.py --data data/corpus

The expressions are regenerated from each scene's saved ground truth with the dataset's own seeded generator
and must come out word for word as in the manifest; a scene where they differ is reported and left as it is."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))


def main() -> int:
    from ingress_ros1 import config
    from ingress_ros1.corpus import manifest
    from ingress_ros1.corpus.dataset import expression_notes
    from ingress_ros1.corpus.facts import facts_from_truth
    from ingress_ros1.corpus.generate import GenCfg, expressions_for_scene
    from ingress_ros1 import geometry as C
    from ingress_ros1.world.scene import SceneSpec

    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    a = ap.parse_args()
    root = Path(a.data)
    info = json.loads((root / "info.json").read_text())
    seed, cc, cam = int(info["seed"]), config.load("corpus"), config.load("world")["camera"]
    texts = {}
    for r in manifest.read(str(root / "manifest.jsonl")):
        texts.setdefault(str(Path(r.image).parent), []).append((r.id, r.expression))
    bad = 0
    for rel_dir, recs in tqdm(sorted(texts.items()), desc="pools", unit="scene"):
        d = root / rel_dir
        spec = SceneSpec.from_json((d / "scene.json").read_text())
        objects = json.loads((d / "objects.json").read_text())
        truth = [SimpleNamespace(**o) for o in objects]
        box_of = {i: o["box_index"] for i, o in enumerate(objects) if o["box_index"] is not None}
        R, t = C.look_at(np.add(cam["eye"], spec.camera_offset[:3]), np.add(cam["target"], spec.camera_offset[3:]))
        objs = facts_from_truth(truth, R, t)
        index = int(Path(rel_dir).name)
        exprs = [e for e in expressions_for_scene(objs, GenCfg.from_dict(cc), np.random.default_rng([seed, index, 7]))
                 if e.target in box_of]
        if [e.text for e in exprs] != [x for _, x in recs]:
            bad += 1
            print(f"{rel_dir}: regenerated expressions differ from the manifest; left as it is", file=sys.stderr)
            continue
        notes = expression_notes([i for i, _ in recs], exprs, objs, box_of)
        (d / "expressions.json").write_text(json.dumps(notes, indent=1))
    print(f"{len(texts) - bad} of {len(texts)} scenes updated")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
