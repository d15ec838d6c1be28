"""`./ingress eval DATASET`: grounding accuracy on a manifest dataset, per split and expression kind."""
from __future__ import annotations

import argparse
import json
from pathlib import Path


def add_parser(subs) -> str:
    p = subs.add_parser("eval", help="grounding accuracy (IoU > 0.5) on a manifest dataset")
    p.add_argument("dataset", help="folder with manifest.jsonl")
    p.add_argument("--proposals", default="given", choices=["given", "auto"])
    p.add_argument("--method", default="ingress", choices=["ingress", "s-ingress", "baseline", "exhaustive"])
    p.add_argument("--split", default=None, help="evaluate one split only (any split the manifest names)")
    p.add_argument("--limit", type=int, default=None, help="first N records only")
    p.add_argument("--json", default=None, help="write the full result (with per-item records) here")
    p.add_argument("--no-progress", action="store_true")
    return "eval"


def run(args: argparse.Namespace) -> int:
    from .. import config
    from ..evaluation.accuracy import evaluate, format_table
    from ..evaluation.samples import read_dataset
    from ..grounding.perspective import viewpoints_from_world
    from ..grounding.pipeline import Grounder
    read_dataset(args.dataset)  # bad paths fail before the models load
    res = evaluate(Grounder(), args.dataset, args.proposals, args.method, args.split, args.limit,
                   not args.no_progress, viewpoints_from_world(config.load("world")))
    print(format_table(res))
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=1))
    return 0
