"""`./ingress bench-pick --scenes N [--json OUT]`: MICO pick success, PutIt error, planning time, timing vs baseline.

One object per seeded scene (index seed mod count); a pick counts when the object rose >= lifted_min and is still
held after hold_check_time; the object is then put back where it was and the placement error measured between the
centre of its shape before the pick and after the placement (SimWorld.shape_centre).
"""
from __future__ import annotations

import argparse
import collections
import json
from pathlib import Path
import time

import numpy as np

from ..errors import InputError
from ..evaluation.pick_report import pick_failure


def add_parser(subs) -> str:
    p = subs.add_parser("bench-pick", help="benchmark the simulated MICO: pick success, PutIt error, planning time")
    p.add_argument("--scenes", type=int, default=200, help="number of seeded scenes (one pick each)")
    p.add_argument("--first-seed", type=int, default=0, help="seed of the first scene")
    p.add_argument("--json", default=None, help="write the figures and per-scene rows to this JSON file")
    p.add_argument("--report", default=None, help="rewrite the MICO section of this BENCHMARKS.md with the figures")
    p.add_argument("--from-json", nargs="+", default=None,
                   help="no picking: write --report from JSONs earlier runs wrote (one seed range each, side by side; "
                        "A.json+B.json: runs of adjacent seeds as one range)")
    return "bench-pick"


def _read(path: str) -> dict:
    """One run from a JSON bench-pick wrote, or from several joined by '+' (adjacent seeds run in parallel)."""
    if "+" in path:
        parts = [_read(p) for p in path.split("+")]
        rows = sorted((r for part in parts for r in part["rows"]), key=lambda r: r.get("seed", 0))
        seeds = [r.get("seed", 0) for r in rows]
        if len(set(seeds)) != len(seeds):
            raise InputError(f"'{path}': the joined runs share seeds")
        figs = summarise(rows)
        figs["wall_s"] = round(sum(p["figures"].get("wall_s", 0.0) for p in parts), 1)
        figs["first_seed"] = min(seeds)
        figs["commit"] = ",".join(dict.fromkeys(str(p["figures"].get("commit", "unknown")) for p in parts))
        cmd = f"ingress bench-pick --scenes {len(rows)}" + (f" --first-seed {min(seeds)}" if min(seeds) else "")
        return {"figures": figs, "rows": rows, "command": cmd + f" (as {len(parts)} runs in parallel)"}
    try:
        d = json.loads(Path(path).read_text())
        return {"figures": d["figures"], "rows": d["rows"], "command": d.get("command", "ingress bench-pick")}
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise InputError(f"cannot read bench-pick results from '{path}': {e}") from None


def pick_scene(sc, seed: int, put_back: bool = True) -> dict:
    """One bench scene in a fresh physics client: pick object (seed mod count), then put it back where it was."""
    from ..robot.goals import PutGoal
    sc.load_seed(seed, fresh=True)
    i = seed % len(sc.truth)
    o = sc.truth[i]
    start = sc.T_base_world @ np.r_[sc.world.shape_centre(o.body_id), 1]  # the shape's centre, not its body origin
    row = {"seed": seed, "object": i, "what": f"{o.size} {o.category}", "visible": o.visible_pixels > 0}
    out = sc.pick(i)
    r = out.result
    row.update(picked=bool(r.success and out.held), refused=bool(r.refused), message=r.message,
               hold_failed=bool(r.success and not out.held),
               lifted=round(out.lifted, 4), planning_ms=round(r.planning_time * 1000, 1),
               planning_cpu_ms=round(r.planning_cpu_time * 1000, 1),
               grasp=r.grasp.kind if r.grasp else None, duration=round(r.trajectory_time, 3),
               baseline=round(r.baseline_time, 3))
    if row["picked"] and put_back:
        target = np.array([start[0], start[1], 0.0])
        pr = sc.executor.put_it(PutGoal(point=target.tolist()))
        sc.arm.step(1.0)
        end = sc.T_base_world @ np.r_[sc.world.shape_centre(o.body_id), 1]
        row.update(placed=pr.success, place_message=pr.message,
                   place_error=round(float(np.hypot(*(end[:2] - target[:2]))), 4) if pr.success else None,
                   place_seen=[round(e, 4) for e in pr.place_errors], pushes=pr.pushes)
    row["final_xyz"] = [round(float(v), 4) for v in sc.world.shape_centre(o.body_id)]  # world frame
    return row


