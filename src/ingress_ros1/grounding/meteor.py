"""METEOR between a generated caption and the user's expression (nltk + WordNet from the set-up), memoised."""
from __future__ import annotations

from functools import lru_cache

from ..models.vocab import tokenize


@lru_cache(maxsize=1)
def _scorer():
    from nltk.translate.meteor_score import single_meteor_score
    single_meteor_score(["warm", "up"], ["warm"])  # loads WordNet now (seconds), not on the first query
    return single_meteor_score


@lru_cache(maxsize=65536)
def meteor(hypothesis: str, reference: str) -> float:
    """METEOR of `hypothesis` (a generated caption) against `reference` (the expression), in [0, 1]."""
    h, r = tokenize(hypothesis), tokenize(reference)
    if not h or not r:
        return 0.0
    return float(_scorer()(r, h))


def warm_up() -> None:
    _scorer()
