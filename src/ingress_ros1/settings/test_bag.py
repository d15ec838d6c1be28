"""Settings of config/test_bag.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple


@dataclass(frozen=True)
class TestBagSettings:
    """config/test_bag.yaml: `./ingress make-test-bag`, the replay bag of camera frames and utterances."""
    scene_file: str  # the tabletop rendered into the frames
    frames: int  # camera frames (each: bgr8 colour, 16UC1 depth, camera_info)
    frame_period_s: float  # seconds between frames (all before the first utterance)
    frame_id: str  # header frame of the camera messages
    start_s: float  # bag time of the first message (any positive value)
    utterances: Tuple[Tuple[float, str], ...]  # [seconds after the last frame, words on /ingress/utterance]


SCHEMA = TestBagSettings
