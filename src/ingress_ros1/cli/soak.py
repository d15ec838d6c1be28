"""`./ingress soak`: fuzzes the real grounding_server (grounding.launch, its own roscore) with good and hostile
requests and prints crashes, internal errors, RSS growth and the latency and accuracy of the good ones."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("soak", help="fuzz /ingress/ground (real node) and report its reliability figures")
    p.add_argument("--requests", type=int, default=10000, help="scored requests (after warm-up)")
    p.add_argument("--warmup", type=int, default=500, help="requests before the first RSS reading")
    p.add_argument("--good-share", type=float, default=0.1, help="share of good requests")
    p.add_argument("--seed", type=int, default=0, help="the random mix")
    p.add_argument("--json", default="build/soak.json", help="figures as JSON here")
    p.add_argument("--report", default=None, help="write the Reliability section into this BENCHMARKS.md")
    p.add_argument("--log", default="build/soak_roslaunch.log", help="the roslaunch output")
    p.add_argument("--malloc", choices=("jemalloc", "glibc"), default="jemalloc",
                   help="grounding_server's malloc (grounding.launch's jemalloc arg): glibc's to compare")
    return "soak"


def run(args: argparse.Namespace) -> int:
    if args.requests < 1 or args.warmup < 0 or not 0 < args.good_share < 1:
        raise InputError("--requests must be >= 1, --warmup >= 0 and --good-share between 0 and 1")
    from ..evaluation import reliability as R
    from ..evaluation import reliability_report as RR
    from ..ros.launcher import Launch
    templates = R.scene_templates()
    cases = R.schedule(templates, args.requests + args.warmup, args.seed, args.good_share, ros=True)
    Path(args.log).parent.mkdir(parents=True, exist_ok=True)
    launch_args = ["respawn:=false", f"jemalloc:={str(args.malloc == 'jemalloc').lower()}"]
    with Launch("grounding.launch", launch_args, log=Path(args.log)):
        import rospy
        rospy.init_node("ingress_fuzz", anonymous=True, disable_signals=True)
        from ..ros.fuzz_client import FuzzClient, rss_or_none
        client = FuzzClient()
        figures = RR.run(cases, templates, client.run, rss_or_none, args.warmup,
                         progress=lambda s: print("soak:", s, flush=True))
        rospy.signal_shutdown("soak done")
    print(RR.summary(figures))
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(figures, indent=1) + "\n")
    if args.report:
        cmd = "./ingress soak " + " ".join(sys.argv[2:]) if len(sys.argv) > 2 else "make soak"
        RR.write(Path(args.report), RR.section(figures, cmd))
        print(f"Reliability section written to {args.report}")
    bad = figures["crashes"] or figures["internal_errors"] or figures["wrong"]
    return 1 if bad else 0
