#!/usr/bin/env python3
"""Writes the parameter tables of docs/NODES.md from config/*.yaml (name, type, default, meaning from the comment).

Each node loads its YAML as private parameters (~), so every key there is a parameter it reads. The tables sit
between `<!-- params:NODE -->` and `<!-- end params -->`; the rest of NODES.md is written by hand.
`python3 scripts/nodes_doc.py` rewrites them; `--check` exits 1 when they are out of date (the unit test)."""
from __future__ import annotations

import json
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # doc_refresh beside this script
from doc_refresh import refresh  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "NODES.md"
# node -> (config file, top-level sections it reads; None = all)
NODES = {
    "grounding_server": ("grounding", None),
    "mico_executor": ("mico", None),
    "kinect2_sim": ("world", None),
    "dialogue_manager": ("dialogue", ["topics", "manager"]),
    "echo_bridge": ("dialogue", ["topics", "bridge"]),
}
KEY = re.compile(r"^(\s*)([A-Za-z_][\w]*):(.*)$")
MAX_DEFAULT = 48


def comments(path: Path) -> dict:
    """{'a/b': comment} for every key of a YAML file with a '# ...' on its line or on comment lines just after it
    (indented past the key: a continuation) or just before it."""
    out, stack, last, pending = {}, [], None, []
    for line in path.read_text().splitlines():
        if not line.strip():
            continue
        if line.lstrip().startswith("#"):
            text = line.lstrip()[1:].strip()
            col = len(line) - len(line.lstrip())
            if last and col > last[1]:
                out[last[0]] = (out.get(last[0], "") + " " + text).strip()
            elif last:  # (comments before the first key are the file's header)
                pending.append(text)
            continue
        m = KEY.match(line)
        if not m:
            continue
        indent, key, rest = len(m.group(1)), m.group(2), m.group(3)
        while stack and stack[-1][0] >= indent:
            stack.pop()
        stack.append((indent, key))
        name = "/".join(k for _, k in stack)
        value, _, comment = _split_comment(rest)
        text = " ".join(pending + ([comment] if comment else []))
        pending = []
        if text:
            out[name] = text
        last = (name, indent)
    return out


def _split_comment(rest: str):
    """'value  # comment' -> (value, '#', comment), a '#' inside quotes kept."""
    quote = None
    for i, ch in enumerate(rest):
        if ch in "\"'" and quote in (None, ch):
            quote = None if quote else ch
        elif ch == "#" and quote is None and (i == 0 or rest[i - 1].isspace()):
            return rest[:i].strip(), "#", rest[i + 1:].strip()
    return rest.strip(), "", ""


def _type(v) -> str:
    return {bool: "bool", int: "int", float: "float", str: "string", list: "list", dict: "map"}.get(type(v), "-")


def _default(v) -> str:
    s = json.dumps(v, ensure_ascii=False)
    s = s if len(s) <= MAX_DEFAULT else s[:MAX_DEFAULT - 3] + "..."
    return "`" + s.replace("|", "\\|") + "`"


def rows(cfg: dict, notes: dict, prefix: str = ""):
    """One row per leaf; a mapping none of whose keys has a comment of its own is one row."""
    for k, v in cfg.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict) and v and any(n.startswith(name + "/") for n in notes):
            yield from rows(v, notes, name + "/")
        else:
            yield name, _type(v), _default(v), notes.get(name, "").replace("|", "\\|")


def table(node: str) -> str:
    sys.path.insert(0, str(ROOT / "src"))
    from ingress_ros1 import config
    name, sections = NODES[node]
    cfg = config.load(name)
    notes = comments(Path(config.CONFIG_DIR) / f"{name}.yaml")
    if sections:
        cfg = {k: cfg[k] for k in sections}
    lines = [f"From `config/{name}.yaml` (loaded as `~` parameters; a private parameter of the same name overrides):",
             "", "| parameter | type | default | meaning |", "|---|---|---|---|"]
    lines += [f"| `~{n}` | {t} | {d} | {m} |" for n, t, d, m in rows(cfg, notes)]
    return "\n".join(lines)


def render(text: str) -> str:
    def sub(m):
        return f"<!-- params:{m.group(1)} -->\n{table(m.group(1))}\n<!-- end params -->"
    return re.sub(r"<!-- params:(\w+) -->.*?<!-- end params -->", sub, text, flags=re.S)


def main(argv) -> int:
    return refresh(DOC, render, argv,
                   "docs/NODES.md: the parameter tables are out of date; run python3 scripts/nodes_doc.py")


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
