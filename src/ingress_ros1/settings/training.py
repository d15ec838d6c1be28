"""Settings of config/training.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple


@dataclass(frozen=True)
class Augment:
    """slstm/augment: crop augmentation of S-LSTM training steps (training/augment.py), drawn per sample."""
    # box jitter: side of the window cut from the crop and resized back to 64x64 (share of the crop side; 1 = whole)
    box_scale: Tuple[float, float]
    # box jitter: the window's centre moves up to this share of the crop side in x and y (outside the crop is grey)
    box_shift: float
    brightness: float  # pixel values x (1 + u), u uniform in +-this (share)
    contrast: float  # deviation from the crop's mean grey x (1 + u), u uniform in +-this (share)
    saturation: float  # deviation from each pixel's grey x (1 + u), u uniform in +-this (share)
    hue_deg: float  # hue rotated by up to +-this (degrees; small, so a colour keeps its name)
    blur_prob: float  # share of samples blurred
    blur_sigma: Tuple[float, float]  # Gaussian blur sigma of those (pixels of the 64x64 crop)
    noise_std: Tuple[float, float]  # per-pixel Gaussian sensor noise, std drawn per sample (share of the 0-255 range)
    cutout_prob: float  # share of samples with a grey rectangle over part of the crop
    cutout_size: Tuple[float, float]  # sides of that rectangle, each drawn apart (share of the crop side)


@dataclass(frozen=True)
class Slstm:
    """slstm: training of the S-LSTM (region encoder + captioner)."""
    epochs: int  # passes over the training regions (the last at the lower lr below)
    batch: int  # regions per step (each with all its descriptions)
    lr: float  # Adam learning rate (trained from scratch, not a pretrained DenseCap)
    lr_final_epochs: int  # the last N epochs run at lr x lr_final_factor (0 = constant lr)
    lr_final_factor: float  # lr multiplier of those last epochs
    weight_decay: float  # Adam L2
    variants_per_region: int  # paraphrases per region per epoch, besides the canonical description
    depth_dropout: float  # share of samples with depth features zeroed, so RGB-only input works
    augment: Augment  # crop augmentation of training steps only (training/augment.py), drawn per sample
    # crop pixels less than this nearer the camera than the table plane fitted to the crop's depth are greyed, in
    # training and in use (models/crop_mask.py; stored in the checkpoint; m, 0 = off)
    mask_height_m: float
    feat_dim: int  # region feature size
    hidden: int  # LSTM hidden size


@dataclass(frozen=True)
class Rlstm:
    """rlstm: training of the R-LSTM (referent-context pairs, MIL loss)."""
    epochs: int  # passes of items_per_epoch expressions each
    batch: int  # expressions per step (the paper's batch size)
    items_per_epoch: int  # expressions drawn per epoch
    # a relation n times rarer is drawn n^balance times as often: 0 = as in the data, 1 = every relation alike
    relation_balance: float
    optimizer: str  # adam | sgd (the paper's: lr 0.01, batch 16)
    lr: float  # Adam learning rate
    lr_final_epochs: int  # the last N epochs run at lr x lr_final_factor (0 = constant lr)
    lr_final_factor: float  # lr multiplier of those last epochs
    sgd_lr: float  # SGD learning rate (the paper's), with optimizer: sgd
    momentum: float  # SGD momentum (not stated in the paper), with optimizer: sgd
    margin: float  # negative-bag margin of the MIL loss (mean nats per word)
    neg_weight: float  # weight of the margin term against the generation term
    negatives: int  # negative referents per expression: the description pool's first
    # a pair's loss adds this x the S-LSTM's loss of the landmark phrase on its context ("the bowl" of "closest to the
    # bowl"); 0 = off
    landmark_prior: float
    landmark_markers: Tuple[str, ...]  # a landmark phrase is the "the ..." after one of these
    # a landmark phrase no region explains below this gets no prior (mean nats per word; 0 = no bound)
    landmark_max_loss: float
    landmark_none_penalty: float  # without a landmark phrase a region context costs this, the image 0 (nats)
    extra_set_prob: float  # chance of adding a random other object to R' in training
    cond_dim: int  # conditioning vector size
    hidden: int  # LSTM hidden size
    spatial_hidden: int  # size of the pair spatial features' own layer (0 = fed raw)
    cond_skip: bool  # the conditioning is also added to the word logits (caption_lstm.py)


@dataclass(frozen=True)
class TrainingSettings:
    """config/training.yaml: training of the grounding networks (./ingress train slstm|rlstm)."""
    seed: int  # seeds Python, numpy and torch: same data, same checkpoint
    threads: int  # torch CPU threads
    slstm: Slstm
    rlstm: Rlstm


SCHEMA = TrainingSettings
