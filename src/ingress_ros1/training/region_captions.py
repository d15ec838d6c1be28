"""Self-referential descriptions of every annotated region from its ground truth, the S-LSTM's region captions.

DenseCap was trained on region descriptions rather than referring expressions; these play that role: each
region gets a canonical "the [size] colour [label] noun" plus paraphrased variants."""
from __future__ import annotations

from typing import Dict, List, Sequence

import numpy as np

from ..corpus.attributes import COLOUR_WORDS, NOUNS, SIZE_WORDS

_ORDER = {"small": 0, "medium": 1, "large": 2}


def relative_size(i: int, truth: Sequence[Dict]) -> str:
    """"big"/"small" when strictly the largest/smallest of its category in the image, else ""."""
    mine = _ORDER[truth[i]["size"]]
    others = [_ORDER[o["size"]] for j, o in enumerate(truth) if j != i and o["category"] == truth[i]["category"]]
    if not others:
        return ""
    return "big" if mine > max(others) else "small" if mine < min(others) else ""


def canonical(i: int, truth: Sequence[Dict]) -> str:
    o = truth[i]
    words = ["the", relative_size(i, truth), o["colour"], o.get("label") or "", o["category"]]
    return " ".join(w for w in words if w)


def variants(i: int, truth: Sequence[Dict], rng: np.random.Generator, n: int) -> List[str]:
    o = truth[i]
    out = []
    for _ in range(n):
        noun = NOUNS[o["category"]][rng.integers(len(NOUNS[o["category"]]))][0]
        colour = COLOUR_WORDS[o["colour"]][rng.integers(len(COLOUR_WORDS[o["colour"]]))]
        size = relative_size(i, truth)
        size = SIZE_WORDS[size][rng.integers(len(SIZE_WORDS[size]))] if size else ""
        label = o.get("label") or ""
        form = rng.integers(4)
        if form == 0:
            words = ["the", size, colour, label, noun]
        elif form == 1:
            words = ["a", size, colour, label, noun]
        elif form == 2:
            words = ["the", size, noun, "that", "is", colour] + (["with", "a", label, "label"] if label else [])
        else:
            words = ["the", colour, size, label, noun]
        out.append(" ".join(w for w in words if w))
    return out
