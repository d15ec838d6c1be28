"""Geometric predicates in the camera's view, three-valued: True, False, or None when too close to call."""
from __future__ import annotations

import math
from typing import Optional, Sequence

from ..settings.corpus import Relations as RelCfg  # the predicates' thresholds: config/corpus.yaml, relations
from .facts import ObjFact

Truth = Optional[bool]
BINARY = ("left_of", "right_of", "in_front_of", "behind", "near")
TERNARY = ("between",)
RELATIVE_SUPERLATIVE = ("closest_to", "farthest_from")
SET_SUPERLATIVE = ("leftmost", "rightmost", "frontmost", "backmost", "middle", "second_left", "second_right",
                   "third_left", "third_right", "fourth_left", "fourth_right")



def _directional(along: float, across: float, pixels: Optional[float], cfg: RelCfg) -> Truth:
    """`along` = offset in the asked direction, `across` = offset on the other axis; pixels = image offset if
    lateral."""
    if along <= cfg.axis_margin_m / 2 or abs(across) >= 2 * along or (pixels is not None and pixels <= 0):
        return False
    if along >= cfg.axis_margin_m and along >= cfg.dominance * abs(across) \
            and (pixels is None or pixels >= cfg.axis_pixels):
        return True
    return None


def left_of(a: ObjFact, b: ObjFact, cfg: RelCfg) -> Truth:
    return _directional(b.lateral - a.lateral, b.depth - a.depth, b.u - a.u, cfg)


def right_of(a: ObjFact, b: ObjFact, cfg: RelCfg) -> Truth:
    return _directional(a.lateral - b.lateral, b.depth - a.depth, a.u - b.u, cfg)


def in_front_of(a: ObjFact, b: ObjFact, cfg: RelCfg) -> Truth:
    """a is nearer the camera than b."""
    return _directional(b.depth - a.depth, b.lateral - a.lateral, None, cfg)


def behind(a: ObjFact, b: ObjFact, cfg: RelCfg) -> Truth:
    return _directional(a.depth - b.depth, b.lateral - a.lateral, None, cfg)


def distance(a: ObjFact, b: ObjFact) -> float:
    return math.hypot(a.lateral - b.lateral, a.depth - b.depth)


def near(a: ObjFact, b: ObjFact, cfg: RelCfg) -> Truth:
    gap = distance(a, b) - a.radius - b.radius
    if gap <= cfg.near_gap_m:
        return True
    if gap >= cfg.far_gap_m:
        return False
    return None


def between(a: ObjFact, b: ObjFact, c: ObjFact, cfg: RelCfg) -> Truth:
    """a lies on the stretch of table joining b and c (away from both ends)."""
    bx, by, cx, cy = b.lateral, b.depth, c.lateral, c.depth
    L2 = (cx - bx) ** 2 + (cy - by) ** 2
    if L2 < 1e-9:
        return False
    s = ((a.lateral - bx) * (cx - bx) + (a.depth - by) * (cy - by)) / L2
    perp = abs((a.lateral - bx) * (cy - by) - (a.depth - by) * (cx - bx)) / math.sqrt(L2)
    if s <= 0.0 or s >= 1.0 or perp >= 2 * cfg.between_perp_m:
        return False
    if 0.15 <= s <= 0.85 and perp <= cfg.between_perp_m:
        return True
    return None


BINARY_FNS = {"left_of": left_of, "right_of": right_of, "in_front_of": in_front_of, "behind": behind, "near": near}


def binary(rel: str, a: ObjFact, b: ObjFact, cfg: RelCfg) -> Truth:
    return BINARY_FNS[rel](a, b, cfg)


def _rank(pool: Sequence[ObjFact], rel: str) -> Optional[int]:
    """Rank (0-based, in the rel's direction) that `rel` asks for, or None if the pool is too small for it."""
    n = len(pool)
    k = {"leftmost": 0, "rightmost": 0, "frontmost": 0, "backmost": 0, "second_left": 1, "second_right": 1,
         "third_left": 2, "third_right": 2, "fourth_left": 3, "fourth_right": 3}.get(rel)
    if rel == "middle":
        return (n - 1) // 2 if n >= 3 and n % 2 == 1 else None
    if k is None or n < max(2, k + 2):
        return None
    return k


def _ordered_pick(pool: Sequence[ObjFact], keys: Sequence[Sequence[float]], margins: Sequence[float], k: int) -> tuple:
    """The object at rank k under every key (each with its own margin to the neighbours), or (None, the close ones)."""
    picks, close = set(), set()
    for key, m in zip(keys, margins):
        order = sorted(range(len(pool)), key=lambda i: key[i])
        picks.add(order[k])
        for j in (k - 1, k + 1):
            if 0 <= j < len(order) and abs(key[order[j]] - key[order[k]]) < m:
                close.update((order[j], order[k]))
    if len(picks) == 1 and not close:
        return pool[picks.pop()], []
    return None, [pool[i] for i in sorted(picks | close)]


def superlative(rel: str, pool: Sequence[ObjFact], cfg: RelCfg, landmark: Optional[ObjFact] = None) -> tuple:
    """(the one object of `pool` that `rel` picks, []) or (None, the objects too close to tell apart)."""
    m = cfg.superlative_margin_m
    pool = list(pool)
    if rel in ("closest_to", "farthest_from"):
        sign = 1.0 if rel == "closest_to" else -1.0
        return _ordered_pick(pool, [[sign * distance(o, landmark) for o in pool]], [m], 0) if pool else (None, [])
    k = _rank(pool, rel)
    if k is None:
        return None, pool
    if rel in ("frontmost", "backmost"):
        sign = 1.0 if rel == "frontmost" else -1.0
        return _ordered_pick(pool, [[sign * o.depth for o in pool]], [m], k)
    sign = 1.0 if "left" in rel or rel == "middle" else -1.0
    return _ordered_pick(pool, [[sign * o.lateral for o in pool], [sign * o.u for o in pool]], [m, cfg.axis_pixels], k)
