"""The referent's own phrase of a relational expression: "the red cup" of "the red cup left of the bowl".

The relational stage adds the S-LSTM's loss of the expression for each candidate referent. The S-LSTM was trained on
self-referential descriptions, so the relation and the landmark words ("left of the bowl") are noise to it that
dilutes the words that describe the referent; scored on the head phrase alone, a pink bear is told from a brown one."""
from __future__ import annotations

from typing import Sequence

from ..models.vocab import tokenize


def head(expression: str, stop_words: Sequence[str], min_words: int = 2) -> str:
    """The words before the first stop word (a word that starts a relation: "left", "nearest", "that", "on"), when
    they start with "the" and are at least `min_words` ("the cup"); else the whole expression."""
    toks = tokenize(expression)
    stops = set(stop_words)
    for k in range(1, len(toks)):
        if toks[k] in stops:
            return " ".join(toks[:k]) if toks[0] == "the" and k >= min_words else expression
    return expression
