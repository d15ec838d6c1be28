"""`./ingress say "pick up the red cup"`: one line to the robot over /ingress/utterance; prints its reply."""
from __future__ import annotations

import argparse


def add_parser(subs) -> str:
    p = subs.add_parser("say", help="say one line to the robot (through /ingress/utterance) and print its reply")
    p.add_argument("text", nargs="+", help='e.g. "pick up the red cup"')
    p.add_argument("--timeout", type=float, default=30.0, help="seconds to wait for the first reply (default 30)")
    p.add_argument("--settle", type=float, default=1.0, help="seconds to wait for more lines after one (default 1)")
    return "say"


def run(args: argparse.Namespace) -> int:
    from ._dialogue_topics import DialogueClient
    client = DialogueClient("ingress_say")
    client.send(" ".join(args.text))
    said = 0
    for kind, text in client.replies(args.timeout, args.settle):
        if kind == "say":
            print(f"robot: {text}")
            said += 1
    if not said:
        print(f"robot: (no reply within {args.timeout:g} s)")
        return 1
    return 0
