"""The listener's batched hearing: all descriptions scored together give each one the scores it gets when scored
alone, pair by pair over every pair the relational stage would form (nothing left out changes a score)."""
import numpy as np
import pytest
import torch

from ingress_ros1.grounding import asking, listener, perspective
from ingress_ros1.grounding.context import Query
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.models.landmark_prior import likely_landmarks, pair_cel
from query_helpers import self_staged

TEXTS = [("the red cup", "self"), ("the marker pen nearest to the blue felt tip", "relational"),
         ("the leftmost object", "relational"), ("the small bowl", "self"),
         ("the cup to the left of the bowl", "relational"), ("the third felt pen from the right", "relational")]


@pytest.fixture(scope="module")
def setup():
    g = Grounder()
    q = self_staged(g)
    q.ranked = [int(i) for i in np.argsort(q.cel)[:6]]
    every = list(range(len(q.boxes)))
    return g, q, g._pairs(q, q.ranked, every, every)


def alone(g, q, text, kind, weight):
    """One description's scores the unbatched way: every pair the relational stage would pair, each scored."""
    cands = q.ranked
    if kind == "self":
        return -g.slstm.cel(q.feats[cands], text).numpy()
    every = list(range(len(q.boxes)))
    prior = g._context_priors(q.feats, g._whole(q.req.rgb, *q.size), [text])[0]
    ctx = likely_landmarks(every, prior, float(g.cfg["relational_stage"]["landmark_margin"]))
    p = g._pairs(q, cands, ctx, every)
    own = g.slstm.cel(q.feats[cands], g._own_phrase(text)).numpy()
    loss = pair_cel(g.rlstm, g.slstm, p.cond, p.fc, p.ctxs, text, prior[torch.tensor(p.ctxs)]).numpy() + \
        weight * own[[cands.index(r) for r in p.refs]]
    refs = np.array(p.refs)
    return np.array([-loss[refs == c].min() for c in cands])


def test_descriptions_heard_together_score_as_heard_alone(setup):
    g, q, table = setup
    weight = float(g.cfg["relational_stage"]["self_weight"])
    together = listener.listen(g, q, TEXTS, table, weight)
    assert together.shape == (len(TEXTS), len(q.ranked))
    for k, (text, kind) in enumerate(TEXTS):
        np.testing.assert_allclose(together[k], alone(g, q, text, kind, weight), atol=1e-4, err_msg=text)
    backwards = listener.listen(g, q, TEXTS[::-1], table, weight)[::-1]
    np.testing.assert_allclose(backwards, together, atol=1e-4)


def test_relational_descriptions_come_from_the_pair_table(setup):
    g, q, table = setup
    texts = listener.descriptions(g, q, table, 4, 1, relational=True, own=q.captions[q.ranked[0]])
    assert texts and all(kind == "relational" and listener.usable(t) for t, kind in texts)
    assert len(texts) <= 5  # four likeliest contexts and the image, distinct


def test_positional_descriptions_say_where_the_asked_object_lies_among_those_its_words_fit(setup):
    g, q, _ = setup
    x = (q.geo_boxes[:, 0] + q.geo_boxes[:, 2]) / 2
    order = [int(i) for i in np.argsort(x)]
    old = q.ranked
    try:
        for r, side in ((order[0], "left"), (order[-1], "right"), (order[len(order) // 2], None)):
            q.ranked = [r] + [c for c in old if c != r]
            # every allowed region counts (no margin): only the leftmost / rightmost of them all gets a position
            texts = listener.positional(g, q, ["the object", "the object on the left"], None)  # placed: left out
            assert texts == ([(f"the object on the {side}", "positional")] if side else []), (r, texts)
        q.ranked = [order[len(order) // 2]] + [c for c in old if c != order[len(order) // 2]]
        # a margin below every other region's loss gap: no region the words fit as well, so nothing to place among
        assert listener.positional(g, q, ["the object"], -1e9) == []
    finally:
        q.ranked = old


def test_nearest_names_a_landmark_the_asked_object_is_clearly_closest_to(setup):
    g, q, _ = setup
    pts = perspective.centroids(q.req.depth, q.req.camera, q.boxes, g.cfg["perspective"]["centroid_inner"])
    caps, old, said, near = q.captions, q.ranked, 0, float(g.calibration.act["near_nats"])
    try:
        for r in range(len(q.boxes)):  # each region asked about in turn, by its own caption
            q.ranked = [r] + [c for c in old if c != r]
            (_, pool), = listener.pools_of(g, q, [caps[r]], near)
            for text, kind in listener.nearest(g, q, [caps[r]], near, 0.06):
                said += 1
                assert kind == "positional" and text.startswith(f"{caps[r]} nearest to ")
                m = caps.index(text[len(f"{caps[r]} nearest to "):])
                assert caps.count(caps[m]) == 1 and m != r and m not in pool and pool
                d = np.linalg.norm(pts - pts[m], axis=1)
                assert all(d[c] - d[r] >= 0.06 for c in pool), (text, d[r], min(d[pool]))
            # a margin no two objects on a table have: nothing is clearly nearest
            assert listener.nearest(g, q, [caps[r]], near, 5.0) == []
    finally:
        q.ranked = old
    assert said > 0
    depthless = Query(type(q.req)(q.req.rgb, q.req.expression, None, None, q.req.boxes), "ingress")
    depthless.ranked, depthless.allowed, depthless.captions = q.ranked, q.allowed, q.captions
    assert listener.nearest(g, depthless, [caps[q.ranked[0]]], near, 0.06) == []


def test_without_relational_captions_the_r_lstm_is_never_asked_to_describe(setup, monkeypatch):
    g, q, _ = setup
    q.decision, q.own = {"relation": False}, q.expr
    asked = []
    real = listener.descriptions

    def spy(g_, q_, table, contexts, beam, relational=False, own=None):
        asked.append(relational)
        return real(g_, q_, table, contexts, beam, relational, own)
    monkeypatch.setattr(listener, "descriptions", spy)
    monkeypatch.setitem(g.cfg["questions"], "listener_margin", 1e9)  # nothing comes back: every stage is tried
    monkeypatch.setitem(g.cfg["questions"], "relational_captions", False)
    monkeypatch.setitem(g.cfg["questions"], "describe", "captions")
    assert asking.question_words(g, q) == (None, q.ranked[0]) and asked == [False]
    monkeypatch.setitem(g.cfg["questions"], "relational_captions", True)
    asked.clear()
    asking.question_words(g, q)
    assert asked == [False, True]
