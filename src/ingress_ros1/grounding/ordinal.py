"""Counted positions ("the second cup from the left", "counting from the right, the third book"): the object at that
rank of R' from that side, by box centre in the expression's viewpoint.

The R-LSTM learns "leftmost" well but not counting: on val it picks the right object for 59 % of "second/third/
fourth from the left/right" items, where ordering the first stage's R' gets 87 %. So a counted position, once
parsed, orders R' itself; superlatives ("leftmost") and everything else stay with the networks. A rank whose
neighbour lies closer than `min_gap_px` along the row, or beyond the size of R', is left to the networks too.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

_RANKS = {"second": 1, "2nd": 1, "third": 2, "3rd": 2, "fourth": 3, "4th": 3, "fifth": 4, "5th": 4}
_RANK = re.compile(r"\b(" + "|".join(_RANKS) + r")\b")
_SIDE = re.compile(r"\bfrom (?:the )?(left|right)\b")


@dataclass(frozen=True)
class Counted:
    """A counted position: `rank` objects before it (0-based) counting from `side` ("left" | "right")."""
    rank: int
    side: str


def parse(expression: str) -> Optional[Counted]:
    """The counted position an expression names, or None (none, or more than one rank or side word)."""
    text = expression.lower()
    ranks, sides = _RANK.findall(text), _SIDE.findall(text)
    if len(ranks) != 1 or len(set(sides)) != 1:
        return None
    return Counted(_RANKS[ranks[0]], sides[0])


def pick(c: Counted, relevant: Sequence[int], boxes: np.ndarray, min_gap_px: float) -> Optional[int]:
    """The member of `relevant` at rank c.rank from c.side by box centre x, or None when R' is too small for it or
    a neighbour in that order is within `min_gap_px` of it (too close to count)."""
    if c.rank >= len(relevant):
        return None
    b = np.asarray(boxes, float)[list(relevant)]
    x = (b[:, 0] + b[:, 2]) / 2 * (1.0 if c.side == "left" else -1.0)
    order = np.argsort(x, kind="stable")
    k = c.rank
    for j in (k - 1, k + 1):
        if 0 <= j < len(order) and abs(x[order[j]] - x[order[k]]) < min_gap_px:
            return None
    return int(relevant[int(order[k])])


def promote(p: Optional[int], ranked: List[int], best: Dict[int, float]) -> Tuple[List[int], Dict[int, float]]:
    """(ranked referents, each one's best pair score) with `p`, a pick made by ordering R', first and given the
    networks' best score too: where the order and the networks disagree the two are equally likely, so the robot asks
    (on val such an override is right about two times in three); unchanged for None or a pick the relational stage
    did not score."""
    if p is None or not ranked or p == ranked[0] or p not in best:
        return ranked, best
    best = dict(best)
    best[p] = max(best.values())
    return [p] + [r for r in ranked if r != p], best
