"""`./ingress pick --seed N --object INDEX`: offline (no roscore) pick of one object in a seeded scene with the MICO."""
from __future__ import annotations

import argparse

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("pick", help="pick one object of a seeded scene with the simulated MICO (no ROS needed)")
    p.add_argument("--seed", type=int, default=0, help="scene seed (integer)")
    p.add_argument("--object", type=int, default=0,
                   help="index of the object to pick (as in `ingress scene` objects.json)")
    p.add_argument("--objects", type=int, default=None, help="number of objects (default: as `ingress scene` picks)")
    return "pick"


def run(args: argparse.Namespace) -> int:
    from ..robot.scenario import Scenario
    sc = Scenario()
    try:
        sc.load_seed(args.seed, args.objects)
        if not 0 <= args.object < len(sc.truth):
            raise InputError(f"--object must be between 0 and {len(sc.truth) - 1} for seed {args.seed}")
        o = sc.truth[args.object]
        out = sc.pick(args.object, feedback=lambda s: print(f"  {s}"))
    finally:
        sc.close()
    r = out.result
    ok = r.success and out.held
    what = f"{o.size} {o.colour} {o.category}"
    if ok:
        print(f"picked the {what}: {r.message}, lifted {out.lifted * 100:.1f} cm and still held after "
              f"{sc.cfg['hold_check_time']:g} s (planning {r.planning_time * 1000:.0f} ms, motion "
              f"{r.trajectory_time:.1f} s)")
        return 0
    why = r.message if not r.success else f"lifted {out.lifted * 100:.1f} cm, then it was not held"
    print(f"failed to pick the {what}: {why}")
    return 1
