"""A second opinion on a relational answer from the geometry alone: which member of R' "the leftmost mug", "the cup
on the right", "the nearest ball", "the cup left of the bowl", "the book farthest from the plate" or "the ball next
to the box" (the member nearest to the box) or "the cup between the bowl and the plate" (nearest to the stretch
joining them) picks by the regions' depth centroids.

It never changes the answer, but whether the two agree says something about whether the answer is right that the
networks' own scores do not: the decision (decision.py) weighs it. The relation is found by cue phrases (config
decision.spatial_check.cues). A relation to a landmark needs the landmark: the region the S-LSTM fits the landmark
phrase to best ("the bowl" of "left of the bowl", as it grounds a self-referential expression), by `landmark_lead`
nats over the next (the networks' own landmark prior singles one out too rarely: docs/experiments/grounding.md). A
verdict needs a clear pick: the extreme member of R' (nearest, farthest) ahead of the runner-up by `margin_m`, or for
"left of" (right of, in front of, behind) the only member on that side, by `margin_m` and more along than across.
Distances are measured on the table as the camera sees it (x and z of the optical frame; height is left out).
"""
from __future__ import annotations

from collections import defaultdict
from functools import lru_cache
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from ..models.vocab import tokenize

# relation -> (axis of the viewpoint's optical frame: 0 = x right, 2 = z away; sign: +1 the larger coordinate wins)
EXTREME = {"leftmost": (0, -1), "rightmost": (0, 1), "frontmost": (2, -1), "backmost": (2, 1)}
# relations to a landmark: to its side (axis and sign as above), or by distance (+1: the farthest wins)
DIRECTIONAL = {"left_of": (0, -1), "right_of": (0, 1), "in_front_of": (2, -1), "behind": (2, 1)}
DISTANCE = {"closest_to": -1, "farthest_from": 1, "near": -1}  # next to a landmark: its nearest member of R'
BETWEEN = "between"  # the member of R' nearest to the stretch of table joining two landmarks ("... and ...")
TO_LANDMARK = tuple(DIRECTIONAL) + tuple(DISTANCE) + (BETWEEN,)
YIELDING = ("near",)  # where another relation is named before it, that one is read ("left of the bowl next to ...")
RELATIONS = tuple(EXTREME) + TO_LANDMARK
FITS = "phrase_fits"  # q.memo key: landmark phrase -> its mean per-word S-LSTM loss on each region (and the image)


def parse(expression: str, cues: Dict[str, Sequence[str]]) -> Optional[Tuple[str, int]]:
    """(relation, the word after its cue) for the one relation the expression's cue phrases name, or None: none,
    or cues of two different relations. A cue inside a longer one of another relation does not count ("on the left"
    in "on the left of"), nor one of YIELDING beside another relation."""
    toks = tokenize(expression)
    at = defaultdict(list)  # word -> where the expression says it: a cue is tried only where its first word is
    for k, w in enumerate(toks):
        at[w].append(k)
    spans = []  # (start, end, relation) of every cue found, in words
    for rel, phrases in cues.items():
        for ph in phrases:
            p = _cue_words(ph)
            spans += [(k, k + len(p), rel) for k in at.get(p[0], ()) if tuple(toks[k:k + len(p)]) == p]
    kept = [(a, b, r) for a, b, r in spans if not any(a2 <= a and b <= b2 and b2 - a2 > b - a for a2, b2, _ in spans)]
    others = [a for a, _, r in kept if r not in YIELDING]
    # "next to" after another relation places that relation's landmark ("left of the bowl next to the plate"); before
    # it, the other relation may lie inside its own landmark ("the ball beside the leftmost cup"): no opinion then
    if others and all(a > min(others) for a, _, r in kept if r in YIELDING):
        kept = [k for k in kept if k[2] not in YIELDING]
    if len({r for *_, r in kept}) != 1:
        return None
    _, end, rel = min(kept)  # (where a relation is said twice, its first cue)
    return rel, end


@lru_cache(maxsize=None)
def _cue_words(phrase: str) -> Tuple[str, ...]:
    """A cue phrase's words, tokenized once: parse reads every cue on every relational query."""
    return tuple(tokenize(phrase))


def landmarks_named(rel: str) -> int:
    """How many landmarks the relation `rel` is relative to: none (a superlative), two (between) or one."""
    return 0 if rel in EXTREME else 2 if rel == BETWEEN else 1


def landmark_after(expression: str, end: int, marks: Sequence[str], scene_words: Sequence[str]) -> Optional[str]:
    """The first landmark phrase of `marks` that starts at or after word `end` of the expression and does not name the
    scene itself (its last word in `scene_words`: "the table", "the camera"), or None."""
    toks = tokenize(expression)
    for m in marks:
        w = tokenize(m)
        if w[-1] in scene_words:
            continue
        if _starts(toks, w, end):
            return m
    return None


def _starts(toks: Sequence[str], words: Sequence[str], first: int = 0) -> list:
    """Every word index from `first` on at which `words` is said in `toks`."""
    n = len(words)
    return [k for k in range(first, len(toks) - n + 1) if list(toks[k:k + n]) == list(words)]


