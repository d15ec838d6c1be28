"""Descriptions of the asked object that are true by what the robot is sure of (beliefs.py): the fewest words that no
other offered candidate may fit ("the red cup"), else a place among every region its words may fit ("the red cup on
the left", "... in front"), else the nearest landmark that nothing else may be taken for ("the red cup nearest to the
green bowl"). Places are read from depth (3-D centroids, as the viewpoint sees them) with a margin, so that a
description is offered only where the order is clear."""
from __future__ import annotations

from typing import List, Optional, Sequence, Tuple

import numpy as np

from .beliefs import Belief, may_fit, surely_fits, variants

# (axis of the position, sign: the asked object's coordinate times it is the smallest, the words)
PLACES = ((0, 1.0, "on the left"), (0, -1.0, "on the right"), (2, 1.0, "in front"), (2, -1.0, "at the back"))
ORDINALS = {1: "second", 2: "third"}  # a place in a row counted from its end (0 is "on the left|right")


def self_descriptions(beliefs: Sequence[Belief], asked: int, offered: Sequence[int]) -> List[Tuple[str, str]]:
    """(text, "self") for every description of the asked region that no other offered region may fit."""
    return [(d.text(), "self") for d in variants(beliefs[asked])
            if not any(may_fit(d, beliefs[o]) for o in offered if o != asked)]


def pool(beliefs: Sequence[Belief], asked: int, d: Belief) -> List[int]:
    """The other regions the description `d` may fit."""
    return [k for k in range(len(beliefs)) if k != asked and may_fit(d, beliefs[k])]


def placed(beliefs: Sequence[Belief], asked: int, points: np.ndarray, u: np.ndarray, margin: float,
           margin_px: float) -> List[Tuple[str, str]]:
    """(text, "placed"): "<description> on the left" (right, in front, at the back) where the asked region lies
    further that way than every other region the description may fit, by `margin` (m) at least, and for left and right
    also by `margin_px` between the image centres `u` (the viewpoint's); counted places in the row alike. `points`:
    (N, 3) positions in the viewpoint's optical frame (x right, z away); NaN where unknown (never placed)."""
    out = []
    for d in variants(beliefs[asked]):
        others = pool(beliefs, asked, d)
        if not others:
            continue  # nothing else it could be: a self description says it
        for axis, sign, words in PLACES:
            keys = [(sign * points[:, axis], margin)] + ([(sign * u, margin_px)] if axis == 0 else [])
            if all(np.isfinite(v[[asked] + others]).all() and all(v[asked] + m <= v[k] for k in others)
                   for v, m in keys):
                out.append((f"{d.text()} {words}", "placed"))
        if all(surely_fits(d, beliefs[k]) for k in others):  # a count is true only of the whole row
            out += counted(d, asked, others, [(points[:, 0], margin), (u, margin_px)])
    return out


def counted(d: Belief, asked: int, others: List[int], keys) -> List[Tuple[str, str]]:
    """(text, "counted"): "the second <noun phrase> from the left" (third; from the right) or "<description> in the
    middle" where the asked region's place in the row of it and the `others` its description may fit is clear: the
    same under every (lateral coordinate, margin) of `keys`, both neighbours at least the margin away."""
    row = [asked] + others
    if len(row) < 3:
        return []
    ranks = set()
    for x, m in keys:
        order = sorted(row, key=lambda k: x[k])
        k = order.index(asked)
        if not np.isfinite(x[row]).all() or \
                any(abs(x[order[j]] - x[asked]) < m for j in (k - 1, k + 1) if 0 <= j < len(order)):
            return []
        ranks.add(k)
    if len(ranks) != 1:
        return []
    k, n = ranks.pop(), len(row)
    out, words = [], d.text().split()[1:]  # the noun phrase without "the"
    if n % 2 == 1 and k == n // 2:
        out.append((f"{d.text()} in the middle", "counted"))
    for rank, side in ((k, "left"), (n - 1 - k, "right")):
        if rank in ORDINALS:
            out.append((" ".join(["the", ORDINALS[rank]] + words + ["from", "the", side]), "counted"))
    return out


def landmark_text(beliefs: Sequence[Belief], m: int) -> Optional[str]:
    """The fewest words for region m that no other region may fit (so the landmark is unmistakable), or None."""
    for d in sorted(variants(beliefs[m]), key=lambda d: len(d.text().split())):
        if not any(may_fit(d, beliefs[k]) for k in range(len(beliefs)) if k != m):
            return d.text()
    return None


def nearest(beliefs: Sequence[Belief], asked: int, points: np.ndarray, margin: float) -> List[Tuple[str, str]]:
    """(text, "nearest"): "<description> nearest to <landmark>" where the asked region is nearer the landmark
    than every other region the description may fit is, by `margin` (m, between 3-D centroids); of the unmistakable
    landmarks, the nearest."""
    dist = np.linalg.norm(points[:, None] - points[None], axis=2)  # NaN without depth: never nearer
    out = []
    for d in variants(beliefs[asked]):
        others = pool(beliefs, asked, d)
        if not others:
            continue
        marks = [m for m in range(len(beliefs)) if m != asked and m not in others
                 and all(dist[asked, m] + margin <= dist[k, m] for k in others)]
        for m in sorted(marks, key=lambda m: dist[asked, m]):
            lm = landmark_text(beliefs, m)
            if lm:
                out.append((f"{d.text()} nearest to {lm}", "nearest"))
                break
    return out
