"""Entry point of ./ingress: finds the subcommand modules, parses arguments, turns bad input into one-line errors."""
from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from ..errors import InputError
from .. import cli as _pkg


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse's own errors: one line, exit 2
        self.exit(2, f"{self.prog}: error: {message}\n")


def main(argv=None) -> int:
    parser = _Parser(prog="ingress", description="INGRESS on ROS 1 command-line tools.")
    subs = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    runners = {}
    for info in sorted(pkgutil.iter_modules(_pkg.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        mod = importlib.import_module(f"{_pkg.__name__}.{info.name}")
        if hasattr(mod, "add_parser"):
            name = mod.add_parser(subs)
            runners[name] = mod.run
    args = parser.parse_args(argv)
    if not args.command:
        parser.print_help()
        return 2
    try:
        return int(runners[args.command](args) or 0)
    except InputError as e:
        print(f"ingress {args.command}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"ingress {args.command}: error: {e.strerror or e}: {e.filename or ''}".rstrip(": "), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
