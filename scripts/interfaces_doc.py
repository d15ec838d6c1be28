#!/usr/bin/env python3
"""Writes the interface tables of docs/ARCHITECTURE.md from srv/*.srv, action/*.action and msg/*.msg.

One table per interface (field, type, meaning from its comment; parts: request / response, goal / result / feedback),
headed by the file's first comment and by where the nodes serve it (the name beside the type in ros/*.py). The tables
sit between `<!-- interfaces -->` and `<!-- end interfaces -->`; the rest of the file is written by hand.
`python3 scripts/interfaces_doc.py` rewrites them; `--check` exits 1 when they are out of date (the unit test)."""
from __future__ import annotations

import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # doc_refresh beside this script
from doc_refresh import refresh  # noqa: E402
from typing import Dict, List, Tuple

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "ARCHITECTURE.md"
PACKAGE = "ingress_ros1"
PARTS = {"srv": ("request", "response"), "action": ("goal", "result", "feedback"), "msg": ("fields",)}
SECTION = re.compile(r"<!-- interfaces -->.*?<!-- end interfaces -->", re.S)
FIELD = re.compile(r"^([\w/]+(?:\[\d*\])?)\s+(\w+)(?:\s*=\s*(\S+))?\s*(?:#\s*(.*))?$")


def parse(path: Path) -> Tuple[str, List[Tuple[str, str, str, str]]]:
    """(the header comment, [(part, field, type, meaning)]) of one .srv / .action / .msg file."""
    parts = PARTS[path.suffix[1:]]
    header: List[str] = []
    rows: List[Tuple[str, str, str, str]] = []
    part = 0
    for line in path.read_text().splitlines():
        s = line.strip()
        if s == "---":
            part += 1
            if part >= len(parts):
                raise ValueError(f"{path.name}: more '---' separators than {'/'.join(parts)}")
            continue
        if not s:
            continue
        if s.startswith("#"):
            if not rows and part == 0:
                header.append(s.lstrip("#").strip())
            continue
        m = FIELD.match(s)
        if not m:
            raise ValueError(f"{path.name}: cannot read the line {s!r}")
        tp, name, const, note = m.groups()
        if const is not None:
            name = f"{name} = {const}"
        rows.append((parts[part], name, tp, (note or "").strip()))
    return " ".join(header), rows


def served() -> Dict[str, List[Tuple[str, str]]]:
    """Type -> [(name, node)] for every `"name", Type` (services) or `"name", TypeAction` in ros/*.py."""
    out: Dict[str, List[Tuple[str, str]]] = {}
    for py in sorted((ROOT / "src" / PACKAGE / "ros").glob("*.py")):
        node = py.stem[:-5] if py.stem.endswith("_node") else py.stem
        for name, tp in re.findall(r"(?:Service|ActionServer)\(\s*[\"']([\w/]+)[\"']\s*,\s*(\w+)", py.read_text()):
            out.setdefault(re.sub(r"Action$", "", tp), []).append((name, node))
    return out


def files() -> List[Path]:
    return [p for kind in PARTS for p in sorted((ROOT / kind).glob(f"*.{kind}"))]


def table(path: Path, where: Dict[str, List[Tuple[str, str]]]) -> str:
    header, rows = parse(path)
    at = where.get(path.stem, [])
    served_by = "; ".join(f"served as `{name}` by `{node}`" for name, node in at) or "served by no node here"
    lines = [f"#### `{PACKAGE}/{path.stem}` ({path.parent.name}/{path.name}): {served_by}", ""]
    if header:
        lines += [header, ""]
    lines += ["| part | field | type | meaning |", "|---|---|---|---|"]
    lines += [f"| {p} | `{n}` | `{t}` | {m.replace('|', chr(92) + '|')} |" for p, n, t, m in rows]
    return "\n".join(lines)


def section() -> str:
    where = served()
    body = "\n\n".join(table(p, where) for p in files())
    return (f"<!-- interfaces -->\n<!-- generated from srv/, action/ and msg/ by scripts/interfaces_doc.py:"
            f" edit those files, then run it -->\n\n{body}\n\n<!-- end interfaces -->")


def render(text: str) -> str:
    if not SECTION.search(text):
        raise SystemExit(f"{DOC.name}: no '<!-- interfaces -->' ... '<!-- end interfaces -->' section to fill")
    return SECTION.sub(lambda _: section(), text)


def main(argv) -> int:
    return refresh(DOC, render, argv,
                   "docs/ARCHITECTURE.md: the interface tables are out of date; run python3 scripts/interfaces_doc.py")


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
