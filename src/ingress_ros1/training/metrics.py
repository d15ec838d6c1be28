"""Held-out figures of the shipped networks (models/README.md): caption category/colour, CEL ranking, R-LSTM pairs."""
from __future__ import annotations

from typing import Dict, List, Optional

import numpy as np
import torch

from ..corpus.attributes import COLOUR_WORDS, NOUNS
from ..models.features import encode
from ..models.vocab import tokenize
from .regions import RegionSet

_NOUN_TOKENS = sorted(((tuple(tokenize(n)), cat) for cat, forms in NOUNS.items() for f in forms for n in f),
                      key=lambda x: -len(x[0]))


def caption_category(caption: str) -> Optional[str]:
    """The category a caption names: the noun phrase ending furthest right ("the orange ball" -> ball)."""
    toks = tokenize(caption)
    best, best_end = None, -1
    for noun, cat in _NOUN_TOKENS:
        n = len(noun)
        for s in range(len(toks) - n + 1):
            if tuple(toks[s:s + n]) == noun and s + n - 1 > best_end:
                best, best_end = cat, s + n - 1
    return best


def caption_names_colour(caption: str, colour: str, category: str) -> bool:
    toks = tokenize(caption)
    hits = sum(toks.count(w) for w in COLOUR_WORDS[colour])
    return hits >= (2 if colour == category else 1)  # "the orange orange": one "orange" is the noun


@torch.no_grad()
def slstm_metrics(model, rs: RegionSet) -> Dict[str, float]:
    feats = encode(model.encoder, rs.crops, rs.geom)
    caps = model.captions(feats)
    cat_ok, col_ok, n = 0, 0, 0
    rank_ok, rank_n = 0, 0
    for im in rs.images:
        if im.truth:
            for i, o in enumerate(im.truth):
                c = caps[im.first + i]
                cat_ok += caption_category(c) == o["category"]
                col_ok += caption_names_colour(c, o["colour"], o["category"])
                n += 1
        f = feats[im.first:im.first + len(im.boxes)]
        for r in im.records:
            if r.kind in (None, "self"):
                rank_ok += int(torch.argmin(model.cel(f, r.expression))) == r.target
                rank_n += 1
    return {"caption_category_acc": cat_ok / max(n, 1), "caption_colour_acc": col_ok / max(n, 1), "regions": n,
            "self_rank_top1": rank_ok / max(rank_n, 1), "self_expressions": rank_n,
            "examples": [caps[i] for i in range(min(8, len(caps)))]}
