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

from typing import List, Optional, Sequence

import numpy as np

from ..models.region_features import GEOM_METRIC_WIDTH, GEOM_METRIC_HEIGHT
from ..models.vocab import tokenize

# word -> +1 the largest metric box area / -1 the smallest; measured on val for these words only
_WORDS = {"biggest": 1, "largest": 1, "bigger": 1, "larger": 1, "smallest": -1, "smaller": -1}
_RANKED = {"second", "2nd", "third", "3rd", "fourth", "4th", "fifth", "5th"}  # "the second biggest": not the biggest


def parse(own_phrase: str, before: Optional[str] = None) -> Optional[int]:
    """What the referent's own words ask for: +1 the largest, -1 the smallest, or None (no size word, words that
    disagree, or a ranked size). With `before` (the expression's words up to its first landmark phrase) only a size
    word said there counts: "the one nearest to the biggest bowl" names the landmark's size, whatever the referent's
    phrase was cut to."""
    words, said = tokenize(own_phrase), set(tokenize(own_phrase if before is None else before))
    if said & _RANKED:  # (the referent's phrase drops a leading rank: "the second biggest jar" -> "the biggest jar")
        return None
    found = {_WORDS[w] for w in words if w in said and w in _WORDS}
    return found.pop() if len(found) == 1 else None


def before_landmark(expression: str, landmark_phrases: List[str]) -> str:
    """The expression's words before its first (longest) landmark phrase; all of it without one."""
    toks = tokenize(expression)
    if not landmark_phrases:
        return " ".join(toks)
    return " ".join(toks[:max(0, len(toks) - len(tokenize(landmark_phrases[0])))])


def areas(geom: np.ndarray) -> np.ndarray:
    """Each region's metric box area (m^2) from its geometry row (region_features.geometry: width and height at the
    box's median depth, in decimetres); 0 where the box has no depth."""
    return geom[:, GEOM_METRIC_WIDTH] * geom[:, GEOM_METRIC_HEIGHT] / 100.0


def pick(sign: int, relevant: Sequence[int], area: np.ndarray, min_ratio: float) -> Optional[int]:
    """The member of `relevant` with the largest (sign +1) or smallest (-1) `area` (per region, areas), or None:
    fewer than two members, no depth for one of them, or the runner-up within `min_ratio` (larger / smaller) of it."""
    if len(relevant) < 2:
        return None
    v = np.asarray(area, float)[list(relevant)]
    if not (v > 0).all():
        return None
    order = np.argsort(-sign * v, kind="stable")
    first, second = v[order[0]], v[order[1]]
    if max(first, second) < min_ratio * min(first, second):
        return None
    return int(relevant[int(order[0])])


def landmark(landmark_phrase: str, contexts: Sequence[int], area: np.ndarray, min_ratio: float) -> List[int]:
    """The contexts to pair with: of the likely landmarks `contexts`, only the one a size word of the landmark's
    phrase names ("nearest to the smallest box"), where it can tell (pick); else all of them."""
    sign = parse(landmark_phrase) if " and " not in f" {landmark_phrase} " else None  # "between A and B": two
    p = None if sign is None else pick(sign, contexts, area, min_ratio)
    return list(contexts) if p is None else [p]
