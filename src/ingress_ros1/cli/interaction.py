"""`./ingress interaction DATASET`: when the robot asks, and how well its questions work (evaluation/interaction.py)."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("interaction", help="asked / right / wrong without asking, dialogues on ambiguous items, "
                                            "question truth; calibrated rule vs the paper's")
    p.add_argument("dataset", help="folder with manifest.jsonl (its test splits are used)")
    p.add_argument("--limit", type=int, default=None, help="at most N unambiguous and N ambiguous items")
    p.add_argument("--correction-share", type=float, default=0.79,
                   help="share of the simulated user's 'no' answers with a correction")
    p.add_argument("--splits", default="testA,testB",
                   help="the splits to study, comma-separated (val to study the set the threshold is chosen on)")
    p.add_argument("--json", default=None, help="write every figure here")
    p.add_argument("--report", default=None, help="also rewrite the Interaction section of this BENCHMARKS.md")
    p.add_argument("--no-progress", action="store_true")
    return "interaction"


def run(args: argparse.Namespace) -> int:
    if not 0 <= args.correction_share <= 1:
        raise InputError("--correction-share must be between 0 and 1")
    if args.limit is not None and args.limit < 1:
        raise InputError("--limit must be at least 1")
    from ..evaluation import interaction_report
    from ..evaluation.interaction import study
    from ..evaluation.samples import read_dataset
    from ..grounding.pipeline import Grounder
    splits = tuple(s for s in args.splits.split(",") if s)
    _, records = read_dataset(args.dataset)
    missing = [s for s in splits if not any(r.split == s for r in records)]
    if not splits or missing:
        raise InputError(f"{args.dataset} has no records of split(s) {', '.join(missing) or '(none given)'}")
    r = study(Grounder(), args.dataset, (args.correction_share, 0.0), args.limit, progress=not args.no_progress,
              splits=splits)
    print(summary_lines(r))
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1))
    if args.report:
        out = Path(args.report)
        interaction_report.plot(r, out.parent / "figures" / "risk_coverage.png")
        cmd = f"./ingress interaction {args.dataset}" + (f" --limit {args.limit}" if args.limit else "")
        interaction_report.write(out, interaction_report.section(r, cmd))
        print(f"wrote the Interaction section of {out} and {out.parent / 'figures' / 'risk_coverage.png'}")
    return 0


def summary_lines(r) -> str:
    lines = [f"{r['unambiguous_items']} unambiguous, {r['ambiguous_items']} ambiguous items; ask below "
             f"{r['ask_below']:.3f}"]
    for name in ("calibrated", "paper"):
        s = r[name]
        u = s[f"user_{r['correction_share']}"]
        y = s.get("user_0.0", u)
        lines.append(f"{name:10s}: unambiguous asked {100 * s['asked']:.1f} %, right without asking "
                     f"{100 * s['right_without_asking']:.1f} %, wrong without asking "
                     f"{100 * s['wrong_without_asking']:.1f} % | ambiguous asked {100 * u['asked']:.1f} %, solved "
                     f"{100 * u['solved']:.1f} % in {u['mean_questions']:.2f} questions (yes/no user "
                     f"{100 * y['solved']:.1f} %, {y['mean_questions']:.2f}) | questions true "
                     f"{100 * s['questions_true']:.1f} % of {s['questions_judged']}")
    return "\n".join(lines)
