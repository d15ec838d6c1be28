"""Held-out figures of the shipped networks (models/README.md): caption category/colour, CEL ranking, R-LSTM pairs."""
from __future__ import annotations

from typing import Dict, List, Optional

import numpy as np
import torch

from ..corpus.attributes import COLOUR_WORDS, NOUNS
from ..models.features import encode
from ..models.landmark_prior import pair_cel
from ..models.pair_features import pair_features
from ..models.vocab import tokenize
from .regions import RegionSet, oracle_set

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


@torch.no_grad()
def all_pairs(feats, whole, im, ii: int):
    """Every ordered pair of image ii's regions, c == r standing for the whole image:
    (refs, ctxs, referent features, context features)."""
    N = len(im.boxes)
    refs = [r for r in range(N) for _ in range(N)]
    ctxs = [c if c != r else -1 for r in range(N) for c in range(N)]
    f = feats[im.first:im.first + N]
    fc = f[np.maximum(ctxs, 0)].clone()
    fc[np.array(ctxs) < 0] = whole[ii]
    return refs, ctxs, f[refs], fc


def relational_pairs(slstm, rs: RegionSet, limit: int):
    """The first `limit` relational expressions, each with all pairs of its image:
    (image, record, refs, ctxs, referent features, context features, region geometry)."""
    feats, whole = encode(slstm.encoder, rs.crops, rs.geom), encode(slstm.encoder, rs.whole, rs.whole_geom)
    n = 0
    for ii, im in enumerate(rs.images):
        refs, ctxs, fr, fc = all_pairs(feats, whole, im, ii)
        g = rs.geom[im.first:im.first + len(im.boxes)]
        for rec in im.records:
            if rec.kind != "relational":
                continue
            if n >= limit:
                return
            n += 1
            yield im, rec, refs, ctxs, fr, fc, g


def rlstm_metrics(slstm, rlstm, rs: RegionSet, limit: int = 2000) -> Dict[str, float]:
    """Share of relational expressions whose lowest-loss pair has the right referred object. Pairs are formed as
    the grounding pipeline forms them: referent R in R', context any other region or the whole image.
    oracle_set: R' from a perfect first stage (the expression's description pool, regions.oracle_set);
    all_set: R' = every region (no first stage)."""
    ok = {"oracle_set": 0, "all_set": 0}
    n = 0
    for im, rec, refs, ctxs, fr, fc, g in relational_pairs(slstm, rs, limit):
        n += 1
        for mode, rel in (("oracle_set", oracle_set(im, rec)), ("all_set", list(range(len(im.boxes))))):
            ok[mode] += lowest_loss_referent(slstm, rlstm, im, rec, refs, ctxs, fr, fc, g, rel) == rec.target
    return {"pair_top1_oracle_set": ok["oracle_set"] / max(n, 1), "pair_top1_all_set": ok["all_set"] / max(n, 1),
            "relational_expressions": n}


@torch.no_grad()
def pair_losses(slstm, rlstm, im, rec, refs, ctxs, fr, fc, g, rel: List[int]):
    """The pairs whose referent is in R' = rel, as grounding scores them (R-LSTM CEL + landmark prior):
    (referents, contexts, losses), numpy arrays."""
    keep = np.flatnonzero(np.isin(refs, rel))
    r, c = np.asarray(refs)[keep], np.asarray(ctxs)[keep]
    sp = torch.from_numpy(pair_features(im.boxes, g, r, c, rel, im.width, im.height))
    cel = pair_cel(rlstm, slstm, rlstm.condition(fr[keep], fc[keep], sp), fc[keep], c, rec.expression)
    return r, c, cel.numpy()


def lowest_loss_referent(slstm, rlstm, im, rec, refs, ctxs, fr, fc, g, rel: List[int]) -> int:
    """The referent of the lowest-loss pair among the pairs whose referent is in R' = rel."""
    r, _, cel = pair_losses(slstm, rlstm, im, rec, refs, ctxs, fr, fc, g, rel)
    return int(r[int(cel.argmin())])
