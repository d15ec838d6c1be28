"""The shared main() of the scripts that regenerate a marked section of a doc (nodes_doc, interfaces_doc): write
the doc, or with --check only say whether it is stale (exit 1) so that a test can run it."""
from __future__ import annotations

from pathlib import Path
from typing import Callable, Sequence


def refresh(doc: Path, render: Callable[[str], str], argv: Sequence[str], stale: str) -> int:
    """Rewrites `doc` with render(text); with --check, prints `stale` and returns 1 when that would change it."""
    old = doc.read_text()
    new = render(old)
    if "--check" in argv:
        if new != old:
            print(stale)
            return 1
        return 0
    doc.write_text(new)
    return 0
