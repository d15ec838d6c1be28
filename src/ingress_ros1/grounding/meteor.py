"""METEOR between a generated caption and the user's expression (nltk + WordNet from the set-up), memoised."""
from __future__ import annotations

from functools import lru_cache

from ..models.vocab import tokenize


@lru_cache(maxsize=1)
def _scorer():
    from nltk.translate.meteor_score import single_meteor_score
    single_meteor_score(["warm", "up"], ["warm"])  # loads WordNet now (seconds), not on the first query
    return single_meteor_score


CACHE_PAIRS = 8192        # (caption, expression) scores kept: a dialogue's repeats, not every expression ever heard
# WordNet synsets nltk keeps loaded (~2 kB each); beyond this its cache is emptied (reloaded on demand)
CACHE_SYNSETS = 8000
_misses = [0]


@lru_cache(maxsize=CACHE_PAIRS)
def meteor(hypothesis: str, reference: str) -> float:
    """METEOR of `hypothesis` (a generated caption) against `reference` (the expression), in [0, 1]."""
    h, r = tokenize(hypothesis), tokenize(reference)
    if not h or not r:
        return 0.0
    _misses[0] += 1
    if _misses[0] % 256 == 0:
        bound_wordnet()
    return float(_scorer()(r, h))


def bound_wordnet(limit: int = CACHE_SYNSETS) -> int:
    """Empties nltk's synset cache when it holds more than `limit` synsets: every new word a client sends loads
    its synsets for good, so a server fed random words grew by ~20 kB a request. Returns the count before."""
    from nltk.corpus import wordnet
    cache = getattr(wordnet, "_synset_offset_cache", None) or {}
    n = sum(len(v) for v in cache.values())
    if n > limit:
        for v in cache.values():
            v.clear()
    return n


def warm_up() -> None:
    _scorer()
