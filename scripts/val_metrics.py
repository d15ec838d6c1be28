"""Validation figures of S-/R-LSTM checkpoints (the split to tune on; model-report measures the test splits).

    .venv/bin/python scripts/val_metrics.py --data data/corpus [--slstm models/slstm.pt] [--rlstm models/rlstm.pt]
        [--split val] [--skip-slstm] [--limit 2000] [--by-relation]

Prints the same figures as models/README.md (training/metrics.py), and with --by-relation the R-LSTM pair
figure (R' = the oracle first stage's set) per relation of the corpus's expressions.json."""
from __future__ import annotations

import argparse
import json
import sys
import time
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))


def by_relation(slstm, rlstm, rs, root: Path, limit: int):
    from ingress_ros1.training.metrics import lowest_loss_referent, relational_pairs
    from ingress_ros1.training.regions import oracle_set
    rel_of = {}
    for im in rs.images:
        p = root / Path(im.image).parent / "expressions.json"
        if p.exists():
            rel_of.update({e["id"]: e["relation"] for e in json.loads(p.read_text())})
    ok, cnt = defaultdict(int), defaultdict(int)
    for im, rec, refs, ctxs, fr, fc, g in relational_pairs(slstm, rs, limit):
        rel = rel_of.get(rec.id, "?")
        cnt[rel] += 1
        ok[rel] += lowest_loss_referent(rlstm, im, rec, refs, ctxs, fr, fc, g, oracle_set(im, rec)) == rec.target
    for rel in sorted(cnt, key=lambda r: -cnt[r]):
        print(f"  {rel:16s} {cnt[rel]:5d}  {100 * ok[rel] / cnt[rel]:5.1f} %")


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
        by_relation(s, r, rs, Path(a.data), a.limit)
    return 0


if __name__ == "__main__":
    sys.exit(main())
