"""The relational stage (paper III-C): every referent of R' paired with each context that could be the landmark and
with the whole image, scored by the R-LSTM (plus its landmark prior and the S-LSTM's fit of the referent's own
words); the top cluster of pairs gives the ranked referents. A counted position or a size word orders R' by the
geometry instead, and a relation the geometry can read gives its second opinion (spatial_check.py)."""
from __future__ import annotations

from typing import Dict, List, Optional

import numpy as np
import torch

from ..models.landmark_prior import landmark_phrases, likely_landmarks, pair_cel
from . import beliefs, ordinal, referent_phrase, relevancy_clustering, size_order, spatial_check
from .context import Query
from .meteor import meteor
from .referent_phrase import tokenize


def relational(g, q: Query) -> None:
    """q.ranked: the referents of the top cluster of pairs, best pair first; q.ambiguous: whether there are several;
    q.rel_scores: each referent's best pair score (g: the Grounder)."""
    rc, expr = g.cfg["relational_stage"], q.expr
    ctx_set = q.relevant if rc["context_regions"] == "relevant" else list(range(len(q.boxes)))
    # the landmark phrases' fits on every region are kept for the spatial check (spatial_check.phrase_fit)
    fits = q.memo.setdefault(spatial_check.FITS, {})
    prior = g._context_priors(q.feats, g._whole(q.req.rgb, *q.size), [expr], fits)[0]
    ctx_set = likely_landmarks(ctx_set, prior, float(rc["landmark_margin"]))
    marks = landmark_phrases(expr, g.rlstm.landmark_markers)
    if marks and rc["size_landmark"] and q.method == "ingress":  # "nearest to the smallest box": that one
        ctx_set = size_order.landmark(marks[-1], ctx_set, size_order.areas(q.geom), float(rc["size_min_ratio"]))
    p = g._pairs(q, q.relevant, ctx_set, q.relevant)
    # log p(E | R, Rc) from the R-LSTM (+ its landmark prior on Rc), plus the S-LSTM's log p(E' | R) of the first
    # stage (E' = the referent's own phrase, Grounder._own_phrase), weighted by the kind of expression: plain, with a
    # landmark phrase, or with a relation but no landmark
    rp = g.cfg["referent_phrase"]  # plain: "the small red cup", nothing for the R-LSTM to add but noise
    plain = not referent_phrase.names_a_relation(expr, rp["stop_words"] + rp["position_words"])
    w = rc["self_weight_plain"] if plain else rc["self_weight"] if marks else rc["self_weight_no_landmark"]
    pair_prior = None if prior is None else prior[torch.from_numpy(np.array(p.ctxs))]  # -1 (the image) is the last
    cel = pair_cel(g.rlstm, g.slstm, p.cond, p.fc, p.ctxs, expr, pair_prior).numpy() + w * q.cel[np.array(p.refs)]
    met = np.zeros(len(p.refs)) if rc["meteor_weight"] == 0 else \
        np.array([meteor(c, expr) for c in g.rlstm.captions(p.cond)])  # weight 0: no pair captions decoded
    top = relevancy_clustering.relevant(cel, met, rc["cel_scale"], rc["meteor_weight"], rc["min_cluster_gap"])
    ranked: List[int] = list(dict.fromkeys(p.refs[k] for k in top))  # the top cluster's referents, best pair first
    best: Dict[int, float] = {}  # each referent's best pair score, for its probability (calibration.py)
    for r, v in zip(p.refs, relevancy_clustering.score(cel, met, rc["cel_scale"], rc["meteor_weight"])):
        best[r] = max(best.get(r, -np.inf), float(v))
    if q.method == "ingress":  # exhaustive: R' is every object, nothing to count or compare in
        pick = ordered_pick(g, q, marks)  # whether it agrees with the networks is one of the decision's features
        q.ordered = "" if pick is None else "agreed" if ranked and pick == ranked[0] else "overrode"
        ranked, best = ordinal.promote(pick, ranked, best)
        if pick is None and ranked and not q.hearing:
            if rc["words_switch"]:  # not an object the words surely do not fit, where another surely fits
                ranked = words_switch(g, q, ranked, best)
            q.spatial = spatial_check.second_opinion(g, q, ranked[0], marks)  # for the decision
    q.ranked, q.ambiguous, q.rel_scores, q.group = ranked, len(ranked) > 1, best, "plain" if plain else "relational"


def ordered_pick(g, q: Query, marks: List[str]) -> Optional[int]:
    """The member of R' that a counted position (ordinal.py) or a size word of the referent's own phrase said before
    the landmark phrases `marks` (size_order.py) names, by ordering R', where config turns them on; None: none, or
    not told."""
    rc = g.cfg["relational_stage"]
    counted = ordinal.parse(q.expr) if rc["counted_positions"] else None
    if counted is not None:  # counted among what is on the table; a count that names a rejected object: none
        pick = ordinal.pick(counted, q.counted_among or q.relevant, q.geo_boxes, float(rc["counted_min_gap_px"]))
        return pick if pick in q.relevant else None
    sign = size_order.parse(q.own, size_order.before_landmark(q.expr, marks)) if rc["size_order"] else None
    return None if sign is None else \
        size_order.pick(sign, q.relevant, size_order.areas(q.geom), float(rc["size_min_ratio"]))


def words_switch(g, q: Query, ranked: List[int], best: Dict[int, float]) -> List[int]:
    """`ranked` with the best-scored other member of R' first where the robot is sure the referent's own words are
    not true of ranked[0] ("the blue cup" of a region it is sure is red) and sure they are of that member
    (beliefs.words_agree; q.switched records it). Its pair score stays as it was, so its probability tells the
    decision how far the networks preferred the other. A colour the caption contradicts needs no network pass."""
    words = tokenize(q.own)
    desc = beliefs.described(words)
    if not desc.says_something():
        return ranked
    labels, top = bool(desc.label), ranked[0]  # a label is weighed only where the words name one
    others = [k for k in sorted(best, key=lambda k: -best[k]) if k != top and not
              beliefs.colour_clash(desc, q.captions[k])]
    if not others or (not beliefs.colour_clash(desc, q.captions[top]) and
                      beliefs.words_agree(words, g.belief(q, top, labels)) != "contradicted"):
        return ranked
    for r, b in zip(others, g.beliefs_of(q, others, labels)):  # one pass over all of them
        if beliefs.words_agree(words, b) == "sure":
            q.switched = True
            return [r] + [k for k in ranked if k != r]
    return ranked
