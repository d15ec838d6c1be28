"""R-LSTM spatial inputs on hand-made layouts: offsets, set ranks (leftmost, second from the left), nearest."""
import numpy as np

from ingress_ros1.models.pair_features import LAYOUT, PAIR_BLOCKS, SPATIAL_DIM, pair_features

# three cups in a row (x = 100, 300, 500) and a bowl below the middle one
BOXES = np.array([[80, 100, 120, 140], [280, 100, 320, 140], [480, 100, 520, 140], [280, 300, 320, 340]], np.float32)
GEOM = np.zeros((4, 8), np.float32)


def feats(refs, ctxs, relevant=(0, 1, 2)):
    return pair_features(BOXES, GEOM, refs, ctxs, list(relevant), 960, 540)


def test_shape_and_image_context_flag():
    f = feats([0, 0], [-1, 3])
    assert f.shape == (2, SPATIAL_DIM)
    assert f[0, LAYOUT["whole_image"]][0] == 1 and f[1, LAYOUT["whole_image"]][0] == 0
    for block in PAIR_BLOCKS:  # no pair geometry against the whole image
        assert not f[0, LAYOUT[block]].any(), block
    assert f[1, LAYOUT["offsets"]].any()


def test_offsets_point_from_referent_to_context():
    f = feats([1], [3])[0]
    dx, dy = f[LAYOUT["offsets"]][:2]
    assert abs(dx) < 1e-6 and dy > 0.3  # the bowl is straight below the middle cup


def test_ranks_within_the_relevant_set():
    f = feats([0, 1, 2], [-1, -1, -1])
    left_rank = f[:, LAYOUT["left_rank"]].argmax(1)
    right_rank = f[:, LAYOUT["right_rank"]].argmax(1)
    assert list(left_rank) == [0, 1, 2] and list(right_rank) == [2, 1, 0]
    assert list(f[:, LAYOUT["middle"]][:, 0]) == [0, 1, 0]  # only the middle cup is "the middle one"


def test_nearest_to_the_context_among_the_set():
    f = feats([0, 1, 2], [3, 3, 3])
    closer = f[:, LAYOUT["closer"]].argmax(1)  # how many set members are nearer the bowl
    assert list(closer) == [1, 0, 1]


def test_the_context_is_not_counted_among_the_set():
    # "the cup closest to the middle cup": the middle cup is the context, not a rival of the referent
    f = feats([0, 2], [1, 1])
    assert list(f[:, LAYOUT["closer"]].argmax(1)) == [0, 0]


def test_between_needs_a_third_region_on_the_far_side():
    # the middle cup lies between the left and the right cup; the left cup lies between nothing
    f = feats([1, 0], [0, 1])
    assert f[0, LAYOUT["between"]][1] == 1 and f[1, LAYOUT["between"]][1] == 0


def test_metric_offsets_with_depth():
    # with depth the lateral offset is in metres: 200 px at 1 m with fx = 500 is 0.4 m
    geom = np.zeros((4, 8), np.float32)
    geom[:, 5] = 1.0
    geom[:, 6] = 40 * 1.0 / 500 * 10  # 40 px wide boxes, metric width in dm for fx = 500
    f = pair_features(BOXES, geom, [0], [1], [0, 1, 2], 960, 540)[0]
    dlat = f[LAYOUT["metric"]][2] / 5
    assert abs(dlat - 0.4) < 1e-3
