"""`./ingress calibrate --data DIR`: fit the grounding distribution's temperatures and the ask threshold on val."""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("calibrate",
                        help="fit the grounding probabilities (temperature scaling) and the ask threshold on val")
    p.add_argument("--data", default=None, help="corpus folder with manifest.jsonl (its val split is used)")
    p.add_argument("--split", default="val", help="split to fit on (never a test split)")
    p.add_argument("--limit", type=int, default=None,
                   help="at most this many items (the first of the split; default: every item of it)")
    p.add_argument("--out", default="models/calibration.json", help="the fitted file (beside the checkpoints)")
    p.add_argument("--coverage", type=float, default=0.99,
                   help="share of val items whose candidate set holds the target")
    p.add_argument("--write-config", action="store_true",
                   help="also write the chosen threshold into config/grounding.yaml (decision.ask_below)")
    p.add_argument("--items", default=None, help="also write the per-item scores here (JSON)")
    p.add_argument("--from-items", default=None,
                   help="fit on scores written by --items instead of grounding --data again")
    return "calibrate"


def run(args: argparse.Namespace) -> int:
    if args.split in ("testA", "testB"):
        raise InputError("calibrate on val (or a dev set), never on a test split")
    if not 0 < args.coverage < 1:
        raise InputError("--coverage must be between 0 and 1")
    if args.limit is not None and args.limit < 20:
        raise InputError("--limit must be at least 20")
    from .. import config
    from ..evaluation.calibration_fit import collect, fit
    from ..grounding.pipeline import Grounder
    cfg = config.load("grounding")
    risk = float(cfg["decision"]["max_wrong_share"])
    if args.from_items:
        items = json.loads(Path(args.from_items).read_text())
    elif args.data:
        items = collect(Grounder(), args.data, args.split, args.limit)
    else:
        raise InputError("give --data DIR (or --from-items JSON)")
    cal = fit(items, risk, args.coverage, " ".join(["ingress"] + sys.argv[1:]))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(cal.to_json() + "\n")
    f = cal.fitted
    at = f["at_threshold"]
    print(f"temperatures: self {cal.t_self:.3f}, relational {cal.t_relational:.3f}, plain {cal.t_plain:.3f}; "
          f"candidate share {cal.candidate_share:.3f} (coverage {args.coverage:.2f})")
    print(f"ECE on {f['unambiguous']} unambiguous {args.split} items: {f['ece_before']:.3f} -> {f['ece_after']:.3f}; "
          f"NLL {f['nll_before']:.3f} -> {f['nll_after']:.3f}")
    print("decision model: " + ", ".join(f"{k} {v:+.2f}" for k, v in cal.act["weights"].items()) +
          f", bias {cal.act['bias']:+.2f}")
    print(f"ask below {f['ask_below']:.4f} (acting wrongly <= {100 * risk:.1f} %): asked {100 * at['asked']:.1f} %, "
          f"right without asking {100 * at['right_without_asking']:.1f} %, wrong without asking "
          f"{100 * at['wrong_without_asking']:.1f} %, ambiguous asked {100 * at['ambiguous_asked']:.1f} %")
    if args.items:
        Path(args.items).write_text(json.dumps(items))
    if args.write_config:
        write_threshold(config.CONFIG_DIR / "grounding.yaml", f["ask_below"])
    print(f"wrote {out}")
    return 0


def write_threshold(path: Path, value: float) -> None:
    """Replaces the number of `ask_below:` in the YAML, keeping its comment and every other line."""
    text = path.read_text()
    def put(m):  # the number in the same width as before where it fits, so a comment stays in its column
        if not m.group(3):
            return m.group(1) + f"{value:.4f}"
        return m.group(1) + f"{value:.4f}".ljust(len(m.group(2) + m.group(3)) - 1) + " "
    # [ \t], not \s: the line's end and the next line are not the number's padding
    new, n = re.subn(r"^([ \t]*ask_below:[ \t]*)([0-9.eE+-]+)([ \t]*)", put, text, count=1, flags=re.M)
    if n != 1:
        raise InputError(f"{path} has no decision.ask_below line to write")
    path.write_text(new)
    print(f"wrote ask_below {value:.4f} into {path}")
