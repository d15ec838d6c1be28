"""Questions say only what the robot is sure of: beliefs from the S-LSTM's noun-substitution posterior, which regions a
description may fit, and descriptions that no other candidate may be (own words, a place, a count, a landmark)."""
import numpy as np
import pytest

from ingress_ros1.corpus.reading import read
from ingress_ros1.grounding import asking, beliefs, describe
from ingress_ros1.grounding.beliefs import Belief, may_fit, surely_fits
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.grounding.user_noun import head_noun
from query_helpers import self_staged

RED_CUP = Belief("red", "cup", None, "")
UNSURE_RED = Belief("red", None, None, "", ("cup", "mug"))
RED_TOY = Belief("red", None, "toy", "", ("ball", "block"))


def test_a_region_may_fit_what_it_is_not_known_not_to_be():
    assert may_fit(Belief("red", "cup"), RED_CUP) and not may_fit(Belief("blue", "cup"), RED_CUP)
    assert not may_fit(Belief(None, "mug"), RED_CUP)
    assert may_fit(Belief("red", "mug"), UNSURE_RED) and not may_fit(Belief("red", "bowl"), UNSURE_RED)
    assert may_fit(Belief(None, "block"), RED_TOY) and not may_fit(Belief(None, "toy duck"), RED_TOY)
    assert may_fit(Belief("red", None, "toy"), RED_TOY) and not may_fit(Belief(None, None, "container"), RED_TOY)
    assert not may_fit(Belief(None, "cup", None, "zesty"), RED_CUP)  # sure it has no label
    assert may_fit(Belief(None, "cup", None, "zesty"), Belief("red", "cup", None, None))  # not sure of the label


def test_sure_only_of_what_it_is_sure_of():
    assert surely_fits(Belief("red", "cup"), RED_CUP) and not surely_fits(Belief("red", "cup"), UNSURE_RED)
    assert surely_fits(Belief("red"), UNSURE_RED) and surely_fits(Belief(None, None, "toy"), RED_TOY)


def test_a_description_says_the_plainest_noun_and_never_the_colour_twice():
    assert Belief("orange", "orange").text() == "the orange tangerine"
    assert Belief("red", None, "toy", "zesty").text() == "the red zesty toy"
    assert Belief("blue").text() == "the blue object"
    assert Belief("orange", None, "fruit").text() == "the orange piece of fruit"  # "the orange fruit" is an orange
    assert read(Belief("orange", None, "fruit").text()).target.category == "fruit"
    assert read("the orange tangerine").target.category == "orange"
    assert read("the orange block").target.colour == "orange"  # a colour that is also a noun, read as the colour


def test_the_user_noun_only_where_the_robot_is_not_sure_and_it_may_be():
    assert beliefs.with_user_noun(UNSURE_RED, "mug").category == "mug"
    assert beliefs.with_user_noun(UNSURE_RED, "bowl") == UNSURE_RED  # the networks rule it out
    assert beliefs.with_user_noun(RED_CUP, "mug") == RED_CUP  # sure of its own
    assert beliefs.with_user_noun(RED_TOY, "jar") == RED_TOY  # not of its class


def test_own_words_only_when_no_other_offered_candidate_may_be_it():
    b = [RED_CUP, Belief("red", "cup", None, ""), Belief("blue", "cup", None, "")]
    assert describe.self_descriptions(b, 0, [0, 2]) == [("the red cup", "self")]
    assert describe.self_descriptions(b, 0, [0, 1]) == []


def _row(xs, z=None):
    return np.array([[x, 0.0, 1.0 if z is None else z[i]] for i, x in enumerate(xs)], np.float32)


def test_a_place_only_where_it_is_clear_in_metres_and_in_the_picture():
    b = [RED_CUP, RED_CUP, Belief("blue", "cup", None, "")]
    pts = _row([-0.2, 0.0, -0.4])  # the blue cup, further left, is not a red cup
    texts = dict(describe.placed(b, 0, pts, np.array([100.0, 300, 20]), 0.05, 15))
    assert texts.get("the red cup on the left") == "placed" and "the cup on the left" not in texts
    assert describe.placed(b, 0, _row([-0.02, 0.0, -0.4]), np.array([100.0, 300, 20]), 0.05, 15) == []  # too close
    assert describe.placed(b, 0, pts, np.array([300.0, 290, 20]), 0.05, 15) == []  # not so in the picture


def test_a_count_only_along_a_row_of_objects_all_sure_to_fit():
    b = [RED_CUP] * 4
    u = np.array([300.0, 100, 500, 700])
    texts = dict(describe.placed(b, 0, _row([0.0, -0.2, 0.2, 0.4]), u, 0.05, 15))
    assert texts.get("the second red cup from the left") == "counted"
    assert texts.get("the third red cup from the right") == "counted"
    unsure = [RED_CUP, UNSURE_RED, RED_CUP, RED_CUP]  # one may be a mug: a count would be a guess
    assert not [t for t, k in describe.placed(unsure, 0, _row([0.0, -0.2, 0.2, 0.4]), u, 0.05, 15) if k == "counted"]


