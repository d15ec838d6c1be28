"""Query: one grounding request as it passes through the stages (its regions, features, scores and timings), so that
each stage of Grounder.ground reads and fills one object instead of taking and returning long argument lists."""
from __future__ import annotations

import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterator, List, NamedTuple, Optional

import numpy as np
import torch

from .types import GroundingRequest, GroundingResult
from .words import WordsUsed


class Pairs(NamedTuple):
    """(referent, context) pairs of the relational stage; a context of -1 is the whole image."""
    refs: List[int]
    ctxs: List[int]
    cond: torch.Tensor      # (P, C) the R-LSTM's conditioning per pair
    fc: torch.Tensor        # (P, F) the context's feature per pair


@dataclass
class Query:
    req: GroundingRequest                   # the checked request
    method: str                             # ingress | s-ingress | exhaustive | baseline
    t0: float = field(default_factory=time.perf_counter)  # when the request arrived (the total's start)
    timings: Dict[str, float] = field(default_factory=dict)  # seconds per stage (GroundingResult.timings)
    view: str = "camera"                    # viewpoint named by the expression (perspective.py)
    expr: str = ""                          # what the networks read (commands and viewpoint words out, words mapped)
    used: Optional[WordsUsed] = None        # how the words were mapped (words.py)
    boxes: np.ndarray = field(default_factory=lambda: np.zeros((0, 4), np.float32))  # regions, given or proposed
    geo_boxes: Optional[np.ndarray] = None  # the boxes as the viewpoint sees them (perspective.apply)
    present: List[int] = field(default_factory=list)  # the candidate regions, excluded ones too
    allowed: List[int] = field(default_factory=list)  # regions that may be the answer (candidates, not excluded)
    geom: Optional[np.ndarray] = None       # (N, GEOM_DIM) region geometry
    feats: Optional[torch.Tensor] = None    # (N, F) region features (one batched CNN pass)
    whole: Optional[torch.Tensor] = None    # the whole image's feature (the context "image"), computed when needed
    own: str = ""                           # the referent's own phrase the S-LSTM scores (Grounder._own_phrase)
    cel: Optional[np.ndarray] = None        # (N,) S-LSTM CEL of `own` per region
    captions: List[str] = field(default_factory=list)  # S-LSTM caption per region
    met: Optional[np.ndarray] = None        # (N,) METEOR(caption, own) per region
    relevant: List[int] = field(default_factory=list)  # the relevant cluster R'
    counted_among: List[int] = field(default_factory=list)  # R' of `present`: what a counted position counts
    ranked: List[int] = field(default_factory=list)    # the answer's candidates, best first
    ambiguous: bool = False                 # whether to ask
    clusters_ambiguous: bool = False        # the paper's rule's verdict (top cluster holds several referents)
    rel_scores: Optional[Dict[int, float]] = None  # referent -> score of its best pair (relational stage)
    group: str = "self"                     # which temperature calibrates the answer (calibration.GROUPS)
    self_scores: Optional[np.ndarray] = None  # (N,) self-stage score per region
    probs: Optional[np.ndarray] = None      # (N,) calibrated P(referred = box)
    ordered: str = ""                       # a pick by ordering R' (size_order, ordinal): "agreed" with the
                                            # networks' first choice, "overrode" it, or "" (none)
    spatial: str = ""                       # the geometry's pick (spatial_check.py): "agreed" with the answer,
                                            # "disagreed", or "" (no relation named, or no clear pick)
    switched: bool = False                  # the networks' first choice was set aside: the words are surely not
                                            # true of it (relational_stage.words_switch)
    decision: Dict = field(default_factory=dict)  # the decision's inputs fixed before calibrating (decision.raw)
    confidence: float = 0.0                 # P(acting is right and the expression singles the object out)
    question: str = ""
    question_words: str = ""                # the asked object's words in the question ("" for the fallback)
    q_idx: int = -1                         # the candidate the question is about
    memo: Dict = field(default_factory=dict)  # what is computed once per request and shared with its hearings
    hearing: bool = False                   # a question's hearing (Grounder.reheard): only its ranking is read

    def once(self, key: str, make: Callable[[], Any]) -> Any:
        """make() the first time `key` is asked for in this request (and its hearings, which share the memo)."""
        if key not in self.memo:
            self.memo[key] = make()
        return self.memo[key]

    @property
    def size(self) -> tuple:
        """(W, H) of the image."""
        return self.req.rgb.shape[1], self.req.rgb.shape[0]

    @contextmanager
    def timed(self, stage: str) -> Iterator[None]:
        """Time the block into timings[stage] (the keys `ingress bench` and docs/BENCHMARKS.md report)."""
        t = time.perf_counter()
        try:
            yield
        finally:
            self.timings[stage] = time.perf_counter() - t

    def empty(self, message: str) -> GroundingResult:
        """The answer when no region can be the referent."""
        n = len(self.boxes)
        return GroundingResult(-1, False, [], "", -1, self.boxes.tolist(), [""] * n, [], [], [], self.view, self.expr,
                               message=message, timings=self.timings, words_mapped=self.used.mapped,
                               words_unknown=self.used.unknown)

    def result(self, point: Optional[List[float]]) -> GroundingResult:
        """The answer from the filled-in stages; the total time ends here."""
        self.timings["total"] = time.perf_counter() - self.t0
        scores = {"self": self.self_scores.tolist(), "allowed": [int(i) for i in self.allowed], "group": self.group,
                  "clusters_ambiguous": self.clusters_ambiguous, "decision": self.decision,
                  "confidence": float(self.confidence),
                  "relational": {int(k): float(v) for k, v in (self.rel_scores or {}).items()}}
        return GroundingResult(int(self.ranked[0]), bool(self.ambiguous), [int(i) for i in self.ranked],
                               self.question, int(self.q_idx), self.boxes.tolist(), self.captions, self.cel.tolist(),
                               self.met.tolist(), [int(i) for i in self.relevant], self.view, self.expr, point,
                               "ambiguous: asking a question" if self.ambiguous else "grounded", self.timings,
                               self.probs.tolist(), scores, words_mapped=self.used.mapped,
                               words_unknown=self.used.unknown, question_words=self.question_words)
