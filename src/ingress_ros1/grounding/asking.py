"""The question about the most probable candidate (questions.method listener): descriptions of it are generated and
heard over the offered candidates before one is asked. Own words are heard by the S-LSTM (listener.py); a place or a
landmark by the pipeline itself (Grounder.reheard), or with questions.pipeline_hearings 0 by the listener's pair
scores. None comes back: the fallback, and the arm points. Descriptions come from what the robot is sure of
(questions.describe beliefs: beliefs.py, describe.py) or from its captions and the user's words (captions)."""
from __future__ import annotations

from typing import List, Optional, Tuple


from . import beliefs, describe, listener, user_noun
from .referent_phrase import tokenize


def question_words(g, q) -> Tuple[Optional[str], int]:
    """(words, asked): the description to ask about q.ranked[0], or None (the fallback question)."""
    qc, asked = g.cfg["questions"], q.ranked[0]
    memo = {}

    def pairs():  # every candidate against every region and the image: the listener's pairs, made once when needed
        if "table" not in memo:
            every = list(range(len(q.boxes)))
            memo["table"] = g._pairs(q, list(q.ranked), every, every)
        return memo["table"]
    stages = _from_beliefs(g, q) if qc["describe"] == "beliefs" else _from_captions(g, q, pairs)
    for texts, by_pipeline in stages:
        if not texts:
            continue
        if by_pipeline:
            said = _heard_by_pipeline(g, q, texts, int(qc["pipeline_hearings"]))
            if said is not None:
                return said, asked
            continue
        needs_pairs = any(kind != "self" for _, kind in texts)  # listener.listen hears the rest by the pairs
        scores = listener.listen(g, q, texts, pairs() if needs_pairs else None,
                                 float(g.cfg["relational_stage"]["self_weight"]))
        heard, k = listener.choose(texts, scores, list(q.ranked), asked, float(qc["listener_margin"]))
        if k >= 0:
            return heard[k].text, asked
    return None, asked


def _heard_by_pipeline(g, q, texts, most: int) -> Optional[str]:
    """The first of `texts` (by listener.PREFERENCE, then as generated) that the pipeline itself, grounding it over the
    offered candidates, brings back to the asked object first; at most `most` tried. A count is heard over every
    allowed region, as it was counted (describe.counted): among the offered ones alone another would be "second"."""
    order = sorted(range(len(texts)), key=lambda k: -listener.PREFERENCE[texts[k][1]])
    for k in order[:most]:
        text, kind = texts[k]
        if g.reheard(q, text, q.allowed if kind == "counted" else None).ranked[0] == q.ranked[0]:
            return text
    return None


def _from_beliefs(g, q):
    """(texts, heard by the pipeline) per stage: what no other candidate may be, then a place or a landmark."""
    qc, asked = g.cfg["questions"], q.ranked[0]
    b = list(g.beliefs(q))
    said = user_noun.head_noun(tokenize(q.own))
    b[asked] = beliefs.with_user_noun(b[asked], said[2] if said else None)
    yield listener.distinct(describe.self_descriptions(b, asked, q.ranked)), False
    pts = g.points(q)
    if pts is None:
        return
    u = (q.geo_boxes[:, 0] + q.geo_boxes[:, 2]) / 2  # image centres as the viewpoint sees them
    yield listener.distinct(describe.placed(b, asked, pts, u, float(qc["place_margin_m"]),
                                            float(qc["place_margin_px"])) +
                            describe.nearest(b, asked, pts, float(qc["nearest_margin_m"]))), qc["pipeline_hearings"] > 0


def _from_captions(g, q, pairs):
    """(texts, heard by the pipeline: never) per stage: the S-LSTM's captions, then "<caption / the user's bare words>
    on the left|right" and "... nearest to <landmark>" (and the R-LSTM's captions, with
    questions.relational_captions)."""
    qc, asked = g.cfg["questions"], q.ranked[0]
    own = q.captions[asked] if g.cfg["self_stage"]["beam"] <= 1 else None
    yield _user_nouns(g, q, listener.descriptions(g, q, None, 0, int(qc["listener_beam"]), False, own)), False
    near = (g.calibration.act or {}).get("near_nats")
    phrases = [q.captions[asked], "" if q.decision["relation"] else q.own]
    pools = listener.pools_of(g, q, phrases, near)  # the objects each phrase fits, for both
    texts = listener.positional(g, q, phrases, near, pools) + \
        listener.nearest(g, q, phrases, near, float(qc["nearest_margin_m"]), pools)
    if qc["relational_captions"]:
        texts = listener.descriptions(g, q, pairs(), int(qc["listener_contexts"]), int(qc["listener_beam"]), True,
                                      own) + texts
    yield _user_nouns(g, q, texts), False


def _user_nouns(g, q, texts: List[Tuple[str, str]]) -> List[Tuple[str, str]]:
    """The texts with the user's name for the object where they name another category (questions.keep_user_noun)."""
    if not g.cfg["questions"]["keep_user_noun"]:
        return texts
    stops = g.cfg["referent_phrase"]["stop_words"]
    return listener.distinct([(user_noun.keep(t, q.own, stops), kind) for t, kind in texts])
