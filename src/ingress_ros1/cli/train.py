"""`./ingress train slstm|rlstm --data DIR --out FILE`: train a grounding network (resumable, with a loss curve)."""
from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("train", help="train the S-LSTM or R-LSTM on a manifest dataset")
    p.add_argument("model", choices=["slstm", "rlstm"])
    p.add_argument("--data", required=True, help="dataset folder with manifest.jsonl")
    p.add_argument("--out", required=True, help="checkpoint to write (.pt); FILE.state is the resumable state")
    p.add_argument("--slstm", default="models/slstm.pt",
                   help="(rlstm) the trained S-LSTM whose region features it uses")
    p.add_argument("--epochs", type=int, default=None, help="override config/training.yaml")
    p.add_argument("--seed", type=int, default=None, help="override config/training.yaml")
    p.add_argument("--max-images", type=int, default=None,
                   help="train on the first N training images only (smoke runs)")
    p.add_argument("--fresh", action="store_true", help="ignore FILE.state and start from scratch")
    p.add_argument("--no-progress", action="store_true", help="no progress bars (logs)")
    return "train"


def run(args: argparse.Namespace) -> int:
    import torch

    from .. import config
    cfg = config.load("training")
    torch.set_num_threads(int(cfg["threads"]))
    seed = cfg["seed"] if args.seed is None else args.seed
    out = Path(args.out)
    if args.epochs is not None and args.epochs < 1:
        raise InputError("--epochs must be at least 1")
    if not out.parent.exists():
        raise InputError(f"output folder '{out.parent}' does not exist")
    if args.model == "slstm":
        from ..training.train_slstm import train
        extra = train(args.data, out, cfg["slstm"], seed, not args.no_progress, args.epochs, args.max_images,
                      args.fresh)
    else:
        from ..training.train_rlstm import train
        extra = train(args.data, out, Path(args.slstm), cfg["rlstm"], seed, not args.no_progress, args.epochs,
                      args.max_images, args.fresh)
    h = extra["history"][-1]
    print(f"wrote {out} (vocabulary {extra['vocab_size']} words; final train loss {h['train_loss']:.4f}, "
          f"val loss {h['val_loss']:.4f}) and {out.with_suffix('.png')}")
    return 0
