"""Questions that are true of the asked object: several generated descriptions of it, each "listened to" by grounding
it over the candidates with the project's own networks; of those that come back to the asked object, a
self-referential one, then one placing it ("on the left"), then a relational one, then the largest margin; never
one the listener sends to another object, never one with a doubled word ("brown brown")."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np
import torch

from ..models.landmark_prior import likely_landmarks


_DOUBLED = re.compile(r"\b(\w+)\s+\1\b", re.I)
_FUNCTION = {"the", "a", "of", "to", "on", "in", "from", "and", "is", "that", "which", "at", "one"}
# which kind of description is asked first: its own words, a place in the picture, a count along a row, a landmark
# (describe.py); the captions' placed and landmark descriptions ("positional"), the R-LSTM's captions
PREFERENCE = {"self": 4, "placed": 3, "counted": 2, "nearest": 1, "positional": 1, "relational": 0}
_POSITION = {"left", "right", "leftmost", "rightmost", "front", "back", "behind", "near", "nearest", "between"}


@dataclass
class Heard:
    """One description of the asked object and how the listener took it."""
    text: str
    kind: str                 # self | placed | counted | nearest | positional | relational (PREFERENCE)
    scores: List[float]       # listener's score per candidate (higher = better fit: -loss)
    margin: float             # asked object's score minus the best other candidate's


def usable(text: str) -> bool:
    """A description that can be asked: some words, no word said twice in a row, and no two content words said
    twice ("the brown bear nearest to the brown bear": the object as its own landmark)."""
    w = text.lower().split()
    pairs = [(a, b) for a, b in zip(w, w[1:]) if a not in _FUNCTION and b not in _FUNCTION]
    return bool(w) and not _DOUBLED.search(text) and len(pairs) == len(set(pairs))


def descriptions(g, q, table, contexts: int, beam: int, relational: bool = False,
                 own: Optional[str] = None) -> List[Tuple[str, str]]:
    """(text, kind) of the asked region q.ranked[0], distinct and usable: the S-LSTM's greedy caption (`own`, where
    the self stage has it) and beam caption, or (relational) the R-LSTM's greedy captions against the `contexts`
    context regions it finds likeliest for it and against the whole image (rows of `table`, Grounder._pairs of the
    candidates with every region)."""
    r = q.ranked[0]
    own = [own] if own is not None else g.slstm.captions(q.feats[[r]], 1)
    if not relational:
        if beam > 1:
            own += g.slstm.captions(q.feats[[r]], beam)
        return distinct([(c, "self") for c in own])
    rows = [k for k, x in enumerate(table.refs) if x == r]  # r against every other region, then the image
    cond = table.cond[rows]
    fit = g.rlstm.cel(cond, own[0]).numpy()  # contexts that best fit this object first (the image is the last)
    keep = sorted(np.argsort(fit, kind="stable")[:contexts].tolist() + [len(rows) - 1])
    return distinct([(c, "relational") for c in g.rlstm.captions(cond[keep])])


def positional(g, q, phrases: Sequence[str], near_nats: Optional[float], pools=None) -> List[Tuple[str, str]]:
    """(text, "positional"): "<phrase> on the left" ("... on the right") for each noun phrase of `phrases` (the asked
    object's caption, the user's own bare words) when the asked region q.ranked[0] lies left (right) of every other
    allowed region that the phrase fits nearly as well (pools_of), so the position is said among the objects the phrase
    names, as the corpus means "the red cup on the left". `pools`: pools_of the same phrases, where already made."""
    r = q.ranked[0]
    x = (q.geo_boxes[:, 0] + q.geo_boxes[:, 2]) / 2  # centres as the viewpoint sees them
    out = []
    for t, pool in pools_of(g, q, phrases, near_nats) if pools is None else pools:
        if pool and all(x[r] < x[c] for c in pool):
            out.append((f"{t} on the left", "positional"))
        elif pool and all(x[r] > x[c] for c in pool):
            out.append((f"{t} on the right", "positional"))
    return distinct(out)


def nearest(g, q, phrases: Sequence[str], near_nats: Optional[float], margin_m: float,
            pools=None) -> List[Tuple[str, str]]:
    """(text, "positional"): "<phrase> nearest to <landmark>" for each noun phrase of `phrases` when the asked region
    q.ranked[0] is closer, by at least `margin_m` (3-D centroids from depth), to another region than every other
    allowed region the phrase fits nearly as well (pools_of) is; the landmark is named by its caption, which no other
    region shares, and is the closest such region. None without depth. `pools` as for positional."""
    pts = g.points(q)  # (in the viewpoint's frame: the distances are the camera's)
    if pts is None:
        return []
    r, caps = q.ranked[0], q.captions
    dist = lambda a, b: float(np.linalg.norm(pts[a] - pts[b]))  # noqa: E731  (NaN without depth: never closer)
    out = []
    for t, pool in pools_of(g, q, phrases, near_nats) if pools is None else pools:
        marks = [m for m in range(len(caps)) if m != r and m not in pool and caps[m] and caps.count(caps[m]) == 1
                 and pool and all(dist(c, m) - dist(r, m) >= margin_m for c in pool)]
        if marks:
            out.append((f"{t} nearest to {caps[min(marks, key=lambda m: dist(r, m))]}", "positional"))
    return distinct(out)


def pools_of(g, q, phrases: Sequence[str], near_nats: Optional[float]) -> List[Tuple[str, List[int]]]:
    """(phrase, the other allowed regions it fits nearly as well as the asked one q.ranked[0]: the S-LSTM's total loss
    of it within `near_nats` of the asked one's, decision.py's margin; None: every allowed region) for each distinct
    phrase of `phrases` that does not place the object already."""
    r, allowed = q.ranked[0], list(q.allowed)
    phrases = [t for t in dict.fromkeys(phrases) if t and not set(t.split()) & _POSITION]
    if not phrases or len(allowed) < 2:
        return []
    loss = _per_candidate(g.slstm, q.feats[allowed], phrases) * np.array([len(t.split()) + 1 for t in phrases])[:, None]
    out = []
    for t, row in zip(phrases, loss):
        mine = row[allowed.index(r)]
        out.append((t, [c for c, v in zip(allowed, row) if c != r and (near_nats is None or v - mine <= near_nats)]))
    return out


def distinct(out: List[Tuple[str, str]]) -> List[Tuple[str, str]]:
    """The usable descriptions of `out`, each once, in order."""
    seen, res = set(), []
    for text, kind in out:
        if text not in seen and usable(text):
            seen.add(text)
            res.append((text, kind))
    return res


def listen(g, q, texts: Sequence[Tuple[str, str]], table, weight: float) -> np.ndarray:
    """(len(texts), len(q.ranked)) listener scores: a self description by the S-LSTM's loss on each candidate; a
    relational one as the relational stage scores it, each candidate's best pair (R-LSTM loss + landmark prior +
    `weight` x the S-LSTM loss of the description's own phrase) over the contexts the stage would pair (rows of
    `table`, the candidates against every region and the image). All descriptions together: one padded batch per
    network and step (the R-LSTM's pairs with the image first, then only the region pairs that could still win)."""
    cands, feats = list(q.ranked), q.feats
    out = np.zeros((len(texts), len(cands)))
    selfs = [k for k, (_, kind) in enumerate(texts) if kind == "self"]
    rel = [k for k, (_, kind) in enumerate(texts) if kind != "self"]  # relational and positional: by pairs
    if selfs:
        out[selfs] = -_per_candidate(g.slstm, feats[cands], [texts[k][0] for k in selfs])
    if not rel:
        return out
    rtexts = [texts[k][0] for k in rel]
    every = list(range(len(q.boxes)))
    margin = float(g.cfg["relational_stage"]["landmark_margin"])
    priors = g._context_priors(feats, g._whole(q.req.rgb, *q.size), rtexts)
    w = float(g.rlstm.landmark_prior)
    prior = torch.stack(priors).numpy() if w > 0 else None  # (R, N + 1), the image last
    own = weight * _per_candidate(g.slstm, feats[cands], [g._own_phrase(t) for t in rtexts])  # (R, C)
    ctxs = np.asarray(table.ctxs)
    col = np.array([cands.index(r) for r in table.refs])  # each pair's candidate
    # as the relational stage pairs them (less its size-word landmark filter): only contexts near the best on each
    # text's landmark prior, and the image
    wanted = np.stack([np.isin(ctxs, likely_landmarks(every, p, margin) + [-1]) for p in priors])
    loss = np.full(wanted.shape, np.inf, np.float32)

    def score(mask: np.ndarray) -> None:  # the R-LSTM on the masked (text, pair) cells, one padded batch
        j, rows = np.nonzero(mask)
        if len(rows):
            v = g.rlstm.cels(table.cond[torch.from_numpy(rows)], rtexts, j).numpy()
            v = v + w * prior[j, ctxs[rows]] if prior is not None else v
            loss[j, rows] = v + own[j, col[rows]]
    image = np.broadcast_to(ctxs < 0, wanted.shape)
    score(image)  # each candidate's pair with the whole image first: it bounds that candidate's best pair
    bound = np.full((len(rtexts), len(cands)), np.inf, np.float32)
    bound[:, col[ctxs < 0]] = loss[:, ctxs < 0]
    # a CEL is never below 0, so a pair whose prior and own-phrase terms alone exceed that bound cannot be the
    # candidate's best: leaving it out changes no score
    floor = own[:, col] + (w * prior[:, ctxs] if prior is not None else 0.0)
    score(wanted & ~image & (floor <= bound[:, col] + 1e-4))
    best = np.full((len(rtexts), len(cands)), np.inf, np.float32)
    j, rows = np.nonzero(np.isfinite(loss))
    np.minimum.at(best, (j, col[rows]), loss[j, rows])
    out[rel] = -best
    return out


def _per_candidate(slstm, f: torch.Tensor, texts: List[str]) -> np.ndarray:
    """(len(texts), C) the S-LSTM's loss of each text on each of the C candidate features, one padded pass."""
    which = np.repeat(np.arange(len(texts)), len(f))
    return slstm.cels(f.repeat(len(texts), 1), texts, which).numpy().reshape(len(texts), len(f))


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
    # a self description when one comes back (fewer words to get wrong), then one placing it among the objects its
    # words fit, then the best relational one
    return heard, (max(ok, key=lambda k: (PREFERENCE[heard[k].kind], heard[k].margin)) if ok else -1)
