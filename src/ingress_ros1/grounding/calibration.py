"""The pipeline's scores as a calibrated distribution over the candidates, the ask-or-act rule and the prediction set.

P(i) = P_self(i) outside R' and P_self(R') * P_rel(i | R') inside it when the relational stage ran; each stage a
softmax of its scores (-CEL / scale + w * METEOR, of a region or of a referent's best pair) over a temperature fitted
on val (temperature scaling). The relational temperature depends on how much the S-LSTM weighs in the pair score."""
from __future__ import annotations

import json
import logging
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Dict, List, Optional, Sequence

import numpy as np

from ..errors import InputError
from .decision import SURE_CHECK_NATS

log = logging.getLogger("ingress.calibration")
# which temperature: the self stage, the relational stage (w = 2), plain (w = 25)
GROUPS = ("self", "relational", "plain")


@dataclass
class Calibration:
    """Fitted temperatures, the conformal share of probability for the candidate set, and how they were fitted."""
    t_self: float = 1.0
    t_relational: float = 1.0
    t_plain: float = 1.0
    candidate_share: float = 0.95  # smallest prefix of candidates (most probable first) holding this share
    fitted: Dict = None  # what it was fitted on and its figures (ECE before and after, items, command)
    act: Dict = None  # the decision's logistic model (decision.py): {"weights": feature -> weight, "bias"}

    def temperature(self, group: str) -> float:
        return {"self": self.t_self, "relational": self.t_relational, "plain": self.t_plain}[group]

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=1)

    @staticmethod
    def load(path: Optional[Path]) -> "Calibration":
        """The fitted file; without one (before `./ingress calibrate` has run) temperatures of 1, logged."""
        if path is None or not Path(path).exists():
            log.warning("no calibration file at %s: temperatures 1 (run ./ingress calibrate)", path)
            return Calibration(fitted={})
        d = json.loads(Path(path).read_text())
        if d.get("act") and float(d["act"]["near_nats"]) > SURE_CHECK_NATS:
            raise InputError(f"{path}: near_nats {d['act']['near_nats']} is above {SURE_CHECK_NATS}, the largest "
                             "gap at which the pipeline asks its beliefs (grounding/decision.py): re-run calibrate")
        if not d.get("act"):
            log.warning("%s has no decision model: the robot asks by the referred object's probability alone "
                        "(re-run ./ingress calibrate)", path)
        return Calibration(float(d["t_self"]), float(d["t_relational"]), float(d["t_plain"]),
                           float(d["candidate_share"]), d.get("fitted") or {}, d.get("act") or None)


def softmax(s: np.ndarray, t: float) -> np.ndarray:
    z = np.asarray(s, float) / max(t, 1e-6)
    z = np.exp(z - z.max())
    return z / z.sum()


def distribution(n: int, allowed: Sequence[int], self_scores: np.ndarray, relevant: Sequence[int],
                 rel_scores: Optional[Dict[int, float]], group: str, cal: Calibration) -> np.ndarray:
    """P(referred = box) for every box (0 outside `allowed`). self_scores: per box; rel_scores: referent -> score of
    its best pair, for the members of R' (None when the relational stage did not run)."""
    p = np.zeros(n)
    a = np.asarray(allowed, int)
    p[a] = softmax(self_scores[a], cal.t_self)
    if rel_scores:
        r = np.array(sorted(rel_scores), int)
        mass = p[r].sum()
        p[r] = mass * softmax(np.array([rel_scores[i] for i in r]), cal.temperature(group))
    return p


def prediction_set(p: np.ndarray, share: float, first: int, at_least: int = 1) -> List[int]:
    """The smallest set of boxes, most probable first, whose probabilities sum to `share` (conformal style), with
    `first` (the pipeline's answer) in front and at least `at_least` members where there are that many."""
    order = [int(i) for i in np.argsort(-p, kind="stable") if p[i] > 0]
    if first in order:
        order.remove(first)
    order.insert(0, first)
    out, total = [], 0.0
    for i in order:
        out.append(i)
        total += p[i]
        if total >= share - 1e-9 and len(out) >= at_least:
            break
    return out


def ece(conf: Sequence[float], correct: Sequence[bool], bins: int = 10) -> float:
    """Expected calibration error: the mean |accuracy - confidence| over equal-width confidence bins, by count."""
    conf, correct = np.asarray(conf, float), np.asarray(correct, float)
    if not len(conf):
        return float("nan")
    edges = np.linspace(0, 1, bins + 1)
    k = np.clip(np.digitize(conf, edges[1:-1]), 0, bins - 1)
    return float(sum(abs(correct[k == b].mean() - conf[k == b].mean()) * (k == b).sum()
                     for b in range(bins) if (k == b).any()) / len(conf))
