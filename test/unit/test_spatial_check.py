"""The geometry's second opinion on superlatives: which relation the words name, which member of R' the centroids
pick, and how that stands to the networks' answer, inside the real pipeline too."""
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from ingress_ros1 import config
from ingress_ros1.evaluation.latency import scene_request
from ingress_ros1.grounding import decision, describe, perspective, spatial_check
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.grounding.types import GroundingRequest
from ingress_ros1.settings.schema import ConfigError

CFG = config.load("grounding")["decision"]["spatial_check"]


@pytest.mark.parametrize("expr, rel", [
    ("the leftmost mug", "leftmost"), ("the red cup on the left", "leftmost"), ("the left cup", "leftmost"),
    ("the nearest cup", "frontmost"), ("the cup closest to the camera", "frontmost"),
    ("the mug furthest away", "backmost"), ("the apple at the back of the table", "backmost"),
    ("the book on the left side of the table", "leftmost"), ("the cup on the far right", "rightmost"),
    # a relation to a landmark is named, so that its words are not read as a superlative
    ("the cup to the left of the bowl", "left_of"), ("the cup on the left side of the bowl", "left_of"),
    ("the cup nearest the bowl", "closest_to"), ("the mug furthest away from the plate", "farthest_from"),
    ("the cup in front of the box", "in_front_of"), ("the cup in front", "frontmost"),
    ("the ball next to the box", "near"), ("the ball adjacent to the box", "near"),
    ("the mug at the smallest distance from the plate", "closest_to"),
    ("the mug at the greatest distance from the plate", "farthest_from"),
    # an edge of the table is no landmark: the object nearest to it is the extreme one
    ("the duck closest to the left edge of the table", "leftmost"), ("the jar nearest the right side", "rightmost"),
    ("the cup on the near side of the box", "in_front_of"),  # "near" inside a longer cue does not count
    ("the cup left of the bowl next to the plate", "left_of"),  # "next to" yields: it places the landmark
    ("the mug closest to me", "frontmost"), ("the cup next to the camera", "frontmost"),
    ("the ball furthest from me", "backmost"),
    ("the ball beside the leftmost cup", None),  # "leftmost" names beside's own landmark: no reading
    ("the cup nearest the left edge of the plate", None),  # an object's edge is a landmark, not the table's side
    ("the cup between the bowl and the plate", "between"), ("the mug in between the jar and the box", "between"),
    ("the cup between the camera and the bowl", "in_front_of"),  # the camera is no landmark: in front of the bowl
    ("the ball on the other side of the box", "behind"), ("the jar between me and the plate", "in_front_of"),
    # none, or two that disagree
    ("the red cup", None),
    ("the cup left of the bowl and right of the plate", None),
])
def test_the_cue_phrases_name_one_relation_the_longest_cue_winning(expr, rel):
    found = spatial_check.parse(expr, CFG["cues"])
    assert (found and found[0]) == rel


def test_the_landmark_is_the_first_phrase_after_the_cue_that_names_an_object():
    words = CFG["scene_words"]
    expr = "the cup left of the bowl next to the plate"
    rel, end = spatial_check.parse(expr, CFG["cues"])
    assert rel == "left_of" and spatial_check.landmark_after(expr, end, ["the bowl next to the plate", "the plate"],
                                                             words) == "the bowl next to the plate"
    expr = "the apple at the back of the table"
    assert spatial_check.landmark_after(expr, spatial_check.parse(expr, CFG["cues"])[1], ["the table"], words) is None


PTS = np.array([[-0.20, 0, 0.9], [0.05, 0, 0.7], [0.30, 0, 1.1], [0.32, 0, 0.8]], float)  # x right, z away (m)


def test_the_extreme_member_of_r_prime_is_picked_only_when_it_leads_by_the_margin():
    assert spatial_check.verdict("leftmost", [0, 1, 2], PTS, 0.04) == 0
    assert spatial_check.verdict("frontmost", [0, 1, 2], PTS, 0.04) == 1
    assert spatial_check.verdict("backmost", [0, 1, 2], PTS, 0.04) == 2
    assert spatial_check.verdict("rightmost", [1, 2, 3], PTS, 0.04) is None  # 2 cm apart: too close to call
    assert spatial_check.verdict("rightmost", [1, 2], PTS, 0.04) == 2
    assert spatial_check.verdict("leftmost", [0], PTS, 0.04) is None  # nothing to compare with
    unknown = PTS.copy()
    unknown[1] = np.nan
    assert spatial_check.verdict("leftmost", [0, 1], unknown, 0.04) is None


