"""Geometric predicates and superlatives on hand-made layouts (camera view: lateral right +, depth away +)."""
from ingress_ros1 import config
from ingress_ros1.corpus import relations as R
from corpus_helpers import scene

CFG = config.settings("corpus").relations  # the shipped thresholds


def test_left_right_front_behind_on_a_cross():
    centre, left, right, front, back = scene(("bowl", "red", 0.0, 0.6), ("cup", "red", -0.2, 0.6),
                                             ("cup", "red", 0.2, 0.6),
                                             ("cup", "red", 0.0, 0.4), ("cup", "red", 0.0, 0.8))
    assert R.left_of(left, centre, CFG) is True and R.right_of(left, centre, CFG) is False
    assert R.right_of(right, centre, CFG) is True and R.left_of(right, centre, CFG) is False
    assert R.in_front_of(front, centre, CFG) is True and R.behind(front, centre, CFG) is False
    assert R.behind(back, centre, CFG) is True and R.in_front_of(back, centre, CFG) is False
    # a cup straight behind is neither left nor right of the bowl
    assert R.left_of(back, centre, CFG) is False and R.right_of(back, centre, CFG) is False


def test_diagonal_offsets_are_unclear_not_true():
    a, b = scene(("cup", "red", 0.0, 0.6), ("bowl", "red", 0.1, 0.7))  # 45 degrees: left? behind? too close to call
    assert R.left_of(a, b, CFG) is None
    assert R.in_front_of(a, b, CFG) is None


def test_near_and_far():
    a, b, c = scene(("cup", "red", 0.0, 0.6), ("bowl", "red", 0.1, 0.6), ("cup", "blue", 0.4, 0.6))
    assert R.near(a, b, CFG) is True
    assert R.near(c, a, CFG) is False


def test_between_needs_the_segment_and_not_its_ends():
    b, c, mid, off, beyond = scene(("bowl", "red", -0.2, 0.6), ("plate", "red", 0.2, 0.6), ("cup", "red", 0.0, 0.62),
                                   ("cup", "red", 0.0, 0.85), ("cup", "red", 0.3, 0.6))
    assert R.between(mid, b, c, CFG) is True
    assert R.between(off, b, c, CFG) is False
    assert R.between(beyond, b, c, CFG) is False


def test_leftmost_rightmost_middle_and_ordinals():
    objs = scene(("cup", "red", 0.1, 0.6), ("cup", "red", -0.2, 0.6), ("cup", "red", 0.25, 0.6),
                 ("cup", "red", -0.05, 0.6))
    # left to right: 1 (-0.2), 3 (-0.05), 0 (0.1), 2 (0.25)
    pick = lambda rel: R.superlative(rel, objs, CFG)[0].index
    assert pick("leftmost") == 1
    assert pick("rightmost") == 2
    assert pick("second_left") == 3
    assert pick("second_right") == 0
    assert pick("third_left") == 0
    assert R.superlative("middle", objs, CFG) == (None, objs)  # four cups have no middle one
    assert R.superlative("middle", objs[:3], CFG)[0].index == 0  # of 0, 1, 2: 1 < 0 < 2


def test_close_superlatives_are_not_decided():
    objs = scene(("cup", "red", -0.20, 0.6), ("cup", "red", -0.19, 0.7), ("cup", "red", 0.2, 0.6))
    win, close = R.superlative("leftmost", objs, CFG)
    assert win is None and {o.index for o in close} == {0, 1}


def test_closest_and_farthest_to_a_landmark():
    lm, a, b, c = scene(("bowl", "red", 0.0, 0.6), ("cup", "red", 0.12, 0.6), ("cup", "red", -0.25, 0.6),
                        ("cup", "red", 0.3, 0.8))
    assert R.superlative("closest_to", [a, b, c], CFG, lm)[0] is a
    assert R.superlative("farthest_from", [a, b, c], CFG, lm)[0] is c
    assert R.superlative("frontmost", [a, b, c], CFG)[0] is None  # a and b are at the same depth
    assert R.superlative("backmost", [a, b, c], CFG)[0] is c


from hypothesis import given, settings, strategies as st  # noqa: E402

coord = st.floats(-0.3, 0.3, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(coord, coord, coord, coord)
def test_converse_relations_agree_and_opposites_exclude(x1, d1, x2, d2):
    a, b = scene(("cup", "red", x1, 0.6 + d1), ("bowl", "red", x2, 0.6 + d2))
    for rel, conv, opp in (("left_of", "right_of", "right_of"), ("in_front_of", "behind", "behind")):
        v = R.binary(rel, a, b, CFG)
        assert R.binary(conv, b, a, CFG) == v  # a left of b  <=>  b right of a
        if v is True:
            assert R.binary(opp, a, b, CFG) is False and R.binary(rel, b, a, CFG) is False
    assert R.near(a, b, CFG) == R.near(b, a, CFG)
