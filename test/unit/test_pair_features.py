"""R-LSTM spatial inputs on hand-made layouts: offsets, set ranks (leftmost, second from the left), nearest."""
import numpy as np

from ingress_ros1.models.pair_features import SPATIAL_DIM, pair_features

# three cups in a row (x = 100, 300, 500) and a bowl below the middle one
BOXES = np.array([[80, 100, 120, 140], [280, 100, 320, 140], [480, 100, 520, 140], [280, 300, 320, 340]], np.float32)
GEOM = np.zeros((4, 8), np.float32)
SET_OFF = 8 + 8 + 9 + 6 + 1  # where the set features start


def feats(refs, ctxs, relevant=(0, 1, 2)):
    return pair_features(BOXES, GEOM, refs, ctxs, list(relevant), 960, 540)


def test_shape_and_image_context_flag():
    f = feats([0, 0], [-1, 3])
    assert f.shape == (2, SPATIAL_DIM)
    assert f[0, SET_OFF - 1] == 1 and f[1, SET_OFF - 1] == 0
    assert not f[0, 8:SET_OFF - 1].any()  # no pair geometry against the whole image


def test_offsets_point_from_referent_to_context():
    f = feats([1], [3])[0]
    dx, dy = f[16], f[17]
    assert abs(dx) < 1e-6 and dy > 0.3  # the bowl is straight below the middle cup


def test_ranks_within_the_relevant_set():
    f = feats([0, 1, 2], [-1, -1, -1])
    left_rank = f[:, SET_OFF + 4:SET_OFF + 8].argmax(1)
    right_rank = f[:, SET_OFF + 8:SET_OFF + 12].argmax(1)
    assert list(left_rank) == [0, 1, 2] and list(right_rank) == [2, 1, 0]
    assert list(f[:, SET_OFF + 12]) == [0, 1, 0]  # only the middle cup is "the middle one"


def test_nearest_to_the_context_among_the_set():
    f = feats([0, 1, 2], [3, 3, 3])
    closer = f[:, 8 + 8 + 9:8 + 8 + 9 + 3].argmax(1)  # how many set members are nearer the bowl
    assert list(closer) == [1, 0, 1]
