"""Crop augmentation of S-LSTM training steps: box jitter, colour jitter within a colour name, blur, sensor noise,
cut-outs. Every sample of a batch draws its own parameters, all in one pass over the batch (torch), from the training
rng: the same seed gives the same crops. Never used in evaluation (train_slstm.py applies it to training steps only).

Crops come and go as the encoder's input: float32 NCHW in [-1, 1], where 0 is the grey that pads the crops."""
from __future__ import annotations

import math
from typing import Any, Dict

import numpy as np
import torch
import torch.nn.functional as F

_LUMA = torch.tensor([0.299, 0.587, 0.114])


def _uniform(rng: np.random.Generator, lo_hi, n: int) -> np.ndarray:
    lo, hi = (float(v) for v in lo_hi)
    return rng.uniform(lo, hi, n)


def box_jitter(x: torch.Tensor, scale: np.ndarray, shift: np.ndarray) -> torch.Tensor:
    """Per sample, the window of side `scale` (share of the crop) centred `shift` (share of the side, x and y) off
    the crop's centre, resized back to the crop size; outside the crop is grey."""
    s = torch.from_numpy(scale).float()
    t = torch.from_numpy(2 * shift).float()  # affine_grid's coordinates span [-1, 1]: twice the share
    theta = torch.zeros(len(x), 2, 3)
    theta[:, 0, 0], theta[:, 1, 1] = s, s
    theta[:, :, 2] = t
    grid = F.affine_grid(theta, list(x.shape), align_corners=False)
    return F.grid_sample(x, grid, mode="bilinear", padding_mode="zeros", align_corners=False)


def _hue_matrices(deg: np.ndarray) -> torch.Tensor:
    """(B, 3, 3) rotations of RGB about the grey axis by `deg` degrees (a hue shift that keeps grey grey)."""
    a = torch.from_numpy(np.radians(deg)).float()
    c, s = torch.cos(a)[:, None, None], torch.sin(a)[:, None, None]
    k = torch.full((3,), 1 / math.sqrt(3))
    kx = torch.tensor([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return c * torch.eye(3) + s * kx + (1 - c) * torch.outer(k, k)


def colour_jitter(y: torch.Tensor, bright: np.ndarray, contrast: np.ndarray, sat: np.ndarray,
                  hue_deg: np.ndarray) -> torch.Tensor:
    """`y` in [0, 1]: brightness, contrast (about the crop's mean grey), saturation (about each pixel's grey) scaled by
    the per-sample factors, then the hue rotated by `hue_deg`. All four are linear in the colour, so they run as one
    3x3 matrix per sample plus the contrast's grey offset (saturation and hue keep grey grey)."""
    b, c = torch.from_numpy(bright).float(), torch.from_numpy(contrast).float()
    s = torch.from_numpy(sat).float()[:, None, None]
    sat_m = s * torch.eye(3) + (1 - s) * torch.outer(torch.ones(3), _LUMA)
    m = torch.bmm(_hue_matrices(hue_deg), sat_m) * (b * c)[:, None, None]
    mean = (y.mean(dim=(2, 3)) * _LUMA).sum(1)  # the crop's mean grey
    offset = ((1 - c) * b * mean)[:, None, None]
    return (torch.baddbmm(offset, m, y.flatten(2))).view_as(y).clamp(0, 1)


def blur(y: torch.Tensor, sigma: np.ndarray) -> torch.Tensor:
    """Separable Gaussian blur with a sigma (pixels, > 0) per sample."""
    b, ch, h, w = y.shape
    rad = max(1, math.ceil(2.5 * float(sigma.max())))  # kernel half-width (pixels): 2.5 sigma of the widest
    r = torch.arange(-rad, rad + 1, dtype=torch.float32)
    sg = torch.from_numpy(np.asarray(sigma)).float()[:, None]
    k = torch.exp(-0.5 * (r[None] / sg) ** 2)
    k = (k / k.sum(1, keepdim=True)).repeat_interleave(ch, 0)  # (B*C, 2R+1)
    z = F.pad(y.reshape(1, b * ch, h, w), [rad] * 4, mode="replicate")
    z = F.conv2d(z, k[:, None, None, :], groups=b * ch)
    z = F.conv2d(z, k[:, None, :, None], groups=b * ch)
    return z.reshape(b, ch, h, w)


def cutout(y: torch.Tensor, on: np.ndarray, x0: np.ndarray, y0: np.ndarray, cw: np.ndarray,
           chh: np.ndarray) -> torch.Tensor:
    """Grey rectangles (corner x0, y0 and sides cw, chh, shares of the crop) over the samples where `on`."""
    _, _, h, w = y.shape
    t = lambda v, n: torch.from_numpy(v * n).float()[:, None, None]  # noqa: E731
    xs, ys = torch.arange(w, dtype=torch.float32)[None, None, :], torch.arange(h, dtype=torch.float32)[None, :, None]
    mask = (xs >= t(x0, w)) & (xs < t(x0 + cw, w)) & (ys >= t(y0, h)) & (ys < t(y0 + chh, h))
    mask &= torch.from_numpy(on)[:, None, None]
    return y.masked_fill(mask[:, None], 0.5)


def apply(x: torch.Tensor, rng: np.random.Generator, cfg: Dict[str, Any]) -> torch.Tensor:
    """The augmented batch: `x` float NCHW in [-1, 1] (the encoder's input), `cfg` the slstm/augment settings."""
    n = len(x)
    if n == 0:
        return x
    shift = rng.uniform(-cfg["box_shift"], cfg["box_shift"], (n, 2))
    x = box_jitter(x, _uniform(rng, cfg["box_scale"], n), shift)
    y = (x + 1) / 2
    j = lambda amp: 1 + rng.uniform(-amp, amp, n)  # noqa: E731
    y = colour_jitter(y, j(cfg["brightness"]), j(cfg["contrast"]), j(cfg["saturation"]),
                      rng.uniform(-cfg["hue_deg"], cfg["hue_deg"], n))
    sel = np.flatnonzero(rng.random(n) < cfg["blur_prob"])
    sigma = _uniform(rng, cfg["blur_sigma"], n)[sel]
    if len(sel):
        y = y.index_copy(0, torch.from_numpy(sel), blur(y[sel], sigma))
    std = _uniform(rng, cfg["noise_std"], n)
    gen = torch.Generator().manual_seed(int(rng.integers(2 ** 31)))
    y = y + torch.from_numpy(std).float()[:, None, None, None] * torch.randn(y.shape, generator=gen)
    on = rng.random(n) < cfg["cutout_prob"]
    cw, chh = _uniform(rng, cfg["cutout_size"], n), _uniform(rng, cfg["cutout_size"], n)
    y = cutout(y, on, rng.uniform(0, 1 - cw), rng.uniform(0, 1 - chh), cw, chh)
    return y.clamp(0, 1) * 2 - 1
