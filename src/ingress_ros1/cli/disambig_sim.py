"""`./ingress disambig-sim DATASET`: questions until the right object, INGRESS vs a pointing baseline."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("disambig-sim", help="disambiguation study with a simulated user")
    p.add_argument("dataset", help="folder with manifest.jsonl (test splits are used)")
    p.add_argument("--correction-share", type=float, default=0.79, help="share of 'no' answers with a correction")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--limit", type=int, default=None, help="at most N trials")
    p.add_argument("--json", default=None)
    p.add_argument("--no-progress", action="store_true")
    return "disambig-sim"


def run(args: argparse.Namespace) -> int:
    if not 0 <= args.correction_share <= 1:
        raise InputError("--correction-share must be between 0 and 1")
    from ..evaluation.disambiguation import study
    from ..evaluation.samples import read_dataset
    from ..grounding.pipeline import Grounder
    read_dataset(args.dataset)
    r = study(Grounder(), args.dataset, args.correction_share, args.seed, args.limit, not args.no_progress)
    print(f"{r['trials']} trials (mean {r['mean_lookalikes']:.1f} look-alikes), corrections in "
          f"{100 * r['correction_share']:.0f} % of 'no' answers")
    print(f"INGRESS : {r['ingress']['mean_questions']:.2f} questions per solved trial, "
          f"{100 * r['ingress']['solved_share']:.1f} % solved")
    print(f"baseline: {r['baseline']['mean_questions']:.2f} questions ('do you mean this object?'), 100 % solved")
    for ex in r["examples"][:2]:
        print(f"  e.g. user: pick up {ex['command']} | " + " | ".join(ex["transcript"]))
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1))
    return 0
