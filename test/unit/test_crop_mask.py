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


def _reference_foreground(depth, min_height_m):
    """The mask written out for one crop, as the module's docstring states it (a plain per-crop least squares)."""
    S, ring = depth.shape[0], np.zeros(depth.shape, bool)
    r = crop_mask.RING_PX
    ring[:r], ring[-r:], ring[:, :r], ring[:, -r:] = True, True, True, True
    valid = np.isfinite(depth) & (depth > 0)
    vv, uu = np.nonzero(ring & valid)
    if len(uu) < crop_mask.MIN_RING_POINTS:
        return None
    A = np.column_stack([uu, vv, np.ones(len(uu))]).astype(np.float64)
    z = depth[vv, uu].astype(np.float64)
    coef = np.linalg.lstsq(A, 1.0 / z, rcond=None)[0]
    inl = np.abs(1.0 / np.maximum(A @ coef, 1e-6) - z) < crop_mask.INLIER_M
    if inl.sum() >= crop_mask.MIN_RING_POINTS:
        coef = np.linalg.lstsq(A[inl], 1.0 / z[inl], rcond=None)[0]
    gv, gu = np.mgrid[0:S, 0:S]
    fg = ~valid | (1.0 / np.maximum(coef[0] * gu + coef[1] * gv + coef[2], 1e-6) - depth >= min_height_m)
    p = np.pad(fg, 1)
    fg = np.array([[p[i:i + 3, j:j + 3].any() for j in range(S)] for i in range(S)])
    return fg if (fg & valid).sum() >= crop_mask.MIN_OBJECT_SHARE * S * S else None


def test_a_batch_of_crops_gets_each_crop_its_own_mask():
    """All crops masked in one batch, each as it would be alone: tilted tables, objects of several heights and places,
    a neighbour reaching into the ring, missing depth, a ring cut to one row."""
    rng = np.random.default_rng(3)
    depths = []
    for k in range(12):
        d = _tilted_table(z0=0.6 + 0.05 * k, slope=rng.uniform(-0.004, 0.004))
        y, x = rng.integers(14, 34, 2)
        d[y:y + 18, x:x + 14] -= rng.uniform(0.0005, 0.06)
        if k % 4 == 1:
            d[:10, 50:] -= 0.05  # a neighbour in the ring
        if k % 4 == 2:
            d[rng.random(d.shape) < 0.2] = 0.0  # holes
        depths.append(d)
    cut = np.zeros((64, 64), np.float32)
    cut[0], cut[20:44, 24:40] = 0.8, 0.75
    depths.append(cut)
    fgs = crop_mask.foregrounds(np.array(depths), 0.002)
    for d, fg in zip(depths, fgs):
        ref = _reference_foreground(d, 0.002)
        assert np.array_equal(fg, np.ones_like(fg) if ref is None else ref)
    assert not fgs[:12].all((1, 2)).all()  # most crops do get a mask
