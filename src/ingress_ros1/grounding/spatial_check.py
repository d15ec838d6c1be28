"""A second opinion on a superlative answer from the geometry alone: which member of R' "the leftmost mug", "the cup
on the right", "the nearest ball" or "the book at the back" picks by the regions' depth centroids.

It never changes the answer, but whether the two agree says something about whether the answer is right that the
networks' own scores do not: the decision (decision.py) weighs it. The relation is found by cue phrases (config
decision.spatial_check.cues); a verdict needs the extreme member of R' to lead the runner-up by `margin_m` along
the axis. Relations to a landmark ("left of the bowl", "nearest to the plate") get no verdict: on val the landmark
prior rarely singles out one region, and where it did the geometry disagreed with right answers as often as with
wrong ones (docs/experiments/grounding.md).
"""
from __future__ import annotations

from typing import Callable, Dict, Optional, Sequence

import numpy as np

from ..models.vocab import tokenize

# relation -> (axis of the viewpoint's optical frame: 0 = x right, 2 = z away; sign: +1 the larger coordinate wins)
EXTREME = {"leftmost": (0, -1), "rightmost": (0, 1), "frontmost": (2, -1), "backmost": (2, 1)}
# relations to a landmark: named only so that their words are not read as a superlative ("on the left of the bowl")
TO_LANDMARK = ("left_of", "right_of", "in_front_of", "behind", "closest_to", "farthest_from")
RELATIONS = tuple(EXTREME) + TO_LANDMARK


def parse(expression: str, cues: Dict[str, Sequence[str]]) -> Optional[str]:
    """The one relation the expression's cue phrases name, or None: none, or cues of two different relations. A cue
    inside a longer one of another relation does not count ("on the left" in "on the left of")."""
    text = " " + " ".join(tokenize(expression)) + " "
    spans = []  # (start, end, relation) of every cue found, by character
    for rel, phrases in cues.items():
        for ph in phrases:
            p = " " + " ".join(tokenize(ph)) + " "
            at = text.find(p)
            while at >= 0:
                spans.append((at, at + len(p), rel))
                at = text.find(p, at + 1)
    kept = {r for a, b, r in spans if not any(a2 <= a and b <= b2 and b2 - a2 > b - a for a2, b2, _ in spans)}
    return kept.pop() if len(kept) == 1 else None


def verdict(rel: str, relevant: Sequence[int], pts: np.ndarray, margin_m: float) -> Optional[int]:
    """The member of `relevant` furthest the way `rel` names when it leads the runner-up by `margin_m` along that
    axis, else None. `pts`: (N, 3) centroids in the viewpoint's optical frame (NaN: unknown, no verdict)."""
    members = [int(i) for i in relevant]
    if rel not in EXTREME or len(members) < 2 or not np.isfinite(pts[members]).all():
        return None
    axis, sign = EXTREME[rel]
    key = sign * pts[members, axis]
    order = np.argsort(-key, kind="stable")
    return members[int(order[0])] if key[order[0]] - key[order[1]] >= margin_m else None


def opinion(expression: str, relevant: Sequence[int], answer: int, points: Callable[[], Optional[np.ndarray]],
            cfg: Dict) -> str:
    """"agreed" or "disagreed" where the geometry's pick (verdict) stands to the networks' `answer`, "" where the
    expression names no superlative or the geometry picks none. `points()` gives the centroids (asked for only for a
    superlative); `cfg`: config decision.spatial_check."""
    rel = parse(expression, cfg["cues"]) if cfg["use"] else None
    pts = points() if rel in EXTREME else None
    pick = None if pts is None else verdict(rel, relevant, pts, float(cfg["margin_m"]))
    return "" if pick is None else "agreed" if pick == answer else "disagreed"
