"""The geometry's second opinion on superlatives: which relation the words name, which member of R' the centroids
pick, and how that stands to the networks' answer, inside the real pipeline too."""
import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.evaluation.latency import scene_request
from ingress_ros1.grounding import perspective, spatial_check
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
    # none, or two that disagree
    ("the red cup", None), ("the ball next to the box", None),
    ("the cup left of the bowl and right of the plate", None),
])
def test_the_cue_phrases_name_one_relation_the_longest_cue_winning(expr, rel):
    assert spatial_check.parse(expr, CFG["cues"]) == rel


PTS = np.array([[-0.20, 0, 0.9], [0.05, 0, 0.7], [0.30, 0, 1.1], [0.32, 0, 0.8]], float)  # x right, z away (m)


def test_the_extreme_member_of_r_prime_is_picked_only_when_it_leads_by_the_margin():
    assert spatial_check.verdict("leftmost", [0, 1, 2], PTS, 0.04) == 0
    assert spatial_check.verdict("frontmost", [0, 1, 2], PTS, 0.04) == 1
    assert spatial_check.verdict("backmost", [0, 1, 2], PTS, 0.04) == 2
    assert spatial_check.verdict("rightmost", [1, 2, 3], PTS, 0.04) is None  # 2 cm apart: too close to call
    assert spatial_check.verdict("rightmost", [1, 2], PTS, 0.04) == 2
    assert spatial_check.verdict("leftmost", [0], PTS, 0.04) is None  # nothing to compare with
    assert spatial_check.verdict("left_of", [0, 1], PTS, 0.04) is None  # to a landmark: no verdict
    unknown = PTS.copy()
    unknown[1] = np.nan
    assert spatial_check.verdict("leftmost", [0, 1], unknown, 0.04) is None


def test_the_opinion_compares_the_pick_with_the_answer_and_reads_the_centroids_only_for_a_relation():
    calls = []

    def points():
        calls.append(1)
        return PTS
    assert spatial_check.opinion("the leftmost cup", [0, 1, 2], 0, points, CFG) == "agreed"
    assert spatial_check.opinion("the leftmost cup", [0, 1, 2], 1, points, CFG) == "disagreed"
    assert spatial_check.opinion("the red cup", [0, 1, 2], 1, points, CFG) == "" and len(calls) == 2
    assert spatial_check.opinion("the cup left of the bowl", [0, 1, 2], 1, points, CFG) == "" and len(calls) == 2
    assert spatial_check.opinion("the leftmost cup", [0, 1, 2], 1, lambda: None, CFG) == ""  # no depth
    assert spatial_check.opinion("the leftmost cup", [0, 1, 2], 1, points, {**CFG, "use": False}) == ""


def test_a_cue_for_an_unknown_relation_is_refused_at_start():
    from ingress_ros1.settings.grounding import SpatialCheck
    with pytest.raises(ConfigError, match="unknown relation 'upmost'"):
        SpatialCheck(True, 0.04, {"upmost": ("on top",)})
    with pytest.raises(ConfigError, match="margin_m must be >= 0, got -1"):
        SpatialCheck(True, -1, {})


@pytest.fixture(scope="module")
def grounder():
    return Grounder()


def test_the_pipeline_weighs_the_geometrys_pick_against_its_answer_and_reads_centroids_once(grounder, monkeypatch):
    req = scene_request(20)
    ask = lambda e: grounder.ground(GroundingRequest(req.rgb, e, req.depth, req.camera, req.boxes.copy()))  # noqa
    base = ask("the leftmost cup")
    top = base.referred_idx
    other = next(i for i in base.relevant_idxs if i != top)
    assert ask("the red cup left of the bowl").scores["decision"]["spatial"] == ""  # to a landmark: no opinion
    calls = []
    real = perspective.view_centroids
    monkeypatch.setattr(perspective, "view_centroids", lambda *a: calls.append(1) or real(*a))
    for pick, said in ((top, "agreed"), (other, "disagreed")):
        monkeypatch.setattr(spatial_check, "verdict", lambda *a, p=pick: p)
        res = ask("the leftmost cup")
        assert res.scores["decision"]["spatial"] == said and res.referred_idx == top  # the answer stays
    assert len(calls) == 2  # once per request, however many hearings its question had