def test_a_landmark_only_where_nothing_else_may_be_taken_for_it():
    b = [RED_CUP, RED_CUP, Belief("green", "bowl", None, ""), Belief("green", None, None, "", ("bowl", "plate"))]
    pts = np.array([[0.0, 0, 1], [0.5, 0, 1], [0.1, 0, 1], [0.6, 0, 1]], np.float32)
    assert describe.nearest(b, 0, pts, 0.06) == []  # "the green bowl" may be either green region
    b[3] = Belief("yellow", "plate", None, "")
    assert describe.nearest(b, 0, pts, 0.06)[0] == ("the red cup nearest to the bowl", "nearest")  # the fewest words


@pytest.fixture(scope="module")
def scene():
    g = Grounder()
    return g, self_staged(g)


def test_beliefs_keep_the_caption_category_only_where_its_posterior_share_is_enough(scene):
    g, q = scene
    loose = beliefs.believe(g.slstm, q.feats, q.captions, 1e-9, 1e-9)
    strict = beliefs.believe(g.slstm, q.feats, q.captions, 0.8, 0.02)
    said = [b.category for b in loose]
    assert any(said) and all(b.category in (None, c) for b, c in zip(strict, said))
    r = next(i for i, b in enumerate(strict) if b.category)  # one sure region, checked by hand
    words = q.captions[r].split()
    s, e, _ = head_noun(words)
    variants = [" ".join(words[:s] + beliefs.NOUNS[c][0][0].split() + words[e:]) for c in beliefs.CATEGORIES]
    loss = np.array([g.slstm.cel(q.feats[[r]], t).item() * (len(t.split()) + 1) for t in variants])
    p = np.exp(-(loss - loss.min()))
    assert p[beliefs.CATEGORIES.index(said[r])] / p.sum() >= 0.8


def test_the_pipeline_hears_a_description_as_a_fresh_request_over_the_offered_candidates(scene):
    g, q = scene
    q.ranked = [int(i) for i in np.argsort(q.cel)[:3]]
    for text in ("the red cup on the left", "the second bowl from the right", "the blue object in front"):
        heard = g.reheard(q, text)
        req = type(q.req)(q.req.rgb, text, q.req.depth, q.req.camera, q.req.boxes, list(q.ranked))
        fresh = g.ground(req)
        assert heard.ranked[0] == fresh.referred_idx and heard.ranked[0] in q.ranked, text
        np.testing.assert_allclose(heard.probs, fresh.probabilities, atol=1e-5)
        # only the offered regions' fit is computed for a hearing; theirs is the fresh request's
        others = [i for i in range(len(q.boxes)) if i not in q.ranked]
        assert np.isnan(heard.cel[others]).all()
        np.testing.assert_allclose(heard.cel[q.ranked], np.asarray(fresh.cel)[q.ranked], atol=1e-5)


def test_a_placed_description_the_pipeline_sends_elsewhere_is_never_asked(scene, monkeypatch):
    g, q = scene
    q.ranked = [int(i) for i in np.argsort(q.cel)[:3]]
    texts = [("the red cup on the left", "placed"), ("the red cup nearest to the bowl", "nearest")]
    back = {t: g.reheard(q, t).ranked[0] == q.ranked[0] for t, _ in texts}
    said = asking._heard_by_pipeline(g, q, texts, 4)
    assert said == next((t for t, _ in texts if back[t]), None)
    monkeypatch.setattr(g, "reheard", lambda q_, t, among=None: type(q_)(q_.req, q_.method, ranked=[q_.ranked[1]]))
    assert asking._heard_by_pipeline(g, q, texts, 4) is None


def test_a_count_is_heard_over_every_allowed_region_as_it_was_counted(scene, monkeypatch):
    g, q = scene
    q.ranked = [int(i) for i in np.argsort(q.cel)[:2]]
    heard = []
    monkeypatch.setattr(g, "reheard", lambda q_, t, among=None: heard.append((t, among)) or
                        type(q_)(q_.req, q_.method, ranked=[q_.ranked[1]]))
    asking._heard_by_pipeline(g, q, [("the red cup on the left", "placed"),
                                     ("the second red cup from the left", "counted")], 4)
    assert heard == [("the red cup on the left", None), ("the second red cup from the left", q.allowed)]


