"""Counted positions ("the third cup from the left"): parsed from the words, picked by ordering R'."""
import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.grounding import ordinal, perspective
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.grounding.types import GroundingRequest
from ingress_ros1.world.scene import sample_scene
from ingress_ros1.world.sim_world import SimWorld


@pytest.mark.parametrize("text, rank, side", [
    ("the second cup from the left", 1, "left"),
    ("counting from the right, the third hardcover book", 2, "right"),
    ("the 4th block from right", 3, "right"),
    ("the second of the three soft drink cans from the left", 1, "left"),
    ("The Fifth Apple From The Left", 4, "left"),
])
def test_counted_positions_are_read(text, rank, side):
    assert ordinal.parse(text) == ordinal.Counted(rank, side)


@pytest.mark.parametrize("text", ["the leftmost cup", "the cup left of the bowl", "the second cup",
                                  "the cup second from the left or the third from the left",
                                  "the second cup from the left, or from the right"])
def test_no_count_or_a_doubtful_one_is_left_to_the_networks(text):
    assert ordinal.parse(text) is None


def test_the_pick_orders_r_prime_by_box_centre_and_refuses_what_it_cannot_tell():
    boxes = np.array([[300, 0, 340, 40], [100, 0, 140, 40], [500, 0, 540, 40], [200, 0, 240, 40], [0, 0, 9, 9]])
    relevant = [0, 1, 2, 3]  # box 4 is not in R': never counted
    assert ordinal.pick(ordinal.Counted(1, "left"), relevant, boxes, 8.0) == 3
    assert ordinal.pick(ordinal.Counted(2, "right"), relevant, boxes, 8.0) == 3
    assert ordinal.pick(ordinal.Counted(3, "left"), relevant, boxes, 8.0) == 2
    assert ordinal.pick(ordinal.Counted(4, "left"), relevant, boxes, 8.0) is None  # R' has only four
    close = boxes.copy()
    close[3] = [295, 0, 335, 40]  # box 3's centre 5 px from box 0's
    assert ordinal.pick(ordinal.Counted(1, "left"), relevant, close, 8.0) is None


def test_promote_puts_the_pick_first_with_the_best_score_beside_the_networks_choice():
    ranked, best = ordinal.promote(1, [2, 0], {0: -3.0, 1: -5.0, 2: -1.0})
    assert ranked == [1, 2, 0] and best == {0: -3.0, 1: -1.0, 2: -1.0}  # the networks' choice as likely
    assert ordinal.promote(None, [2], {2: -1.0}) == ([2], {2: -1.0})
    assert ordinal.promote(2, [2, 0], {0: -3.0, 2: -1.0}) == ([2, 0], {0: -3.0, 2: -1.0})  # it agreed
    assert ordinal.promote(5, [2, 0], {0: -3.0, 2: -1.0}) == ([2, 0], {0: -3.0, 2: -1.0})  # not scored: unchanged


@pytest.fixture(scope="module")
def cups():
    wcfg = config.load("world")
    w = SimWorld(wcfg)
    w.load(sample_scene(5, 4, wcfg, categories=["cup"] * 4))
    f = w.render()
    truth = [o for o in w.ground_truth(f) if o.visible_pixels > 0]
    w.close()
    assert len(truth) == 4 and {o.category for o in truth} == {"cup"}
    return f, np.array([o.box for o in truth], np.float32), perspective.viewpoints_from_world(wcfg)


@pytest.mark.parametrize("words, rank, from_left", [("second", 1, True), ("third", 2, True), ("second", 1, False)])
def test_a_counted_cup_is_the_one_at_that_place_in_the_row(cups, words, rank, from_left):
    f, boxes, views = cups
    side = "left" if from_left else "right"
    res = Grounder().ground(GroundingRequest(f.rgb, f"the {words} cup from the {side}", f.depth, f.K, boxes,
                                             viewpoints=views))
    x = (boxes[:, 0] + boxes[:, 2]) / 2
    order = list(np.argsort(x if from_left else -x))
    assert res.referred_idx == order[rank]


def test_only_the_two_stage_method_counts_within_r_prime(cups, monkeypatch):
    f, boxes, views = cups
    g, seen, real = Grounder(), [], ordinal.pick
    monkeypatch.setattr(ordinal, "pick", lambda *a: seen.append(a[0]) or real(*a))
    ask = lambda method: g.ground(GroundingRequest(f.rgb, "the third cup from the left", f.depth, f.K, boxes,  # noqa: E731
                                                   viewpoints=views), method)
    ask("ingress")
    counted = len(seen)
    ask("exhaustive")
    assert counted >= 1 and len(seen) == counted  # the exhaustive method's R' is every object: it does not count


def test_a_count_counts_what_is_on_the_table_rejected_objects_too():
    """A correction after "no" ("the second cup from the left") counts every cup on the table, the rejected one too;
    a count that names the rejected one picks nothing."""
    from types import SimpleNamespace
    from ingress_ros1.grounding import relational_stage
    rc = {"counted_positions": True, "counted_min_gap_px": 8.0, "size_order": False}
    g = SimpleNamespace(cfg={"relational_stage": rc})
    boxes = np.array([[0, 0, 20, 20], [40, 0, 60, 20], [80, 0, 100, 20]], float)  # left to right
    q = SimpleNamespace(expr="the second cup from the left", relevant=[1, 2], counted_among=[0, 1, 2],
                        geo_boxes=boxes, own="the cup")  # region 0 was offered and rejected
    assert relational_stage.ordered_pick(g, q, []) == 1
    q.expr = "the third cup from the right"
    assert relational_stage.ordered_pick(g, q, []) is None
    q.expr, q.counted_among = "the second cup from the left", []  # a query without exclusions counts R'
    assert relational_stage.ordered_pick(g, q, []) == 2