def test_a_relation_to_a_landmark_picks_the_only_member_clearly_on_its_side_or_the_nearest():
    assert spatial_check.verdict("left_of", [0, 2, 3], PTS, 0.04, land=1) == 0  # 25 cm left, 20 cm nearer the back
    assert spatial_check.verdict("right_of", [0, 2, 3], PTS, 0.04, land=1) is None  # two on that side
    assert spatial_check.verdict("right_of", [0, 3], PTS, 0.04, land=1) == 3
    assert spatial_check.verdict("behind", [0, 2, 3], PTS, 0.04, land=1) is None  # 0 is 20 cm back but 25 cm across
    assert spatial_check.verdict("closest_to", [0, 2, 3], PTS, 0.02, land=1) == 3  # 28.8 cm against 32.0
    assert spatial_check.verdict("closest_to", [0, 2, 3], PTS, 0.04, land=1) is None  # ... not by 4 cm
    assert spatial_check.verdict("farthest_from", [0, 2, 3], PTS, 0.04, land=1) == 2  # 47 cm away
    assert spatial_check.verdict("closest_to", [1, 2, 3], PTS, 0.02, land=1) == 3  # the landmark is never the pick
    assert spatial_check.verdict("closest_to", [0, 2, 3], PTS, 0.02) is None  # no landmark
    assert spatial_check.verdict("near", [0, 2, 3], PTS, 0.02, land=1) == 3  # next to it: the nearest member
    row = np.array([[-0.20, 0, 0.9], [0.05, 0, 0.92], [0.30, 0, 0.9], [0.60, 0, 0.9]], float)
    # between 0 and 2: 1 lies 2 cm off the stretch joining them; 3 is on the same line, 30 cm beyond its end
    assert spatial_check.verdict("between", [1, 3], row, 0.04, land=0, land2=2) == 1
    assert spatial_check.verdict("between", [1, 3], row, 0.04, land=0) is None  # one landmark of two
    assert spatial_check.landmark(np.array([3.0, 1.0, 2.5]), 1.0) == 1
    assert spatial_check.landmark(np.array([3.0, 1.0, 1.5]), 1.0) is None  # not clear by the lead


def _fake(expr, relevant, fit=(9.0, 1.0, 9.0, 9.0), pts=PTS, cfg=CFG):
    """A Grounder and query with what second_opinion reads: the config, the landmark phrase's fit, the centroids."""
    calls = []
    g = SimpleNamespace(cfg={"decision": {"spatial_check": cfg}},
                        slstm=SimpleNamespace(cel=lambda f, text: calls.append(text) or torch.tensor(fit) / 3),
                        points=lambda q: calls.append("points") or pts)
    return g, SimpleNamespace(expr=expr, relevant=relevant, feats=None, memo={}, boxes=np.zeros((len(fit), 4))), calls


def test_between_reads_two_landmarks_joined_by_one_and():
    row = np.array([[-0.20, 0, 0.9], [0.05, 0, 0.92], [0.30, 0, 0.9], [0.60, 0, 0.9]], float)
    fits = {"the bowl": [1.0, 9.0, 9.0, 9.0], "the plate": [9.0, 9.0, 1.0, 9.0]}
    calls = []
    g = SimpleNamespace(cfg={"decision": {"spatial_check": CFG}}, points=lambda q: row,
                        slstm=SimpleNamespace(cel=lambda f, text: calls.append(text) or torch.tensor(fits[text]) / 3))
    q = SimpleNamespace(expr="the cup between the bowl and the plate", relevant=[1, 3], feats=None, memo={},
                        boxes=np.zeros((4, 4)))
    marks = ["the bowl and the plate", "the plate"]
    assert spatial_check.second_opinion(g, q, 1, marks) == "agreed" and calls == ["the bowl", "the plate"]
    assert spatial_check.second_opinion(g, q, 3, marks) == "disagreed"
    calls.clear()  # "and" said twice: which one joins the two landmarks is not read
    q.expr = "the cup between the red and white bowl and the plate"
    marks = ["the red and white bowl and the plate", "white bowl and the plate", "the plate"]
    assert spatial_check.second_opinion(g, q, 1, marks) == "" and calls == []
    fits["the plate"] = fits["the bowl"]  # both phrases fit the same region: not two landmarks
    q.expr = "the cup between the bowl and the plate"
    assert spatial_check.second_opinion(g, q, 1, ["the bowl and the plate", "the plate"]) == ""


def test_the_landmark_fit_the_prior_scored_is_read_not_scored_again():
    g, q, calls = _fake("the cup left of the bowl", [0, 2, 3])
    q.memo[spatial_check.FITS] = {"the bowl": torch.tensor([9.0, 1.0, 9.0, 9.0, 0.5]) / 3}  # the image's row last
    assert spatial_check.second_opinion(g, q, 0, ["the bowl"]) == "agreed" and calls == ["points"]
    calls.clear()  # the kept fit decides: here no region leads on it, so there is no landmark and no opinion
    q.memo[spatial_check.FITS] = {"the bowl": torch.tensor([9.0, 1.0, 1.2, 9.0, 0.5]) / 3}
    assert spatial_check.second_opinion(g, q, 0, ["the bowl"]) == "" and calls == []


