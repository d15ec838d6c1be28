"""`ingress calibrate`: fits the temperatures of the grounding distribution on val (temperature scaling), the
conformal share of the candidate set, and the ask threshold for a stated risk; reports the calibration error."""
from __future__ import annotations

import math
from typing import Dict, List, Optional

import numpy as np
from scipy.optimize import minimize
from tqdm import tqdm

from ..errors import InputError
from ..grounding import decision
from ..grounding.calibration import Calibration, distribution, ece, prediction_set
from ..grounding.types import GroundingRequest
from .samples import ImageStore, read_dataset


def collect(grounder, dataset: str, split: Optional[str] = "val", limit: Optional[int] = None,
            progress: bool = True) -> List[Dict]:
    """Per item (given boxes): the raw stage scores, the pipeline's answer, the target and every box it fits."""
    root, records = read_dataset(dataset)
    if split:
        records = [r for r in records if r.split == split]
    if not records:
        raise InputError(f"no records of split '{split}' in {dataset}")
    records = records[:limit] if limit else records
    store = ImageStore(root)
    out = []
    dc = grounder.cfg["decision"]
    ask, dc["ask_below"] = dc["ask_below"], 0.0  # the scores do not depend on it; no question needs generating
    # without a decision model the pipeline asks its beliefs about every bare phrase calibrate's margins may cover
    act, grounder.calibration.act = grounder.calibration.act, None
    try:
        for rec in tqdm(records, desc="grounding for calibration", disable=not progress, unit="expr"):
            rgb, depth, cam = store.get(rec)
            res = grounder.ground(GroundingRequest(rgb, rec.expression, depth, cam, np.asarray(rec.boxes, np.float32)))
            out.append({"id": rec.id, "kind": rec.kind, "target": rec.target, "fits": rec.fits, "n": len(rec.boxes),
                        "referred": res.referred_idx, "relevant": res.relevant_idxs, "scores": res.scores})
    finally:
        dc["ask_below"], grounder.calibration.act = ask, act
    return out


def probs(item: Dict, cal: Calibration) -> np.ndarray:
    s = item["scores"]
    rel = {int(k): v for k, v in s["relational"].items()} or None
    return distribution(item["n"], s["allowed"], np.asarray(s["self"]), item["relevant"], rel, s["group"], cal)


def _nll(items: List[Dict], cal: Calibration) -> float:
    return float(np.mean([-math.log(max(probs(it, cal)[it["target"]], 1e-12)) for it in items]))


def fit(items: List[Dict], max_wrong_share: float, coverage: float, command: str = "") -> Calibration:
    """Temperatures by least NLL of the target on the unambiguous items, then the conformal share and the threshold."""
    plain = [it for it in items if it["kind"] != "ambiguous"]
    if len(plain) < 20:
        raise InputError(f"only {len(plain)} unambiguous items to calibrate on (need 20 or more)")

    def loss(logt):
        t = np.exp(np.clip(logt, -5, 5))
        return _nll(plain, Calibration(t[0], t[1], t[2]))
    best = minimize(loss, np.zeros(3), method="Nelder-Mead", options={"xatol": 1e-3, "fatol": 1e-5, "maxiter": 300})
    t = np.exp(np.clip(best.x, -5, 5))
    cal = Calibration(float(t[0]), float(t[1]), float(t[2]))
    cal.candidate_share = conformal_share(plain, cal, coverage)
    cal.act = fit_act(items, cal)
    before = figures(items, Calibration(), 0.5)
    tau = threshold(items, cal, max_wrong_share)
    after = figures(items, cal, tau)
    cal.fitted = {"items": len(items), "unambiguous": len(plain), "ambiguous": len(items) - len(plain),
                  "nll_before": _nll(plain, Calibration()), "nll_after": float(best.fun),
                  "ece_before": before["ece"], "ece_after": after["ece"], "ask_below": tau,
                  "max_wrong_share": max_wrong_share, "coverage": coverage, "at_threshold": after, "command": command}
    return cal


def conformal_share(items: List[Dict], cal: Calibration, coverage: float) -> float:
    """Split-conformal share: the (n+1)-corrected `coverage` quantile of the probability mass ranked before the target
    in each item's ordering (the set, filled until it holds the share, takes the target while that mass is below it),
    so that the candidate set holds the target on that share of val items."""
    mass = []
    for it in items:
        p = probs(it, cal)
        order = prediction_set(p, 1.0 + 1e-6, it["referred"])
        k = order.index(it["target"]) if it["target"] in order else len(order) - 1
        mass.append(float(sum(p[i] for i in order[:k])))
    q = min(1.0, math.ceil((len(mass) + 1) * coverage) / len(mass))
    return float(min(1.0, np.quantile(mass, q, method="higher") + 1e-6))


