"""Size superlatives and comparatives of the referent ("the biggest apple", "the smaller mug", "the smallest tangerine
behind the bowl"): the member of R' whose box is largest or smallest in metres, from depth.

Whether an object is big is only known against the others, which the S-LSTM never sees: on val the networks pick the
right object for 59 % of the expressions whose referent's own words carry a size superlative or comparative, where
the metric box size over the first stage's R' picks it for 88 %. So such a word in the referent's own phrase, before
any landmark phrase, orders R' by size; a size word of the landmark ("nearest to the smallest box") keeps only that
one of the likely landmarks (landmark). A ranked size ("the second biggest"), a runner-up within `min_ratio` of the
pick's size, or a request without depth are left to the networks.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Sequence

import numpy as np

from ..models import region_features as RF
from ..models.vocab import tokenize

# word -> (the box's metric "area", +1 the largest / -1 the smallest); measured on val for these words only
_WORDS = {"biggest": ("area", 1), "largest": ("area", 1), "bigger": ("area", 1), "larger": ("area", 1),
          "smallest": ("area", -1), "smaller": ("area", -1)}
_RANKED = {"second", "2nd", "third", "3rd", "fourth", "4th", "fifth", "5th"}  # "the second biggest": not the biggest


@dataclass(frozen=True)
class SizeWord:
    """What a size word asks for: the box `measure` ("area" | "height") at its largest (sign +1) or smallest (-1)."""
    measure: str
    sign: int


def parse(own_phrase: str, before: Optional[str] = None) -> Optional[SizeWord]:
    """The size the referent's own words ask for, or None (no size word, words that disagree, or a ranked size). With
    `before` (the expression's words up to its first landmark phrase) only a size word said there counts: "the one
    nearest to the biggest bowl" names the landmark's size, whatever the referent's phrase was cut to."""
    words, said = tokenize(own_phrase), set(tokenize(own_phrase if before is None else before))
    if said & _RANKED:  # (the referent's phrase drops a leading rank: "the second biggest jar" -> "the biggest jar")
        return None
    words = [w for w in words if w in said]
    found = {_WORDS[w] for w in words if w in _WORDS}
    return SizeWord(*found.pop()) if len(found) == 1 else None


def before_landmark(expression: str, landmark_phrases: List[str]) -> str:
    """The expression's words before its first (longest) landmark phrase; all of it without one."""
    toks = tokenize(expression)
    if not landmark_phrases:
        return " ".join(toks)
    return " ".join(toks[:max(0, len(toks) - len(tokenize(landmark_phrases[0])))])


def sizes(boxes: np.ndarray, depth: np.ndarray, fx: float, fy: float, measure: str) -> np.ndarray:
    """Each box's metric area (m^2) or height (m) at its median depth; 0 where the box has no depth."""
    g = RF.geometry(boxes, depth.shape[1], depth.shape[0], depth, fx, fy)
    w, h = g[:, 6] / 10, g[:, 7] / 10  # geometry gives decimetres
    return w * h if measure == "area" else h


def pick(s: SizeWord, relevant: Sequence[int], boxes: np.ndarray, depth: Optional[np.ndarray], camera,
         min_ratio: float) -> Optional[int]:
    """The member of `relevant` that `s` asks for, or None: fewer than two members, no depth for one of them, or
    the runner-up within `min_ratio` (larger / smaller) of it."""
    if len(relevant) < 2 or depth is None or camera is None:
        return None
    v = sizes(np.asarray(boxes, np.float32)[list(relevant)], depth, camera.fx, camera.fy, s.measure)
    if not (v > 0).all():
        return None
    order = np.argsort(-s.sign * v, kind="stable")
    first, second = v[order[0]], v[order[1]]
    if max(first, second) < min_ratio * min(first, second):
        return None
    return int(relevant[int(order[0])])


def landmark(landmark_phrase: str, contexts: Sequence[int], boxes: np.ndarray, depth: Optional[np.ndarray], camera,
             min_ratio: float) -> List[int]:
    """The contexts to pair with: of the likely landmarks `contexts`, only the one a size word of the landmark's
    phrase names ("nearest to the smallest box"), where it can tell (pick); else all of them."""
    s = parse(landmark_phrase) if " and " not in f" {landmark_phrase} " else None  # "between A and B": two landmarks
    p = None if s is None else pick(s, contexts, boxes, depth, camera, min_ratio)
    return list(contexts) if p is None else [p]
