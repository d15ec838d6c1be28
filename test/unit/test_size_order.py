"""Size words of the referent ("the biggest apple", "the smaller mug") pick the member of R' largest or smallest in
metres, from depth; a size word of the landmark, a close runner-up or missing depth leave it to the networks."""
import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.grounding import relevancy_clustering, size_order
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.geometry import Intrinsics
from ingress_ros1.grounding.types import GroundingRequest
from ingress_ros1.models import region_features as RF
from ingress_ros1.world.scene import sample_scene
from ingress_ros1.world.sim_world import SimWorld

K = Intrinsics(640, 480, 500.0, 500.0, 320.0, 240.0)


def _areas(boxes, depth):
    """The metric box areas the grounder reads from its region geometry (none without depth)."""
    return size_order.areas(RF.geometry(boxes, 640, 480, depth, K.fx, K.fy))


def test_parse_reads_the_size_words_of_the_referents_own_phrase():
    assert size_order.parse("the biggest red apple") == 1
    assert size_order.parse("the smaller mug") == -1
    assert size_order.parse("the red apple") is None
    assert size_order.parse("the biggest smallest cup") is None  # words that disagree: no guess
    assert size_order.parse("the biggest jar", "the second biggest jar") is None  # a ranked size is not the biggest
    # the referent's phrase cut from "the one nearest to the biggest bowl": the size word is the landmark's
    assert size_order.parse("the biggest bowl", "the one nearest to") is None
    smallest = -1
    assert size_order.parse("the smallest tangerine", "the smallest tangerine behind") == smallest


def test_before_landmark_is_the_expression_up_to_its_first_landmark_phrase():
    cut = size_order.before_landmark("the cup nearest to the biggest bowl", ["the biggest bowl"])
    assert cut == "the cup nearest to"
    assert size_order.before_landmark("the biggest cup", []) == "the biggest cup"


def test_the_pick_is_by_metric_size_not_by_pixels():
    depth = np.full((480, 640), 1.0, np.float32)
    depth[:, 320:] = 2.0  # the right half is twice as far
    boxes = np.array([[100, 100, 160, 160], [400, 100, 440, 140], [200, 300, 230, 330]], np.float32)
    # box 0: 60 px at 1 m (0.12 m); box 1: 40 px at 2 m (0.16 m); box 2: 30 px at 1 m (0.06 m)
    big, small = 1, -1
    assert size_order.pick(big, [0, 1, 2], _areas(boxes, depth), 1.3) == 1
    assert size_order.pick(small, [0, 1, 2], _areas(boxes, depth), 1.3) == 2
    assert size_order.pick(big, [0, 2], _areas(boxes, depth), 1.3) == 0  # only R' is compared
    assert size_order.pick(big, [0, 1], _areas(boxes, depth), 2.0) is None  # 0.0256 vs 0.0144 m^2: too close at 2x
    assert size_order.pick(big, [1], _areas(boxes, depth), 1.3) is None  # nothing to compare with
    assert size_order.pick(big, [0, 1], _areas(boxes, None), 1.3) is None  # no depth: the networks decide
    holes = depth.copy()
    holes[100:140, 400:440] = 0.0
    assert size_order.pick(big, [0, 1], _areas(boxes, holes), 1.3) is None  # one box without depth


@pytest.fixture(scope="module")
def apples():
    """A rendered tabletop of apples of more than one size, with their true sizes."""
    wcfg = config.load("world")
    for seed in range(40):
        w = SimWorld(wcfg)
        w.load(sample_scene(seed, 3, wcfg, categories=["apple"] * 3))
        f = w.render()
        truth = [o for o in w.ground_truth(f) if o.visible_pixels > 0]
        w.close()
        sizes = [o.size for o in truth]
        if len(truth) == 3 and len(set(sizes)) == 3:
            return f, np.array([o.box for o in truth], np.float32), sizes
    pytest.skip("no seed gave three apples of three sizes")


@pytest.mark.parametrize("words, size", [("the biggest apple", "large"), ("the smallest apple", "small")])
def test_the_biggest_and_smallest_apple_are_picked_by_their_size(apples, words, size, monkeypatch):
    f, boxes, sizes = apples
    picks, real = [], size_order.pick
    monkeypatch.setattr(size_order, "pick", lambda *a: picks.append(real(*a)) or picks[-1])
    res = Grounder().ground(GroundingRequest(f.rgb, words, f.depth, f.K, boxes))
    assert sizes[res.referred_idx] == size
    assert picks and picks[-1] == res.referred_idx  # the size order made the pick


def test_a_size_word_of_the_landmark_keeps_only_that_landmark():
    depth = np.full((480, 640), 1.0, np.float32)
    boxes = np.array([[100, 100, 160, 160], [300, 100, 320, 120], [400, 300, 440, 340]], np.float32)
    assert size_order.landmark("the smallest box", [0, 1, 2], _areas(boxes, depth), 1.3) == [1]
    assert size_order.landmark("the biggest box", [1, 2], _areas(boxes, depth), 1.3) == [2]
    assert size_order.landmark("the red box", [0, 1, 2], _areas(boxes, depth), 1.3) == [0, 1, 2]
    assert size_order.landmark("the small cup and the biggest box", [0, 1, 2], _areas(boxes, depth), 1.3) == [0, 1, 2]


def test_r_prime_keeps_only_members_within_the_cel_gap_of_the_best():
    cel = np.array([1.2, 0.4, 2.0, 1.4, 0.9])
    assert relevancy_clustering.within([1, 4, 0, 3, 2], cel, 1.0) == [1, 4, 0, 3]  # 2.0 is 1.6 behind 0.4
    assert relevancy_clustering.within([1, 4, 0, 3, 2], cel, 0.6) == [1, 4]
    assert relevancy_clustering.within([1, 4, 0, 3, 2], cel, 0.0) == [1, 4, 0, 3, 2]  # 0: the whole cluster
    assert relevancy_clustering.within([2], cel, 0.1) == [2]
