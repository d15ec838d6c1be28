"""Whether to act without asking: the confidence that acting on the referred object is right AND that the expression
singles it out, from more than its calibrated probability.

- Does the expression single the object out? "the cup" among three cups can get a confident single pick from the
  networks, yet a person would ask. An expression that neither places nor compares the object (none of
  `decision.relation_words`: "left", "nearest", "bigger", ...) is a bare noun phrase; when the S-LSTM's total loss of
  its words on another allowed object is within `near_nats` of the referred object's, those words fit that object
  as well and the expression does not single one out, unless the robot is sure that what the words name fits the
  referred object and may fit no other (beliefs.sure_single). `near_nats` is fitted on val (val's ambiguous items
  against its unambiguous ones).
- Is the referred object right? A logistic model on val of P(right) from the calibrated probability, the margin to
  the runner-up, the kind of expression, the number of objects, whether a pick by ordering R' (a size word, a
  counted position) agreed with the networks' own first choice or overrode it, and whether the geometry's own pick
  for a spatial relation ("the leftmost mug", "the cup left of the bowl": spatial_check.py) agreed with the answer.

The confidence is P(right) when the expression singles the object out, else 0; the robot asks when it is below
`decision.ask_below`, chosen on val for the stated risk. Both are fitted by `ingress calibrate`
(evaluation/calibration_fit.py) and stored in models/calibration.json ("act")."""
from __future__ import annotations

from typing import Dict, Optional, Sequence

import numpy as np

# the correctness model's features, in the order of the fitted weights (calibration.json "act")
FEATURES = ("logit_top", "log_margin", "relational", "plain", "clusters", "log_allowed", "ordered_agreed",
            "ordered_overrode", "spatial_agreed", "spatial_disagreed", "words_sure", "words_contradicted",
            "words_switched")
MAX_GAPS = 8  # the closest other objects whose loss gaps are kept
SURE_CHECK_NATS = 6.0  # the largest near_nats calibrate tries (nats): a bare phrase this close asks the beliefs


def raw(cel: np.ndarray, own: str, expr: str, top: int, allowed: Sequence[int], group: str, clusters: bool,
        relation_words: Sequence[str], ordered: str = "", spatial: str = "") -> Dict:
    """What the decision needs besides the probabilities, fixed before calibrating: the S-LSTM's total loss of the
    referent's own words `own` on the closest other allowed objects minus the referred object's (nats, ascending;
    `cel` is per word), whether `expr` places or compares the object (a landmark phrase split off its own words, or
    one of `relation_words`), the group, the paper's verdict, the count, and how a pick by ordering R' (`ordered`:
    "agreed", "overrode" or "") stood to the networks' first choice, and the geometry's (`spatial`: "agreed",
    "disagreed" or "", spatial_check.py) to the answer."""
    others = [i for i in allowed if i != top]
    words = len(own.split()) + 1  # the words and the end of the expression
    gaps = np.sort((np.asarray(cel, float)[others] - float(cel[top])) * words) if others else np.zeros(0)
    relational = own != expr or bool(set(expr.lower().split()) & set(relation_words))
    return {"gaps": [round(float(v), 4) for v in gaps[:MAX_GAPS]], "relation": relational, "group": group,
            "clusters": bool(clusters), "allowed": len(allowed), "ordered": ordered,
            "spatial": spatial}


def doubts_bare(r: Dict, act: Optional[Dict] = None) -> bool:
    """Whether the expression is a bare noun phrase whose words fit another object within the fitted model's
    near_nats (raw(); beyond it the gap rule already lets the robot act), or without a model within every margin
    calibrate may try: then the pipeline asks its beliefs whether the words may fit another object at all
    (r["sure_single"])."""
    within = float(act["near_nats"]) if act else SURE_CHECK_NATS
    return not r["relation"] and bool(r["gaps"]) and r["gaps"][0] <= within


def singles_out(r: Dict, near_nats: float) -> bool:
    """False when the expression is a bare noun phrase that fits another object within `near_nats` (raw()) and the
    robot is not sure that its words fit the referred object and no other (beliefs.sure_single)."""
    return r["relation"] or r.get("sure_single", False) or not (r["gaps"] and r["gaps"][0] <= near_nats)


def features(p: np.ndarray, top: int, r: Dict) -> np.ndarray:
    """The correctness model's features (FEATURES): `p` the calibrated distribution, `r` from raw()."""
    p = np.asarray(p, float)
    pt = float(np.clip(p[top], 1e-6, 1 - 1e-6))
    rest = np.delete(p, top)
    second = float(np.clip(rest.max() if len(rest) else 0.0, 1e-6, 1.0))
    # (items collected before these have none)
    ordered, spatial, words = r.get("ordered", ""), r.get("spatial", ""), r.get("words", "")
    return np.array([np.log(pt / (1 - pt)), np.log(pt / second), float(r["group"] == "relational"),
                     float(r["group"] == "plain"), float(r["clusters"]), np.log(max(r["allowed"], 1)),
                     float(ordered == "agreed"), float(ordered == "overrode"), float(spatial == "agreed"),
                     float(spatial == "disagreed"), float(words == "sure"), float(words == "contradicted"),
                     float(r.get("switched", False))])


def p_right(x: np.ndarray, act: Dict) -> float:
    w = np.array([act["weights"].get(f, 0.0) for f in FEATURES], float)  # a feature newer than the fit: 0
    return float(1.0 / (1.0 + np.exp(-float(x @ w + act["bias"]))))


def words_can_decide(p: np.ndarray, top: int, r: Dict, act: Optional[Dict], ask_below: float) -> bool:
    """Whether the words check (r["words"]: "sure", "contradicted", or "" for neither) can change whether the robot
    asks under the fitted model `act` and threshold `ask_below`; always without a model (calibrate collects it)."""
    if not act:
        return True
    return len({confidence(p, top, {**r, "words": w}, act) < ask_below for w in ("", "sure", "contradicted")}) > 1


def confidence(p: np.ndarray, top: int, r: Dict, act: Optional[Dict]) -> float:
    """P(acting is right and the expression singles the object out) by the fitted model `act` ({"weights": per
    feature, "bias", "near_nats"}); without one (a calibration file from before the model) the referred object's
    probability."""
    if not act:
        return float(p[top])
    return p_right(features(p, top, r), act) if singles_out(r, float(act["near_nats"])) else 0.0