def verdict(rel: str, relevant: Sequence[int], pts: np.ndarray, margin_m: float,
            land: Optional[int] = None, land2: Optional[int] = None) -> Optional[int]:
    """The member of `relevant` that the relation `rel` picks, or None where the geometry does not single one out.
    `pts`: (N, 3) centroids in the viewpoint's optical frame (NaN: unknown, no verdict); `land` (and `land2`, for
    between): the landmark regions, for a relation to one (never a pick themselves)."""
    lands = [k for k in (land, land2) if k is not None]
    members = [int(i) for i in relevant if i not in lands]
    if len(members) < 2 or not np.isfinite(pts[members]).all() or \
            (rel in TO_LANDMARK and (len(lands) != landmarks_named(rel) or not np.isfinite(pts[lands]).all())):
        return None
    if rel == BETWEEN:
        return _winner(members, -_to_segment(pts[members][:, [0, 2]], pts[land, [0, 2]], pts[land2, [0, 2]]), margin_m)
    if rel in EXTREME:
        axis, sign = EXTREME[rel]
        return _winner(members, sign * pts[members, axis], margin_m)
    if rel in DISTANCE:
        d = np.linalg.norm(pts[members][:, [0, 2]] - pts[land, [0, 2]], axis=1)
        return _winner(members, DISTANCE[rel] * d, margin_m)
    axis, sign = DIRECTIONAL[rel]
    along = sign * (pts[members, axis] - pts[land, axis])
    across = np.abs(pts[members, 2 - axis] - pts[land, 2 - axis])
    clear = [m for m, a, x in zip(members, along, across) if a >= margin_m and a > x]
    return clear[0] if len(clear) == 1 and int((along > 0).sum()) == 1 else None


def _to_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(M,) the distance of each point of `p` (M, 2) from the segment a-b (m)."""
    ab = b - a
    s = np.clip((p - a) @ ab / max(float(ab @ ab), 1e-12), 0.0, 1.0)
    return np.linalg.norm(p - (a + s[:, None] * ab), axis=1)


def _winner(members: Sequence[int], key: np.ndarray, margin: float) -> Optional[int]:
    """The member with the largest key when it leads the runner-up by `margin`, else None."""
    order = np.argsort(-key, kind="stable")
    return members[int(order[0])] if key[order[0]] - key[order[1]] >= margin else None


def phrase_fit(g, q, phrase: str) -> np.ndarray:
    """(N,) the S-LSTM's total loss (nats) of `phrase` on every region: from the landmark prior's pass where that
    scored it (q.memo[FITS], relational_stage.py), else one pass of its own."""
    kept = q.memo.get(FITS, {}).get(phrase)
    mean = kept[:len(q.boxes)].numpy() if kept is not None else g.slstm.cel(q.feats, phrase).numpy()
    return mean * (len(tokenize(phrase)) + 1)  # per word (and <eos>) -> total


def landmark(fit: np.ndarray, lead: float) -> Optional[int]:
    """The region with the lowest total loss `fit` of the landmark phrase when it leads the next by `lead`, or None."""
    order = np.argsort(fit, kind="stable")
    return int(order[0]) if len(order) > 1 and fit[order[1]] - fit[order[0]] >= lead else None


def second_opinion(g, q, answer: int, marks: Sequence[str]) -> str:
    """"agreed" or "disagreed" where the geometry's pick (verdict) stands to the networks' `answer` for the relational
    query `q` of the Grounder `g` (`marks`: its landmark phrases), "" where it names no relation this reads, or the
    geometry picks none. A relation to a landmark takes the first landmark phrase after its cue; a superlative with
    one after it ("the nearest cup to the bowl") is relative to that landmark, which this does not read: no opinion.
    The centroids (g.points) and the landmark phrase's fit are computed only where they are needed."""
    cfg = g.cfg["decision"]["spatial_check"]
    found = parse(q.expr, cfg["cues"]) if cfg["use"] else None
    if found is None:
        return ""
    rel, end = found
    mark = landmark_after(q.expr, end, marks, cfg["scene_words"])
    lands = []
    if rel in TO_LANDMARK:
        parts = [] if mark is None else mark.split(" and ") if rel == BETWEEN else [mark]
        if len(parts) != landmarks_named(rel):
            return ""  # no landmark phrase after the cue; between one and nothing, or where "and" is said twice
            # ("between the red and white bowl and the plate": which "and" joins the two is not read)
        lands = [landmark(phrase_fit(g, q, part), float(cfg["landmark_lead"])) for part in parts]
        if None in lands or len(set(lands)) != len(lands):
            return ""
    elif mark is not None:
        return ""
    pts = g.points(q) if lands or rel in EXTREME else None
    pick = None if pts is None else verdict(rel, q.relevant, pts, float(cfg["margin_m"]), *lands)
    return "" if pick is None else "agreed" if pick == answer else "disagreed"