def test_the_opinion_compares_the_pick_with_the_answer_and_computes_only_what_the_relation_needs():
    g, q, calls = _fake("the leftmost cup", [0, 1, 2])
    assert spatial_check.second_opinion(g, q, 0, []) == "agreed" and calls == ["points"]
    assert spatial_check.second_opinion(g, q, 1, []) == "disagreed"
    g, q, calls = _fake("the red cup", [0, 1, 2])
    assert spatial_check.second_opinion(g, q, 1, []) == "" and calls == []
    g, q, calls = _fake("the cup left of the bowl", [0, 2, 3])
    assert spatial_check.second_opinion(g, q, 0, ["the bowl"]) == "agreed" and calls == ["the bowl", "points"]
    g, q, calls = _fake("the cup left of the bowl", [0, 2, 3], fit=(9.0, 1.0, 1.5, 9.0))
    assert spatial_check.second_opinion(g, q, 0, ["the bowl"]) == "" and calls == ["the bowl"]  # landmark unclear
    g, q, calls = _fake("the nearest cup to the bowl", [0, 1, 2])
    assert spatial_check.second_opinion(g, q, 1, ["the bowl"]) == "" and calls == []  # relative to the bowl: not read
    g, q, calls = _fake("the cup closest to the camera", [0, 1, 2])
    assert spatial_check.second_opinion(g, q, 1, ["the camera"]) == "agreed" and calls == ["points"]
    g, q, _ = _fake("the leftmost cup", [0, 1, 2], pts=None)
    assert spatial_check.second_opinion(g, q, 1, []) == ""  # no depth
    g, q, _ = _fake("the leftmost cup", [0, 1, 2], cfg={**CFG, "use": False})
    assert spatial_check.second_opinion(g, q, 1, []) == ""


def test_a_cue_for_an_unknown_relation_is_refused_at_start():
    from ingress_ros1.settings.grounding import SpatialCheck
    with pytest.raises(ConfigError, match="unknown relation 'upmost'"):
        SpatialCheck(True, 0.04, 1.0, (), {"upmost": ("on top",)})
    with pytest.raises(ConfigError, match="margin_m must be >= 0, got -1"):
        SpatialCheck(True, -1, 1.0, (), {})
    with pytest.raises(ConfigError, match="landmark_lead must be >= 0, got -2"):
        SpatialCheck(True, 0.04, -2, (), {})
    with pytest.raises(ConfigError, match="the cue ' ' has no words"):
        SpatialCheck(True, 0.04, 1.0, (), {"leftmost": (" ",)})
    with pytest.raises(ConfigError, match="'on the left' names both leftmost and left_of"):
        SpatialCheck(True, 0.04, 1.0, (), {"leftmost": ("on the left",), "left_of": ("on the left",)})


@pytest.fixture(scope="module")
def grounder():
    return Grounder()


def test_the_pipeline_weighs_the_geometrys_pick_against_its_answer_and_reads_centroids_once(grounder, monkeypatch):
    req = scene_request(20)
    ask = lambda e: grounder.ground(GroundingRequest(req.rgb, e, req.depth, req.camera, req.boxes.copy()))  # noqa
    base = ask("the leftmost cup")
    top = base.referred_idx
    other = next(i for i in base.relevant_idxs if i != top)
    assert ask("the red cup next to the bowl").scores["decision"]["spatial"] == ""  # a relation it does not read
    calls = []
    real = perspective.view_centroids
    monkeypatch.setattr(perspective, "view_centroids", lambda *a: calls.append(1) or real(*a))
    monkeypatch.setattr(describe, "self_descriptions", lambda *a: [])  # the question goes on to a place
    sure = {}
    for pick, said in ((top, "agreed"), (other, "disagreed")):
        monkeypatch.setattr(spatial_check, "verdict", lambda *a, p=pick: p)
        res = ask("the leftmost cup")
        assert res.scores["decision"]["spatial"] == said and res.referred_idx == top  # the answer stays
        sure[said] = decision.confidence(np.asarray(res.probabilities), top, res.scores["decision"],
                                         grounder.calibration.act)
    assert sure["agreed"] > sure["disagreed"]  # the geometry's word counts
    assert res.is_ambiguous  # it disagreed: ask, in the place stage's words
    assert res.question_words.endswith(("left", "right", "front", "back")) or " nearest to " in res.question_words
    assert len(calls) == 2  # once per request: the check and the question's places read the same centroids