def test_continuations_score_as_the_whole_expressions_do(scene):
    g, q = scene
    prefixes, conts = ["the red", "the", "the small white"], ["cup", "teddy bear", "mug on the left", "zesty box"]
    which = [k % len(prefixes) for k in range(6) for _ in conts]
    rows = [0, 3, 5]
    part = g.slstm.continuation_losses(q.feats[rows], prefixes, conts * 6, which).numpy().reshape(6, len(conts))
    for k in range(6):
        p = prefixes[k % 3]
        texts = [f"{p} {c}" for c in conts]
        whole = g.slstm.cels(q.feats[[rows[k % 3]] * len(conts)], texts, list(range(len(conts)))).numpy() * \
            np.array([len(t.split()) + 1 for t in texts])
        np.testing.assert_allclose(part[k] - part[k][0], whole - whole[0], atol=1e-3)


def test_a_phrase_is_described_by_what_its_words_say_and_never_more():
    assert beliefs.described("the red cup".split()) == Belief("red", "cup", None, None)
    assert beliefs.described("the orange tangerine".split()).colour == "orange"
    assert beliefs.described("the orange".split()) == Belief(None, "orange", "fruit", None)  # the fruit, no colour
    assert beliefs.described("the green toy".split()) == Belief("green", None, "toy", None)
    assert beliefs.described("the zesty box".split()).label == "zesty"
    assert beliefs.described("the shiny thing".split()) == Belief()  # says nothing the robot can check
    assert beliefs.described("the cup that is not red".split()) == Belief()  # a denial: nothing is read


def test_a_bare_phrase_singles_out_only_what_the_robot_is_sure_of():
    b = [RED_CUP, Belief("blue", "cup", None, ""), UNSURE_RED, Belief("red", "bowl", None, "")]
    red_cup = "the red cup".split()
    assert not beliefs.sure_single(red_cup, b, 0, [0, 1, 2, 3])  # region 2 may be a red cup
    assert beliefs.sure_single(red_cup, b, 0, [0, 1, 3])  # the blue cup and the red bowl cannot be
    assert not beliefs.sure_single("the cup".split(), b, 0, [0, 1, 3])  # the blue one is a cup too
    assert not beliefs.sure_single("the blue cup".split(), b, 0, [0, 1, 3])  # not sure the referred one is blue
    assert not beliefs.sure_single("the thing".split(), b, 0, [0])  # nothing said


def test_the_words_are_checked_against_what_the_robot_is_sure_of_about_the_answer():
    assert beliefs.words_agree("the red cup".split(), RED_CUP) == "sure"
    assert beliefs.words_agree("the cup".split(), RED_CUP) == "sure"
    assert beliefs.words_agree("the blue cup".split(), RED_CUP) == "contradicted"  # sure it is red
    assert beliefs.words_agree("the red bowl".split(), RED_CUP) == "contradicted"  # sure it is a cup
    assert beliefs.words_agree("the red cup".split(), UNSURE_RED) == ""  # red, but maybe not a cup
    assert beliefs.words_agree("the blue cup".split(), UNSURE_RED) == "contradicted"
    assert beliefs.words_agree("the shiny thing".split(), RED_CUP) == ""  # nothing said that it reads
    assert beliefs.words_agree("the cup that is not red".split(), RED_CUP) == ""  # a denial: nothing is read


def test_a_request_checks_its_words_against_the_answer_from_that_region_alone(monkeypatch):
    g = Grounder()
    q = self_staged(g)
    g.calibration.act = None  # as calibrate grounds: the check is made wherever the words say something
    rows = []
    real = beliefs.believe
    monkeypatch.setattr(beliefs, "believe", lambda slstm, feats, *a: rows.append(len(feats)) or real(slstm, feats, *a))
    res = g.ground(type(q.req)(q.req.rgb, "the red cup left of the bowl", q.req.depth, q.req.camera,
                               q.req.boxes.copy()))
    top = res.referred_idx
    alone = real(g.slstm, q.feats[[top]], [q.captions[top]], 0.8, 0.02)[0]
    assert rows[0] == 1  # the answer's caption variants only, not every region's
    assert res.scores["decision"]["words"] == beliefs.words_agree("the red cup".split(), alone)
    assert alone == real(g.slstm, q.feats, q.captions, 0.8, 0.02)[top]  # as the pass over every region has it


def test_the_decision_and_the_question_share_one_belief_pass(monkeypatch):
    g = Grounder()
    req = self_staged(g).req
    calls = []
    real = beliefs.believe
    monkeypatch.setattr(beliefs, "believe", lambda slstm, feats, *a: calls.append(len(feats)) or real(slstm, feats, *a))
    res = g.ground(type(req)(req.rgb, "the cup", req.depth, req.camera, req.boxes.copy()))
    # one pass over every region (a words check before it may believe a few members of R' on their own)
    assert res.is_ambiguous and calls.count(len(req.boxes)) == 1 and sum(calls) < 2 * len(req.boxes)
    assert "sure_single" in res.scores["decision"]
