"""The referent's own phrase of a relational expression: "the red cup" of "the red cup left of the bowl".

Both stages score each region with the S-LSTM's loss of the expression. The S-LSTM was trained on self-referential
descriptions, so the relation and the landmark words ("left of the bowl", "second ... from the right") are noise to
it that dilutes the words that describe the referent; scored on its own phrase, a pink bear is told from a brown one
and the first stage's R' holds the objects the referent's words fit."""
from __future__ import annotations

from typing import Sequence

from ..models.vocab import tokenize


COUNTS = {"two", "three", "four", "five", "six", "seven", "eight"}


def leads_with_relation(expression: str, stop_words: Sequence[str]) -> bool:
    """True when a relation word comes right after "the": "the second jar from the right", "the farthest apple"."""
    toks = tokenize(expression)
    return len(toks) > 2 and toks[0] == "the" and toks[1] in set(stop_words)


def names_a_relation(expression: str, relation_words: Sequence[str]) -> bool:
    """True when the expression has a word of relation or position ("left", "nearest", "that", "leftmost"); False for
    a plain self-referential one ("the small red cup")."""
    return bool(set(tokenize(expression)) & set(relation_words))


def head(expression: str, stop_words: Sequence[str], min_words: int = 2) -> str:
    """The referent's own words: "the" and the words up to the next stop word (a word that starts a relation:
    "left", "nearest", "that", "on"), after any relation words that lead ("the second jar from the right" ->
    "the jar", "the farthest of the two apples" -> "the apple": a noun after a count is made singular). The whole
    expression when that leaves fewer than `min_words` words or it does not start with "the"."""
    toks = tokenize(expression)
    stops = set(stop_words)
    if not toks or toks[0] != "the":
        return expression
    k, counted = 1, False
    while k < len(toks) and (toks[k] in stops or toks[k] in ("the", "one") or toks[k] in COUNTS):
        counted |= toks[k] in COUNTS
        k += 1
    end = next((j for j in range(k, len(toks)) if toks[j] in stops), len(toks))
    words = toks[k:end]
    if counted and words:
        words[-1] = _singular(words[-1])
    return " ".join(["the"] + words) if 1 + len(words) >= min_words else expression


def _singular(word: str) -> str:
    if word.endswith(("xes", "shes", "ches")):
        return word[:-2]
    return word[:-1] if word.endswith("s") and not word.endswith("ss") else word