def run(args: argparse.Namespace) -> int:
    if args.from_json:
        if not args.report:
            raise InputError("--from-json needs --report (the BENCHMARKS.md to write)")
        return _report(args, [_read(p) for p in args.from_json])
    if args.scenes < 1:
        raise InputError("--scenes must be at least 1")
    if args.first_seed < 0:
        raise InputError("--first-seed must be 0 or more")
    from ..robot.scenario import Scenario
    sc = Scenario()
    rows = []
    t0 = time.time()
    try:
        for seed in range(args.first_seed, args.first_seed + args.scenes):
            row = pick_scene(sc, seed)
            rows.append(row)
            if args.json:  # the rows so far, so that a run cut short still leaves its scenes (marked partial)
                _dump(args.json, dict(summarise(rows), wall_s=round(time.time() - t0, 1), partial=True), rows, "")
            r = row["message"]
            print(f"seed {seed}: {row['what']}: "
                  + ("picked" if row["picked"] else ("REFUSED: " if row["refused"] else "FAILED: ") + r[:90])
                  + (f", placed {row['place_error'] * 100:.1f} cm off" if row.get("place_error") is not None else ""),
                  flush=True)
    finally:
        sc.close()
    figs = summarise(rows)
    figs["wall_s"] = round(time.time() - t0, 1)
    figs["first_seed"] = args.first_seed
    from ..evaluation.pick_report import commit
    figs["commit"] = commit()  # the code that ran, so a report written later from the JSON names it
    print(json.dumps(figs, indent=1))
    command = f"ingress bench-pick --scenes {args.scenes}" + (
        f" --first-seed {args.first_seed}" if args.first_seed else "")
    run_ = {"figures": figs, "rows": rows, "command": command}
    if args.json:
        _dump(args.json, figs, rows, command)
    return _report(args, [run_]) if args.report else 0


def _dump(path: str, figs: dict, rows: list, command: str) -> None:
    tmp = f"{path}.tmp"
    with open(tmp, "w") as f:
        json.dump({"figures": figs, "rows": rows, "command": command}, f, indent=1)
    Path(tmp).replace(path)


def _report(args: argparse.Namespace, runs: list) -> int:
    from ..evaluation import pick_report
    pick_report.write(Path(args.report), runs)
    print(f"[bench-pick] wrote the MICO section of {args.report}")
    return 0


def summarise(rows) -> dict:
    n = len(rows)
    picked = [r for r in rows if r["picked"]]
    vis = [r for r in rows if r["visible"]]
    errs = [r["place_error"] for r in picked if r.get("place_error") is not None]
    plan = [r["planning_ms"] for r in rows if r["grasp"]]
    cpu = [r["planning_cpu_ms"] for r in rows if r["grasp"] and "planning_cpu_ms" in r]
    ratio = [r["duration"] / r["baseline"] for r in rows if r["grasp"] and r["baseline"] > 0]
    fails = collections.Counter(pick_failure(r) for r in rows if not r["picked"])
    per_cat = collections.defaultdict(lambda: {"tried": 0, "picked": 0, "refused": 0})
    per_grasp = collections.defaultdict(lambda: {"tried": 0, "picked": 0})
    for r in rows:
        c = per_cat[r["what"].split(" ", 1)[1]]
        c["tried"] += 1
        c["picked"] += int(r["picked"])
        c["refused"] += int(bool(r.get("refused")))
        if r["grasp"]:
            per_grasp[r["grasp"]]["tried"] += 1
            per_grasp[r["grasp"]]["picked"] += int(r["picked"])
    return {
        "scenes": n, "picked": len(picked), "success_rate": round(len(picked) / n, 3),
        "refused": sum(bool(r.get("refused")) for r in rows),
        "visible": len(vis), "success_rate_visible": round(sum(r["picked"] for r in vis) / max(len(vis), 1), 3),
        "placed": len(errs), "place_error_mean_cm": round(100 * float(np.mean(errs)), 2) if errs else None,
        "place_error_p95_cm": round(100 * float(np.percentile(errs, 95)), 2) if errs else None,
        "planning_ms_p50": round(float(np.median(plan)), 1) if plan else None,
        "planning_ms_p95": round(float(np.percentile(plan, 95)), 1) if plan else None,
        "planning_cpu_ms_p50": round(float(np.median(cpu)), 1) if cpu else None,
        "planning_cpu_ms_p95": round(float(np.percentile(cpu, 95)), 1) if cpu else None,
        "duration_vs_baseline_mean": round(float(np.mean(ratio)), 3) if ratio else None,
        "grasps": dict(collections.Counter(r["grasp"] for r in picked)),
        "per_category": dict(sorted(per_cat.items())), "per_grasp": dict(sorted(per_grasp.items())),
        "checked": sum(bool(r.get("place_seen")) for r in picked),
        "pushed": sum(r.get("pushes", 0) > 0 for r in picked),
        "pushes": sum(r.get("pushes", 0) for r in picked),
        "failures": dict(fails.most_common()),
    }
