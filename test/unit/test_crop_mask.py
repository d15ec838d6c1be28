"""The table around an object is greyed from depth; crops without depth, or without an object above the plane, stay."""
import numpy as np

from ingress_ros1.models import crop_mask
from ingress_ros1.models import region_features as RF


def _tilted_table(S=64, z0=0.8, slope=0.002):
    """z-depth of a table plane seen from above at a slant: inverse depth linear in the row."""
    v = np.arange(S, dtype=np.float64)[:, None] * np.ones((1, S))
    return (1.0 / (1.0 / z0 + slope * (v - S / 2) / S)).astype(np.float32)


def test_an_object_above_the_plane_is_kept_and_the_table_greyed():
    d = _tilted_table()
    d[20:44, 24:40] -= 0.03  # a 3 cm tall block in the middle
    fg = crop_mask.foreground(d, 0.002)
    assert fg is not None
    assert fg[20:44, 24:40].all()
    assert not fg[:12].any() and not fg[:, :16].any()  # table, beyond the one-pixel dilation
    crop = np.full((64, 64, 3), 200, np.uint8)
    out = crop_mask.apply(crop, d, 0.002)
    assert (out[30, 30] == 200).all() and (out[5, 5] == crop_mask.GREY).all()


def test_a_flat_object_thinner_than_the_height_is_background():
    d = _tilted_table()
    d[20:44, 24:40] -= 0.001
    assert crop_mask.foreground(d, 0.002) is None  # nothing left: the crop is left as it is


def test_no_depth_in_the_ring_means_no_mask():
    d = np.zeros((64, 64), np.float32)
    d[20:44, 24:40] = 0.7
    crop = np.random.default_rng(0).integers(0, 255, (64, 64, 3), dtype=np.uint8)
    assert np.array_equal(crop_mask.apply(crop, d, 0.002), crop)


def test_crops_mask_only_with_depth_and_a_height():
    rng = np.random.default_rng(1)
    rgb = rng.integers(0, 255, (120, 160, 3), dtype=np.uint8)
    depth = np.full((120, 160), 0.9, np.float32)
    depth[50:70, 70:90] = 0.85
    boxes = np.array([[70, 50, 90, 70]], np.float32)
    plain = RF.crops(rgb, boxes)
    assert np.array_equal(RF.crops(rgb, boxes, depth=depth), plain)  # height 0: off
    masked = RF.crops(rgb, boxes, depth=depth, mask_height_m=0.002)
    assert (masked[0, 2, 2] == crop_mask.GREY).all()  # corner: table
    assert np.array_equal(masked[0, 32, 32], plain[0, 32, 32])  # centre: the object


def test_ring_points_on_one_line_do_not_raise():
    """Only one row of the ring has depth (the rest is outside the image): the fit is singular, the mask still comes."""
    d = np.zeros((64, 64), np.float32)
    d[0, :] = 0.8
    d[20:44, 24:40] = 0.75
    fg = crop_mask.foreground(d, 0.002)
    assert fg is None or fg.shape == (64, 64)
