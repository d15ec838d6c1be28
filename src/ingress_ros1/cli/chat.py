"""`./ingress chat`: a console conversation with the robot over the dialogue topics (its lines and states shown)."""
from __future__ import annotations

import argparse
import sys
import threading
import time


def add_parser(subs) -> str:
    p = subs.add_parser("chat", help="type to the robot and see its replies (through /ingress/utterance, /ingress/say)")
    p.add_argument("--states", action="store_true", help="also show dialogue state changes")
    p.add_argument("--linger", type=float, default=2.0, help="at end of input, wait this long for replies (s)")
    return "chat"


def run(args: argparse.Namespace) -> int:
    from ._dialogue_topics import DialogueClient
    client = DialogueClient("ingress_chat")

    def show():
        while True:
            kind, text = client.lines.get()
            if kind == "say":
                print(f"\rrobot: {text}\nyou> ", end="", flush=True)
            elif args.states:
                print(f"\r  [{text}]\nyou> ", end="", flush=True)

    threading.Thread(target=show, daemon=True).start()
    print("Type to the robot (e.g. 'pick up the red cup'); Ctrl-D quits.")
    while True:
        try:
            line = input("you> ")
        except EOFError:
            time.sleep(args.linger)  # piped input: let the last replies arrive
            print()
            return 0
        if line.strip() in ("quit", "exit") and sys.stdin.isatty():
            return 0
        client.send(line)
