"""Validation figures of S-/R-LSTM checkpoints (the split to tune on; model-report measures the test splits).

    .venv/bin/python scripts/val_metrics.py --data data/corpus [--slstm models/slstm.pt] [--rlstm models/rlstm.pt]
        [--split val] [--skip-slstm] [--limit 2000] [--by-relation]

Prints the same figures as models/README.md (training/metrics.py), and with --by-relation, per relation of the
corpus's expressions.json, where the R-LSTM goes wrong (R' = the description pool, as in the pair figure):
  pair      the lowest-loss pair has the target as its referent (the pair figure)
  features  the target's pair features say what the corpus says: closer/farther counts with the true landmark,
            left/right/front/back ranks in the pool (relations with such a feature only)
  ref|lm    with the true landmark as the context, the target is the best referent
  lm|ref    with the target as the referent, the true landmark is the best context"""
from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))


RANK_FEATURE = {"closest_to": ("closer", 0), "farthest_from": ("farther", 0), "leftmost": ("left_rank", 0),
                "rightmost": ("right_rank", 0), "frontmost": ("front_rank", 0), "backmost": ("behind_rank", 0)}


def by_relation(slstm, rlstm, rs, limit: int) -> None:
    import numpy as np
    import torch

    from ingress_ros1.models.pair_features import LAYOUT, pair_features
    from ingress_ros1.training.metrics import pair_losses, relational_pairs
    from ingress_ros1.training.regions import oracle_set
    st = defaultdict(Counter)
    with torch.no_grad():
        for im, rec, refs, ctxs, fr, fc, g in relational_pairs(slstm, rs, limit):
            note = im.notes.get(rec.id, {})
            rel, lms = note.get("relation", "?"), note.get("landmarks") or []
            S = oracle_set(im, rec)
            rr, cc, cel = pair_losses(slstm, rlstm, im, rec, refs, ctxs, fr, fc, g, S)
            s = st[rel]
            s["n"] += 1
            s["pair"] += rr[cel.argmin()] == rec.target
            mine = np.flatnonzero(rr == rec.target)
            if rel in RANK_FEATURE:
                block, slot = RANK_FEATURE[rel]
                c = lms[0] if lms else -1
                f = pair_features(im.boxes, g, [rec.target], [c], S, im.width, im.height)[0]
                s["features"] += f[LAYOUT[block]][slot] == 1
                s["with_feature"] += 1
            if lms:
                at_lm = np.flatnonzero(cc == lms[0])
                s["ref|lm"] += rr[at_lm[cel[at_lm].argmin()]] == rec.target
                s["lm|ref"] += cc[mine[cel[mine].argmin()]] in lms
                s["with_landmark"] += 1
    pc = lambda k, d: f"{100 * k / d:5.1f} %" if d else "      -"
    print(f"{'relation':16s} {'n':>5s}  {'pair':>7s}  {'features':>8s}  {'ref|lm':>7s}  {'lm|ref':>7s}")
    for rel, s in sorted(st.items(), key=lambda x: -x[1]["n"]):
        print(f"{rel:16s} {s['n']:5d}  {pc(s['pair'], s['n'])}  {pc(s['features'], s['with_feature']):>8s}  "
              f"{pc(s['ref|lm'], s['with_landmark'])}  {pc(s['lm|ref'], s['with_landmark'])}")


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default="data/corpus")
    ap.add_argument("--slstm", default="models/slstm.pt")
    ap.add_argument("--rlstm", default="models/rlstm.pt")
    ap.add_argument("--split", default="val")
    ap.add_argument("--skip-slstm", action="store_true")
    ap.add_argument("--skip-rlstm", action="store_true")
    ap.add_argument("--by-relation", action="store_true")
    ap.add_argument("--limit", type=int, default=2000)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    import torch

    from ingress_ros1.models import checkpoint
    from ingress_ros1.training import metrics
    from ingress_ros1.training.regions import load
    torch.set_num_threads(a.threads)
    if a.split in ("testA", "testB"):
        print("refusing: tune on val (or train), never on the test splits", file=sys.stderr)
        return 2
    t0 = time.time()
    s, _ = checkpoint.load(Path(a.slstm), "slstm")
    rs = load(a.data, [a.split], progress=False)
    out = {}
    if not a.skip_slstm:
        out.update({k: v for k, v in metrics.slstm_metrics(s, rs).items() if k != "examples"})
    if not a.skip_rlstm:
        r, _ = checkpoint.load(Path(a.rlstm), "rlstm")
        out.update(metrics.rlstm_metrics(s, r, rs, a.limit))
    print(json.dumps({"split": a.split, "slstm": a.slstm, "rlstm": a.rlstm, **out,
                      "seconds": round(time.time() - t0, 1)}))
    if a.by_relation and not a.skip_rlstm:
        by_relation(s, r, rs, a.limit)
    return 0


if __name__ == "__main__":
    sys.exit(main())
