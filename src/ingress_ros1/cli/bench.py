"""`./ingress bench`: grounding latency per number of objects (offline and ROS service), filter speed-up."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("bench", help="grounding latency vs number of objects (prints figures; not a test)")
    p.add_argument("--objects", default="5,10,20,50,100", help="comma-separated scene sizes")
    p.add_argument("--repeats", type=int, default=15, help="queries per size and method")
    p.add_argument("--no-ros", action="store_true", help="skip the ROS service round trip")
    p.add_argument("--json", default=None)
    return "bench"


def run(args: argparse.Namespace) -> int:
    try:
        sizes = [int(v) for v in args.objects.split(",") if v.strip()]
    except ValueError:
        raise InputError(f"--objects must be comma-separated integers, got '{args.objects}'") from None
    if not sizes or min(sizes) < 1 or max(sizes) > 100:
        raise InputError("--objects sizes must be between 1 and 100")
    if args.repeats < 1:
        raise InputError("--repeats must be at least 1")
    from ..evaluation.latency import offline, over_ros
    from ..grounding.pipeline import Grounder
    res = {"offline": offline(Grounder(), sizes, args.repeats)}
    if not args.no_ros:
        res["ros"] = over_ros(sizes, args.repeats)
    print(f"{'objects':>7} {'2-stage p50':>12} {'p95':>8} {'exhaustive p50':>15} {'speed-up':>9} {'ROS p50':>8} "
          f"{'ROS adds':>9} {'frame p50':>10} {'adds':>6}")
    for n in sizes:
        o = res["offline"][str(n)]
        ros = res.get("ros", {}).get(str(n))
        extra = f"{ros['p50']:8.1f} {ros['p50'] - ros['server_p50']:+9.1f} {ros['frame_p50']:10.1f} " \
                f"{ros['frame_p50'] - ros['frame_server_p50']:+6.1f}" if ros else ""
        print(f"{n:7d} {o['ingress']['p50']:10.1f}ms {o['ingress']['p95']:6.1f}ms {o['exhaustive']['p50']:13.1f}ms "
              f"{o['speedup_p50']:8.1f}x {extra}")
    print("cost split (ms, two-stage, mean): " + "; ".join(
        f"{n}: " + ", ".join(f"{k} {v:.1f}" for k, v in res["offline"][str(n)]["ingress"]["stages_ms"].items())
        for n in sizes))
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=1))
    return 0
