"""`./ingress model-report`: held-out figures of the trained networks, written as models/README.md."""
from __future__ import annotations

import argparse
import time
from pathlib import Path


def add_parser(subs) -> str:
    p = subs.add_parser("model-report", help="measure the trained S-/R-LSTM on the test splits; write models/README.md")
    p.add_argument("--data", required=True, help="dataset folder (manifest.jsonl) the models were trained on")
    p.add_argument("--slstm", default="models/slstm.pt")
    p.add_argument("--rlstm", default="models/rlstm.pt")
    p.add_argument("--out", default="models/README.md")
    return "model-report"


def run(args: argparse.Namespace) -> int:
    import json

    import torch

    from .. import config
    from ..models import checkpoint
    from ..training import metrics
    from ..training.regions import load
    torch.set_num_threads(int(config.load("training")["threads"]))
    s, s_extra = checkpoint.load(Path(args.slstm), "slstm")
    r, r_extra = checkpoint.load(Path(args.rlstm), "rlstm")
    rows = {}
    for split in ("testA", "testB"):
        rs = load(args.data, [split], progress=False, mask_height_m=s.mask_height_m)
        rows[split] = {**metrics.slstm_metrics(s, rs), **metrics.rlstm_metrics(s, r, rs)}
    both = load(args.data, ["testA", "testB"], progress=False, mask_height_m=s.mask_height_m)
    rows["testA+testB"] = {**metrics.slstm_metrics(s, both), **metrics.rlstm_metrics(s, r, both)}
    info_path = Path(args.data) / "info.json"
    info = json.loads(info_path.read_text()) if info_path.exists() else {}
    size = lambda p: Path(p).stat().st_size / 1e6
    tcfg = config.load("training")
    pct = lambda v: f"{100 * v:.1f} %"
    lines = [
        "# Shipped grounding networks",
        "",
        "Trained by this project on its own rendered corpus (`make models` rebuilds data and both checkpoints from",
        "scratch). This file is written by `./ingress model-report`; do not edit it by hand.",
        "",
        "| file | network | size | vocabulary | training data | epochs | training time (2-core CPU) |",
        "|---|---|---|---|---|---|---|",
        f"| slstm.pt | S-LSTM: CNN region encoder + LSTM captioner | {size(args.slstm):.1f} MB | "
        f"{s_extra['vocab_size']} words | {s_extra.get('train_regions', '?')} regions (descriptions + self "
        f"expressions) | {len(s_extra['history'])} | {s_extra.get('train_seconds', 0) / 60:.1f} min |",
        f"| rlstm.pt | R-LSTM: pair-conditioned LSTM, MIL negative-bag-margin loss | {size(args.rlstm):.1f} MB | "
        f"{r_extra['vocab_size']} words | {r_extra.get('train_examples', '?')} relational expressions | "
        f"{len(r_extra['history'])} | {r_extra.get('train_seconds', 0) / 60:.1f} min |",
        "",
        f"Data: `{info.get('command', '?').split('cli/__main__.py ')[-1]}` ({info.get('scenes', '?')} scenes, "
        f"{info.get('expressions', '?')} expressions, vocabulary {info.get('vocabulary_size', '?')} words).",
        f"Settings: config/training.yaml (S-LSTM: Adam lr {tcfg['slstm']['lr']}, batch {tcfg['slstm']['batch']} "
        f"regions; R-LSTM: {tcfg['rlstm']['optimizer']} lr {tcfg['rlstm']['lr']}, batch {tcfg['rlstm']['batch']}, "
        f"margin {tcfg['rlstm']['margin']}, landmark prior weight {r.landmark_prior}, landmark phrases scored up to "
        f"{r.landmark_max_loss} nats, a region context without one costs {r.landmark_none_penalty}"
        f"{', conditioning also added to the word logits (cond_skip)' if r.lm.skip is not None else ''}). Seed "
        f"{s_extra['seed']}.", "", "## Held-out figures (test splits, never used for training or tuning)",
        "",
        "| figure | goal | testA | testB | testA+testB |",
        "|---|---|---|---|---|",
    ]
    for key, name, goal in (("caption_category_acc", "S-LSTM greedy caption names the right category", ">= 90 %"),
                            ("caption_colour_acc", "S-LSTM greedy caption names the right colour", ">= 90 %"),
                            ("self_rank_top1", "lowest S-LSTM CEL of a self-referential expression is its target",
                             ">= 90 %"),
                            ("pair_top1_oracle_set",
                             "R-LSTM lowest-loss pair has the right referent (R' = description pool)", ">= 85 %"),
                            ("pair_top1_all_set", "R-LSTM lowest-loss pair has the right referent (R' = all regions)",
                             "-")):
        cells = " | ".join(pct(rows[k][key]) for k in ("testA", "testB", "testA+testB"))
        lines.append(f"| {name} | {goal} | {cells} |")
    n = rows["testA+testB"]
    lines += ["", "R-LSTM pairs are formed as the grounding pipeline forms them: referent R in R', context any other "
              "region or the whole image, and a pair's loss is the R-LSTM's CEL plus the checkpoint's landmark prior "
              "weight x the landmark prior of the context: the S-LSTM's loss of the expression's landmark phrase on "
              "it, or, for an expression without one, a penalty on every region context, so that its context is the "
              "image (models/landmark_prior.py). "
              "R' = description pool is a perfect first stage: the regions that the "
              "referent's own words match (\"the blue item on the far left\" -> the blue objects; the corpus records "
              "it in expressions.json); R' = all regions is no first stage."]
    lines += ["", f"Counts (testA+testB): {n['regions']} regions, {n['self_expressions']} self-referential and "
              f"{n['relational_expressions']} relational expressions.", "",
              "Example greedy captions: " + "; ".join(f'"{c}"' for c in n["examples"][:6]) + ".", "",
              f"Measured {time.strftime('%Y-%m-%d')} with `./ingress model-report --data {args.data}`.", ""]
    Path(args.out).write_text("\n".join(lines))
    print("\n".join(lines))
    return 0
