"""Questions that are true of the asked object: several generated descriptions of it, each "listened to" by grounding
it over the candidates with the project's own networks; of those that come back to the asked object, a
self-referential one before a relational one, then the largest margin; never one the listener sends to another
object, never one with a doubled word ("brown brown")."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np
import torch

from ..models.landmark_prior import pair_cel

_DOUBLED = re.compile(r"\b(\w+)\s+\1\b", re.I)
_FUNCTION = {"the", "a", "of", "to", "on", "in", "from", "and", "is", "that", "which", "at", "one"}


@dataclass
class Heard:
    """One description of the asked object and how the listener took it."""
    text: str
    kind: str                 # self | relational
    scores: List[float]       # listener's score per candidate (higher = better fit: -loss)
    margin: float             # asked object's score minus the best other candidate's


def usable(text: str) -> bool:
    """A description that can be asked: some words, no word said twice in a row, and no two content words said
    twice ("the brown bear nearest to the brown bear": the object as its own landmark)."""
    w = text.lower().split()
    pairs = [(a, b) for a, b in zip(w, w[1:]) if a not in _FUNCTION and b not in _FUNCTION]
    return bool(w) and not _DOUBLED.search(text) and len(pairs) == len(set(pairs))


def descriptions(g, r: int, feats, boxes, geo_boxes, geom, rgb, W: int, H: int, contexts: int, beam: int,
                 relational: bool = False, own: Optional[str] = None) -> List[Tuple[str, str]]:
    """(text, kind) of the asked region r, distinct and usable: the S-LSTM's greedy caption (`own`, where the self
    stage has it) and beam caption, or (relational) the R-LSTM's greedy captions against the `contexts` context
    regions it finds likeliest for r and against the whole image."""
    own = [own] if own is not None else g.slstm.captions(feats[[r]], 1)
    if not relational:
        if beam > 1:
            own += g.slstm.captions(feats[[r]], beam)
        return _distinct([(c, "self") for c in own])
    out: List[Tuple[str, str]] = []
    whole = g._whole(rgb, W, H)
    others = [c for c in range(len(boxes)) if c != r]
    _, ctxs, cond, _ = g._pairs([r], others, boxes, geo_boxes, geom, feats, whole, list(range(len(boxes))), W, H)
    fit = g.rlstm.cel(cond, own[0]).numpy()  # contexts that best fit this object first (the image is the last)
    keep = sorted(np.argsort(fit, kind="stable")[:contexts].tolist() + [len(ctxs) - 1])
    out += [(c, "relational") for c in g.rlstm.captions(cond[keep])]
    return _distinct(out)


def _distinct(out: List[Tuple[str, str]]) -> List[Tuple[str, str]]:
    seen, res = set(), []
    for text, kind in out:
        if text not in seen and usable(text):
            seen.add(text)
            res.append((text, kind))
    return res


def listen(g, texts: Sequence[Tuple[str, str]], cands: List[int], feats, boxes, geo_boxes, geom, rgb, W: int, H: int,
           weight: float) -> np.ndarray:
    """(len(texts), len(cands)) listener scores: a self description by the S-LSTM's loss on each candidate; a
    relational one as the relational stage scores it, each candidate's best pair (R-LSTM loss + landmark prior +
    `weight` x the S-LSTM loss of the description's own phrase) over the contexts the stage would pair."""
    out = np.zeros((len(texts), len(cands)))
    rel = [k for k, (_, kind) in enumerate(texts) if kind == "relational"]
    for k, (text, kind) in enumerate(texts):
        if kind == "self":
            out[k] = -g.slstm.cel(feats[cands], text).numpy()
    if not rel:
        return out
    whole = g._whole(rgb, W, H)
    every = list(range(len(boxes)))
    margin = float(g.cfg["relational_stage"]["landmark_margin"])
    pos = {c: j for j, c in enumerate(cands)}
    for k in rel:  # as the relational stage pairs them: only contexts near the best on the text's landmark prior
        text = texts[k][0]
        prior = g._context_prior(feats, whole, text)
        ctx_set = g._likely_landmarks(every, prior, margin)
        refs, ctxs, cond, fc = g._pairs(cands, ctx_set, boxes, geo_boxes, geom, feats, whole, every, W, H)
        pair_prior = None if prior is None else prior[torch.from_numpy(np.array(ctxs))]
        own = g.slstm.cel(feats[cands], g._own_phrase(text)).numpy()
        loss = pair_cel(g.rlstm, g.slstm, cond, fc, ctxs, text, pair_prior).numpy() + \
            weight * own[np.array([pos[x] for x in refs])]
        refs_a = np.asarray(refs)
        out[k] = [-loss[refs_a == c].min() for c in cands]
    return out


def choose(texts: Sequence[Tuple[str, str]], scores: np.ndarray, cands: List[int], asked: int,
           min_margin: float) -> Tuple[List[Heard], int]:
    """Every description heard, and the index of the one to ask (-1: none came back to the asked object by more
    than `min_margin`): of those that do, a self-referential one before a relational one, then the largest margin."""
    a = cands.index(asked)
    heard = []
    for (text, kind), s in zip(texts, scores):
        other = max((v for j, v in enumerate(s) if j != a), default=-np.inf)
        heard.append(Heard(text, kind, [float(v) for v in s], float(s[a] - other)))
    ok = [k for k, h in enumerate(heard) if h.margin > min_margin]
    # a self description when one comes back (fewer words to get wrong), else the best relational one
    return heard, (max(ok, key=lambda k: (heard[k].kind == "self", heard[k].margin)) if ok else -1)
