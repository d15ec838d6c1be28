"""Crop augmentation of S-LSTM training: seeded, changes crops within shape and range, keeps colour names, geometry
does what it says, and evaluation never sees it."""
import colorsys

import numpy as np
import pytest
import torch

from ingress_ros1 import config
from ingress_ros1.models.region_features import GEOM_DIM
from ingress_ros1.models.slstm import SLSTM
from ingress_ros1.models.vocab import Vocab
from ingress_ros1.training import augment, train_slstm
from ingress_ros1.training.regions import RegionSet

CFG = config.load("training")["slstm"]["augment"]
OFF = dict(CFG, box_scale=[1.0, 1.0], box_shift=0.0, brightness=0.0, contrast=0.0, saturation=0.0, hue_deg=0.0,
           blur_prob=0.0, noise_std=[0.0, 0.0], cutout_prob=0.0)


def _crops(n=12, seed=0):
    return torch.from_numpy(np.random.default_rng(seed).uniform(-1, 1, (n, 3, 64, 64)).astype(np.float32))


def test_same_seed_same_crops_other_seed_other_crops():
    x = _crops()
    a = augment.apply(x, np.random.default_rng(5), CFG)
    b = augment.apply(x, np.random.default_rng(5), CFG)
    c = augment.apply(x, np.random.default_rng(6), CFG)
    assert torch.equal(a, b)
    assert not torch.allclose(a, c, atol=1e-3)


def test_changes_every_crop_and_keeps_shape_dtype_and_range():
    x = _crops()
    y = augment.apply(x, np.random.default_rng(1), CFG)
    assert y.shape == x.shape and y.dtype == x.dtype
    assert y.min() >= -1 and y.max() <= 1
    per_sample = (y - x).abs().mean(dim=(1, 2, 3))
    assert (per_sample > 0.01).all()  # each sample is jittered, not one change for the whole batch


def test_with_every_knob_off_the_crops_pass_unchanged():
    x = _crops()
    assert torch.allclose(augment.apply(x, np.random.default_rng(0), OFF), x, atol=1e-5)


@pytest.mark.parametrize("rgb", [(200, 30, 30), (30, 160, 40), (40, 60, 200), (230, 210, 40), (240, 130, 20)])
def test_colour_jitter_keeps_the_colour_name(rgb):
    x = torch.tensor(rgb, dtype=torch.float32)[None, :, None, None].expand(64, 3, 64, 64) / 127.5 - 1
    y = augment.apply(x.contiguous(), np.random.default_rng(2), dict(CFG, cutout_prob=0.0, box_shift=0.0))
    hue0 = colorsys.rgb_to_hsv(*(v / 255 for v in rgb))[0]
    for s in (y + 1) / 2:
        pix = s.flatten(1).median(dim=1).values.tolist()
        d = abs(colorsys.rgb_to_hsv(*pix)[0] - hue0)
        assert min(d, 1 - d) * 360 < 12  # hue_deg is 4: the named colour stays the same


def test_grey_stays_grey_under_colour_jitter():
    y = torch.full((8, 3, 4, 4), 0.4)
    out = augment.colour_jitter(y, np.full(8, 1.1), np.full(8, 0.9), np.full(8, 1.15), np.full(8, 4.0))
    assert torch.allclose(out[:, 0], out[:, 1], atol=1e-5) and torch.allclose(out[:, 1], out[:, 2], atol=1e-5)


def test_box_jitter_zooms_in_and_cutout_paints_grey():
    x = -torch.ones(1, 3, 64, 64)
    x[:, :, 22:42, 22:42] = 1  # a 20 px white square in the middle
    zoomed = augment.box_jitter(x, np.array([0.5]), np.zeros((1, 2)))
    assert abs(int((zoomed[0, 0] > 0).sum()) - 40 * 40) < 200  # half the window: the square twice as wide
    shifted = augment.box_jitter(x, np.array([1.0]), np.array([[0.25, 0.0]]))  # window 16 px to the right
    assert (shifted[0, 0, 32, 6:26] > 0).all() and (shifted[0, 0, 32, 48:] == 0).all()  # grey beyond the crop
    y = augment.apply(_crops(4), np.random.default_rng(3), dict(OFF, cutout_prob=1.0))
    assert ((y == 0).all(dim=1).flatten(1).sum(1) >= int(0.15 * 64) ** 2).all()


def _tiny(n=8):
    rng = np.random.default_rng(0)
    rs = RegionSet([], rng.integers(0, 256, (n, 64, 64, 3), dtype=np.uint8), np.zeros((n, GEOM_DIM), np.float32),
                   np.zeros((0, 64, 64, 3), np.uint8), np.zeros((0, GEOM_DIM), np.float32))
    ex = [(i, ["the red cup" if i % 2 else "the blue bowl"]) for i in range(n)]
    vocab = Vocab.build([t for _, ts in ex for t in ts])
    torch.manual_seed(0)
    return rs, ex, SLSTM(vocab, 32, 32)


def test_augmentation_runs_in_training_steps_only(monkeypatch):
    rs, ex, model = _tiny()
    cfg = dict(config.load("training")["slstm"], batch=4)
    calls = []
    real = augment.apply
    monkeypatch.setattr(augment, "apply", lambda x, rng, c: calls.append(len(x)) or real(x, rng, c))
    v1 = train_slstm._epoch_loss(model, rs, ex, cfg, np.random.default_rng(1), None, False)
    v2 = train_slstm._epoch_loss(model, rs, ex, cfg, np.random.default_rng(2), None, False)
    assert calls == [] and v1 == v2  # evaluation: no augmentation, so the rng does not matter
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    train_slstm._epoch_loss(model, rs, ex, cfg, np.random.default_rng(1), opt, False)
    assert calls == [4, 4]  # every training step, every sample of it
