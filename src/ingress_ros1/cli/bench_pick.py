"""`./ingress bench-pick --scenes N [--json OUT]`: MICO pick success, PutIt error, planning time, timing vs baseline.

One object per seeded scene (index seed mod count); a pick counts when the object rose >= lifted_min and is still
held after hold_check_time; the object is then put back where it was and the placement error measured.
"""
from __future__ import annotations

import argparse
import collections
import json
from pathlib import Path
import time

import numpy as np

from ..errors import InputError
from ..evaluation.pick_report import failure_reason


def add_parser(subs) -> str:
    p = subs.add_parser("bench-pick", help="benchmark the simulated MICO: pick success, PutIt error, planning time")
    p.add_argument("--scenes", type=int, default=200, help="number of seeded scenes (one pick each)")
    p.add_argument("--first-seed", type=int, default=0, help="seed of the first scene")
    p.add_argument("--json", default=None, help="write the figures and per-scene rows to this JSON file")
    p.add_argument("--report", default=None, help="rewrite the MICO section of this BENCHMARKS.md with the figures")
    p.add_argument("--from-json", default=None, help="no picking: write --report from a JSON an earlier run wrote")
    return "bench-pick"


def run(args: argparse.Namespace) -> int:
    if args.from_json:
        if not args.report:
            raise InputError("--from-json needs --report (the BENCHMARKS.md to write)")
        try:
            d = json.loads(Path(args.from_json).read_text())
            figs, rows = d["figures"], d["rows"]
        except (OSError, ValueError, KeyError) as e:
            raise InputError(f"cannot read bench-pick results from '{args.from_json}': {e}") from None
        return _report(args, figs, rows, d.get("command", "ingress bench-pick"))
    if args.scenes < 1:
        raise InputError("--scenes must be at least 1")
    from ..robot.executor import PutGoal
    from ..robot.scenario import Scenario
    sc = Scenario()
    rows = []
    t0 = time.time()
    try:
        for seed in range(args.first_seed, args.first_seed + args.scenes):
            sc.load_seed(seed)
            i = seed % len(sc.truth)
            o = sc.truth[i]
            start = sc.T_base_world @ np.r_[sc.position(o.body_id), 1]
            row = {"seed": seed, "object": i, "what": f"{o.size} {o.category}", "visible": o.visible_pixels > 0}
            out = sc.pick(i)
            r = out.result
            row.update(picked=bool(r.success and out.held), message=r.message, lifted=round(out.lifted, 4),
                       planning_ms=round(r.planning_time * 1000, 1), grasp=r.grasp.kind if r.grasp else None,
                       duration=round(r.trajectory_time, 3), baseline=round(r.baseline_time, 3))
            if row["picked"]:
                target = np.array([start[0], start[1], 0.0])
                pr = sc.executor.put_it(PutGoal(point=target.tolist()))
                sc.arm.step(1.0)
                end = sc.T_base_world @ np.r_[sc.position(o.body_id), 1]
                row.update(placed=pr.success, place_message=pr.message,
                           place_error=round(float(np.hypot(*(end[:2] - target[:2]))), 4) if pr.success else None,
                           place_seen=[round(e, 4) for e in pr.place_errors], pushes=pr.pushes)
            rows.append(row)
            print(f"seed {seed}: {row['what']}: {'picked' if row['picked'] else 'FAILED: ' + r.message[:90]}"
                  + (f", placed {row['place_error'] * 100:.1f} cm off" if row.get("place_error") is not None else ""),
                  flush=True)
    finally:
        sc.close()
    figs = summarise(rows)
    figs["wall_s"] = round(time.time() - t0, 1)
    from ..evaluation.pick_report import commit
    figs["commit"] = commit()  # the code that ran, so a report written later from the JSON names it
    print(json.dumps(figs, indent=1))
    command = f"ingress bench-pick --scenes {args.scenes}" + (f" --first-seed {args.first_seed}" if args.first_seed else "")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"figures": figs, "rows": rows, "command": command}, f, indent=1)
    return _report(args, figs, rows, command) if args.report else 0


def _report(args: argparse.Namespace, figs: dict, rows: list, command: str) -> int:
    from ..evaluation import pick_report
    pick_report.write(Path(args.report), figs, rows, command)
    print(f"[bench-pick] wrote the MICO section of {args.report}")
    return 0


def summarise(rows) -> dict:
    n = len(rows)
    picked = [r for r in rows if r["picked"]]
    vis = [r for r in rows if r["visible"]]
    errs = [r["place_error"] for r in picked if r.get("place_error") is not None]
    plan = [r["planning_ms"] for r in rows if r["grasp"]]
    ratio = [r["duration"] / r["baseline"] for r in rows if r["grasp"] and r["baseline"] > 0]
    fails = collections.Counter(failure_reason(r["message"]) for r in rows if not r["picked"])
    return {
        "scenes": n, "picked": len(picked), "success_rate": round(len(picked) / n, 3),
        "visible": len(vis), "success_rate_visible": round(sum(r["picked"] for r in vis) / max(len(vis), 1), 3),
        "placed": len(errs), "place_error_mean_cm": round(100 * float(np.mean(errs)), 2) if errs else None,
        "place_error_p95_cm": round(100 * float(np.percentile(errs, 95)), 2) if errs else None,
        "planning_ms_p50": round(float(np.median(plan)), 1) if plan else None,
        "planning_ms_p95": round(float(np.percentile(plan, 95)), 1) if plan else None,
        "duration_vs_baseline_mean": round(float(np.mean(ratio)), 3) if ratio else None,
        "grasps": dict(collections.Counter(r["grasp"] for r in picked)),
        "checked": sum(bool(r.get("place_seen")) for r in picked), "pushed": sum(r.get("pushes", 0) > 0 for r in picked),
        "pushes": sum(r.get("pushes", 0) for r in picked),
        "failures": dict(fails.most_common()),
    }
