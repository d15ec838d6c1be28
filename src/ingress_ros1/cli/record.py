"""`./ingress record OUT.bag`: rosbag record of the stack's topics (camera, speech, grounding, arm, tf)."""
from __future__ import annotations

import argparse
import os
import signal
import subprocess
import time
from pathlib import Path

from ..errors import InputError


def add_parser(subs) -> str:
    p = subs.add_parser("record", help="record the stack's topics into a bag (needs a running roscore)")
    p.add_argument("bag", help="output .bag file")
    p.add_argument("--duration", type=float, default=None, help="stop after this many seconds (default: Ctrl-C)")
    p.add_argument("--bz2", action="store_true", help="BZ2-compress the chunks")
    return "record"


def run(args: argparse.Namespace) -> int:
    import rosgraph

    from .. import config
    out = Path(args.bag)
    if out.suffix != ".bag":
        raise InputError(f"the bag name must end in .bag, got '{out.name}'")
    if not out.parent.exists():
        raise InputError(f"folder '{out.parent}' does not exist")
    if not rosgraph.is_master_online():
        raise InputError(f"no roscore at {os.environ.get('ROS_MASTER_URI', 'http://localhost:11311')} "
                         "(start the stack first: roslaunch ingress_ros1 ingress.launch)")
    cmd = ["rosbag", "record", "-O", str(out)] + (["--bz2"] if args.bz2 else []) + \
        (["--duration", str(args.duration)] if args.duration else []) + config.load("record")["topics"]
    print("recording " + ", ".join(cmd[cmd.index(str(out)) + 1:]))
    proc = subprocess.Popen(cmd)
    try:
        rc = proc.wait()
    except KeyboardInterrupt:
        proc.send_signal(signal.SIGINT)
        rc = proc.wait()
    # rosbag's recorder child renames OUT.bag.active to OUT.bag when it has flushed; it may outlive the wrapper
    active = Path(str(out) + ".active")
    end = time.monotonic() + 30
    while (active.exists() or not out.exists()) and time.monotonic() < end:
        time.sleep(0.1)
    if not out.exists():
        raise InputError(f"rosbag record did not finish writing {out}")
    return rc
