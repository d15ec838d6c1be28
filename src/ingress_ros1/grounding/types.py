"""What goes into and comes out of grounding (dataclasses shared by the CLI, the ROS node and the evaluator)."""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Dict, List, Optional

import numpy as np

from ..geometry import Intrinsics


@dataclass
class GroundingRequest:
    rgb: np.ndarray                                 # HxWx3 uint8, RGB
    expression: str
    depth: Optional[np.ndarray] = None              # HxW float32 metres (0 / NaN = no reading)
    camera: Optional[Intrinsics] = None
    boxes: Optional[np.ndarray] = None              # (N, 4) x1 y1 x2 y2; None -> automatic proposals
    candidate_idxs: List[int] = field(default_factory=list)  # restrict the referred object to these (empty = all)
    excluded_idxs: List[int] = field(default_factory=list)   # never return these (rejected by the user)
    viewpoints: Dict[str, np.ndarray] = field(default_factory=dict)  # name -> 4x4 camera-optical -> viewpoint transform


@dataclass
class GroundingResult:
    referred_idx: int                               # -1 when nothing was found
    is_ambiguous: bool
    candidate_idxs: List[int]                       # best first
    question: str                                   # "" when unambiguous
    question_idx: int                               # which candidate the question is about (-1 if none)
    boxes: List[List[float]]                        # the boxes used (given or proposed)
    captions: List[str]                             # S-LSTM caption per box
    # S-LSTM CEL per box of the expression (of its referent phrase, "the red cup", when it has a landmark)
    cel: List[float]
    meteor: List[float]                             # METEOR(caption, that same phrase) per box
    relevant_idxs: List[int]                        # the relevant cluster R'
    viewpoint: str                                  # "camera", "user_view" or "robot_view"
    # what the networks read: command and perspective words out, unknown words mapped (words.py)
    expression_used: str
    point: Optional[List[float]] = None             # referred object's 3-D centroid in the camera frame (m)
    message: str = ""
    timings: Dict[str, float] = field(default_factory=dict)  # seconds per stage
    probabilities: List[float] = field(default_factory=list)  # calibrated P(referred = box) per box (calibration.py)
    scores: Dict = field(default_factory=dict)      # the raw stage scores the probabilities come from (for calibrating)
    # unknown word(s) -> the known word(s) read instead (WordNet)
    words_mapped: Dict[str, str] = field(default_factory=dict)
    words_unknown: List[str] = field(default_factory=list)  # unknown words WordNet maps to nothing, left out
    question_words: str = ""                        # the asked object's words in the question ("" for the fallback)

    @property
    def referred_box(self) -> Optional[List[float]]:
        return self.boxes[self.referred_idx] if self.referred_idx >= 0 else None

    def to_dict(self) -> Dict:
        d = asdict(self)
        d["referred_box"] = self.referred_box
        return d