def act_features(item: Dict, cal: Calibration) -> np.ndarray:
    """The correctness model's features (decision.FEATURES) of one item under the calibration's temperatures."""
    return decision.features(probs(item, cal), item["referred"], item["scores"]["decision"])


NEAR_GRID = tuple(np.round(np.arange(0.0, decision.SURE_CHECK_NATS + 0.01, 0.25), 2))  # candidate near_nats (nats)


def fit_near(items: List[Dict]) -> float:
    """decision's near_nats: of NEAR_GRID, the margin that best tells val's ambiguous items from its unambiguous ones
    (the largest share of ambiguous ones found not singling out, less the share of unambiguous ones; the smaller
    margin on a tie); 0 when val has no ambiguous item."""
    amb = [it["scores"]["decision"] for it in items if it["kind"] == "ambiguous"]
    plain = [it["scores"]["decision"] for it in items if it["kind"] != "ambiguous"]
    if not amb:
        return 0.0

    def j(d):
        return np.mean([not decision.singles_out(r, d) for r in amb]) - \
            np.mean([not decision.singles_out(r, d) for r in plain])
    return float(max(NEAR_GRID, key=lambda d: (round(j(d), 9), -d)))


def fit_act(items: List[Dict], cal: Calibration, l2: float = 1.0) -> Dict:
    """The decision (grounding/decision.py): near_nats (fit_near), and the logistic model of P(the referred object is
    the target) on the unambiguous items from act_features, by least L2-penalised log loss on standardised features
    (penalty `l2` per unit weight), stored in the features' own units."""
    plain = [it for it in items if it["kind"] != "ambiguous"]
    X = np.array([act_features(it, cal) for it in plain])
    y = np.array([it["referred"] == it["target"] for it in plain], float)
    mu, sd = X.mean(0), X.std(0)
    sd[sd < 1e-9] = 1.0
    Z = np.hstack([(X - mu) / sd, np.ones((len(X), 1))])

    def loss(w):
        z = Z @ w
        g = Z.T @ (1 / (1 + np.exp(-z)) - y)
        return (np.logaddexp(0, z) - y * z).sum() + 0.5 * l2 * (w[:-1] ** 2).sum(), g + l2 * np.r_[w[:-1], 0.0]
    w = minimize(loss, np.zeros(Z.shape[1]), jac=True, method="L-BFGS-B").x
    weights = w[:-1] / sd
    return {"weights": {f: float(v) for f, v in zip(decision.FEATURES, weights)},
            "bias": float(w[-1] - (mu * weights).sum()), "near_nats": fit_near(items), "l2": l2}


def decisions(items: List[Dict], cal: Calibration) -> List[Dict]:
    """Per item: the referred object's probability, the decision's confidence, whether the referred object is right,
    whether the expression is ambiguous."""
    out = []
    for it in items:
        p = float(probs(it, cal)[it["referred"]])
        conf = decision.confidence(probs(it, cal), it["referred"], it["scores"]["decision"], cal.act) \
            if "decision" in it["scores"] else p
        out.append({"p": p, "conf": conf, "right": it["referred"] == it["target"],
                    "ambiguous": it["kind"] == "ambiguous"})
    return out


def figures(items: List[Dict], cal: Calibration, tau: float) -> Dict:
    d = decisions(items, cal)
    u = [x for x in d if not x["ambiguous"]]
    a = [x for x in d if x["ambiguous"]]
    share = lambda xs, f: float(np.mean([f(x) for x in xs])) if xs else float("nan")
    return {"ece": ece([x["p"] for x in u], [x["right"] for x in u]),
            "ece_confidence": ece([x["conf"] for x in u], [x["right"] for x in u]),
            "asked": share(u, lambda x: x["conf"] < tau),
            "right_without_asking": share(u, lambda x: x["conf"] >= tau and x["right"]),
            "wrong_without_asking": share(u, lambda x: x["conf"] >= tau and not x["right"]),
            "ambiguous_asked": share(a, lambda x: x["conf"] < tau)}


def threshold(items: List[Dict], cal: Calibration, max_wrong_share: float) -> float:
    """The lowest threshold (fewest questions) at which acting without asking is wrong on at most `max_wrong_share`
    of the unambiguous items."""
    d = [x for x in decisions(items, cal) if not x["ambiguous"]]
    conf = np.array([x["conf"] for x in d])
    wrong = ~np.array([x["right"] for x in d])
    for tau in sorted({round(float(c), 4) for c in conf} | {1.0}):
        if ((conf >= tau) & wrong).mean() <= max_wrong_share:
            return float(tau)
    return 1.0


def sweep(items: List[Dict], cal: Calibration, steps: int = 101) -> List[Dict]:
    """The risk-coverage curve: figures at thresholds 0..1."""
    return [{"threshold": float(t), **figures(items, cal, float(t))} for t in np.linspace(0, 1, steps)]
