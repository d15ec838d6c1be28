"""Grounder: the INGRESS pipeline end to end. Loads both networks once; `ground()` answers one request.

Stages: proposals -> region features (one batched CNN pass) -> S-LSTM CEL + captions + METEOR -> relevancy
clustering (R') -> R-LSTM on all pairs (R in R', Rc in the contexts that could be the landmark + whole image)
-> unique or question."""
from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Optional

import numpy as np
import torch

from .. import config, paths
from ..errors import InputError
from ..models import checkpoint, device
from ..models import region_features as RF
from ..models.landmark_prior import landmark_phrases, model_priors
from ..models.pair_features import pair_features
from . import (asking, baseline, beliefs, calibration, decision, perspective, proposals, questions, referent_phrase,
               relational_stage, relevancy_clustering)
from .context import Pairs, Query
from .meteor import meteor, warm_up
from .referent_phrase import tokenize
from .types import GroundingRequest, GroundingResult
from .validation import check_indices, check_request
from .words import WordMapper, strip_commands

ROOT = paths.ROOT  # the package's files (source tree or install space); model paths in config are relative to it
METHODS = ("ingress", "s-ingress", "exhaustive", "baseline")


class Grounder:
    def __init__(self, cfg: Optional[Dict] = None, slstm_path: Optional[str] = None, rlstm_path: Optional[str] = None,
                 calibration_path: Optional[str] = None):
        self.cfg = cfg or config.load("grounding")
        self.calibration = calibration.Calibration.load(
            self._path(calibration_path or self.cfg["decision"]["calibration"]))
        torch.set_num_threads(int(self.cfg["threads"]))
        self.slstm, _ = checkpoint.load(self._path(slstm_path or self.cfg["slstm_model"]), "slstm")
        self.rlstm, _ = checkpoint.load(self._path(rlstm_path or self.cfg["rlstm_model"]), "rlstm")
        self.device = device.resolve(self.cfg["device"])  # auto: CUDA when torch sees a GPU
        self.slstm.to(self.device), self.rlstm.to(self.device)
        wcfg = config.load("words")
        self.commands = wcfg["commands"]
        self.words = WordMapper(set(self.slstm.vocab.stoi) | set(self.rlstm.vocab.stoi), wcfg["wordnet"],
                                self.cfg["referent_phrase"]["stop_words"])
        self._whole_memo: Optional[tuple] = None  # (image, its whole-image feature), see _whole
        warm_up()
        # one throw-away query so that the first real request pays for nothing (lazy torch set-up)
        self.ground(GroundingRequest(np.full((64, 64, 3), 128, np.uint8), "the red cup",
                                     boxes=np.array([[4, 4, 30, 30], [32, 32, 60, 60]], np.float32)))

    @staticmethod
    def _path(p: str) -> Path:
        q = Path(p)
        return q if q.is_absolute() or q.exists() else ROOT / q

    @torch.no_grad()
    def ground(self, req: GroundingRequest, method: str = "ingress") -> GroundingResult:
        if method not in METHODS:
            raise InputError(f"unknown method '{method}' (use {', '.join(METHODS)})")
        q = Query(req, method)
        with q.timed("proposals"):
            self._read(q)
        n = len(q.boxes)
        cands = check_indices("candidate", q.req.candidate_idxs, n)
        excl = set(check_indices("excluded", q.req.excluded_idxs, n))
        if n == 0:
            return q.empty("no objects found")
        q.present = list(cands or range(n))
        q.allowed = [i for i in q.present if i not in excl]
        if not q.allowed:
            return q.empty("every candidate object has been excluded")
        q.geo_boxes = perspective.apply(q.view, q.boxes, q.req.depth, q.req.camera, q.req.viewpoints,
                                        self.cfg["perspective"])
        with q.timed("self_stage"):
            self._self_stage(q)
        self._answer(q)
        if q.ambiguous:
            with q.timed("question"):
                self._question(q)
        return q.result(self._point(q))

    def reheard(self, q: Query, text: str, among: Optional[List[int]] = None) -> Query:
        """The query's regions grounded again as the pipeline grounds them, for `text` over `among` (default: the
        offered candidates q.ranked; the listener's ear for a description with a place: grounding/asking.py); the
        regions' features, boxes and captions are reused, and no question is asked."""
        h = Query(q.req, q.method)
        h.view, h.boxes, h.geo_boxes, h.geom, h.feats, h.captions = q.view, q.boxes, q.geo_boxes, q.geom, q.feats, \
            q.captions
        h.used, h.expr, h.memo, h.hearing = q.used, text, q.memo, True
        h.allowed = list(q.ranked if among is None else among)
        h.present = h.allowed if among is None else list(q.present)  # a count is heard as it was made: of the table
        self._expression_fit(h)
        self._answer(h)
        return h

    def _answer(self, q: Query) -> None:
        """From the regions' fit to the expression to the answer: METEOR, R', the relational stage, the decision."""
        with q.timed("meteor"):
            q.met = np.array([meteor(c, q.own) for c in q.captions])
        with q.timed("clustering"):
            self._cluster(q)
        with q.timed("relational_stage"):
            self._relational_stage(q)
        with q.timed("decision"):  # the calibrated distribution, and from it whether to ask and whom to offer
            self._decide(q)

    def _read(self, q: Query) -> None:
        """The checked request, its viewpoint, the words the networks read and the regions (given or proposed)."""
        req = q.req = check_request(q.req, self.cfg)
        q.view, expr = perspective.detect(strip_commands(req.expression, self.commands), self.cfg["perspective"])
        q.used = self.words.apply(expr)  # unknown words mapped through WordNet, or refused naming them (words.py)
        q.expr = q.used.text
        if req.depth is None and q.view != "camera":
            perspective.apply(q.view, np.zeros((0, 4)), None, None, {}, self.cfg["perspective"])  # raises the message
        boxes = req.boxes if req.boxes is not None else \
            proposals.propose(req.rgb, req.depth, req.camera, self.cfg["proposals"]).astype(np.float32)
        q.boxes = boxes[: int(self.cfg["max_proposals"])]

    def _self_stage(self, q: Query) -> None:
        """Region features (one batched CNN pass), the S-LSTM's CEL of the referent's own phrase and its captions."""
        req, (W, H) = q.req, q.size
        fx, fy = (req.camera.fx, req.camera.fy) if req.camera else (None, None)
        crops = RF.normalise_crops(RF.crops(req.rgb, q.boxes, depth=req.depth, mask_height_m=self.slstm.mask_height_m))
        q.geom = RF.geometry(q.geo_boxes, W, H, req.depth, fx, fy) if q.geo_boxes is q.boxes else np.c_[
            RF.geometry(q.geo_boxes, W, H)[:, :5], RF.geometry(q.boxes, W, H, req.depth, fx, fy)[:, 5:]]
        # (another viewpoint moves the boxes, but distance and metric size are read where the camera saw them)
        q.feats = self.slstm.features(torch.from_numpy(crops), torch.from_numpy(q.geom))
        self._expression_fit(q)
        q.captions = self.slstm.captions(q.feats, self.cfg["self_stage"]["beam"])

    def _expression_fit(self, q: Query) -> None:
        """The referent's own phrase of q.expr and the S-LSTM's CEL of it on every region."""
        q.own = self._own_phrase(q.expr)
        if q.hearing:  # only its ranking over the regions it hears over is read: the rest stay unscored (NaN)
            q.cel = np.full(len(q.boxes), np.nan, np.float32)
            q.cel[q.present] = self.slstm.cel(q.feats[q.present], q.own).numpy()
        else:
            q.cel = self.slstm.cel(q.feats, q.own).numpy()

    def _cluster(self, q: Query) -> None:
        """R': the relevant cluster (ingress), or every allowed region by CEL (s-ingress, exhaustive)."""
        a = np.array(q.allowed)
        if q.method in ("s-ingress", "exhaustive"):
            q.relevant = list(a[np.argsort(q.cel[a], kind="stable")])
            return
        q.relevant = self._relevant(q, q.allowed)
        # a count ("the third plate from the right") is of what is on the table, rejected objects too
        q.counted_among = q.relevant if q.present == q.allowed else self._relevant(q, q.present)

    def _relevant(self, q: Query, regions: List[int]) -> List[int]:
        """The relevant cluster of `regions` by the self stage's scores."""
        sc, a = self.cfg["self_stage"], np.array(regions)
        top = [regions[i] for i in relevancy_clustering.relevant(q.cel[a], q.met[a], sc["cel_scale"],
                                                                  sc["meteor_weight"], sc["min_cluster_gap"])]
        return relevancy_clustering.within(top, q.cel, float(sc["max_cel_gap"]))

    def _relational_stage(self, q: Query) -> None:
        if q.method == "baseline":
            q.ranked = baseline.single_stage(self, q)
        elif q.method == "s-ingress" or len(q.relevant) == 1:
            q.ranked = q.relevant
        else:
            relational_stage.relational(self, q)

    def _decide(self, q: Query) -> None:
        sc, dc = self.cfg["self_stage"], self.cfg["decision"]
        q.clusters_ambiguous = bool(q.ambiguous)  # the paper's rule, kept for comparison
        q.self_scores = relevancy_clustering.score(q.cel, q.met, sc["cel_scale"], sc["meteor_weight"])
        q.probs = calibration.distribution(len(q.boxes), q.allowed, q.self_scores, q.relevant, q.rel_scores, q.group,
                                           self.calibration)
        top = q.ranked[0]
        q.decision = decision.raw(q.cel, q.own, q.expr, top, q.allowed, q.group, q.clusters_ambiguous,
                                  dc["relation_words"], q.ordered, q.spatial)
        q.decision["switched"] = q.switched
        if decision.doubts_bare(q.decision, self.calibration.act):  # a bare phrase close to another: is it sure?
            q.decision["sure_single"] = beliefs.sure_single(tokenize(q.own), self.beliefs(q), top, q.allowed)
        if not q.hearing:  # what the referent's own words say, against what the robot is sure of about the answer,
            words, q.decision["words"] = tokenize(q.own), "unchecked"  # where that can change whether it asks
            if decision.words_can_decide(q.probs, top, q.decision, self.calibration.act, float(dc["ask_below"])):
                labels = bool(beliefs.described(words).label)  # a label is weighed only where the words name one
                q.decision["words"] = beliefs.words_agree(words, self.belief(q, top, labels))
        q.confidence = decision.confidence(q.probs, top, q.decision, self.calibration.act)
        if q.method in ("ingress", "exhaustive") and dc["rule"] == "calibrated":
            q.ambiguous = bool(q.confidence < float(dc["ask_below"]) and len(q.allowed) > 1)
            q.ranked = calibration.prediction_set(q.probs, self.calibration.candidate_share, q.ranked[0],
                                                  2 if q.ambiguous else 1)

    def _question(self, q: Query) -> None:
        """The question about the candidates: the listener's (questions.method listener) or the paper's rule."""
        qc = self.cfg["questions"]
        if qc["method"] == "listener":
            words, q.q_idx = asking.question_words(self, q)
            q.question = qc["template"].format(words) if words is not None else qc["fallback"]
            q.question_words = words or ""
            return
        qb, ranked = self.cfg["questions"]["beam"], q.ranked
        caps = [q.captions[i] for i in ranked] if qb == self.cfg["self_stage"]["beam"] else \
            self.slstm.captions(q.feats[ranked], qb)  # the self stage's captions, where decoded alike
        relational = lambda r: questions.relational_caption(self, q, r)  # noqa: E731
        q.question_words, q.q_idx, _ = questions.ask_words(ranked, caps, relational, qc)
        q.question = qc["template"].format(q.question_words)

    def beliefs(self, q: Query) -> List[beliefs.Belief]:
        """What the robot is sure of about each region (beliefs.py), once per request: the decision and questions."""
        qc = self.cfg["questions"]
        return q.once("beliefs", lambda: beliefs.believe(self.slstm, q.feats, q.captions, float(qc["sure_share"]),
                                                         float(qc["maybe_share"])))

    def belief(self, q: Query, r: int, labels: bool = True) -> beliefs.Belief:
        """What the robot is sure of about region r (beliefs_of)."""
        return self.beliefs_of(q, [r], labels)[0]

    def beliefs_of(self, q: Query, regions: List[int], labels: bool = True) -> List[beliefs.Belief]:
        """What the robot is sure of about each of `regions`: from the beliefs of every region where they were
        computed, else from one pass over those of them not yet believed (their captions' variants only; without
        `labels`, a printed label is left unread), each kept for the rest of the request."""
        if "beliefs" in q.memo:
            return [q.memo["beliefs"][r] for r in regions]
        kept, qc = q.memo.setdefault(f"beliefs labels={labels}", {}), self.cfg["questions"]
        new = [r for r in dict.fromkeys(regions) if r not in kept]
        if new:
            kept.update(zip(new, beliefs.believe(self.slstm, q.feats[new], [q.captions[r] for r in new],
                                                 float(qc["sure_share"]), float(qc["maybe_share"]), labels)))
        return [kept[r] for r in regions]

    def points(self, q: Query) -> Optional[np.ndarray]:
        """(N, 3) the regions' depth centroids in the viewpoint's optical frame (None without depth), once per request:
        the spatial check and the question both read them."""
        inner = self.cfg["perspective"]["centroid_inner"]
        return q.once("points", lambda: perspective.view_centroids(q.req, q.view, q.boxes, inner))

    def _point(self, q: Query) -> Optional[List[float]]:
        """The referred object's 3-D centroid in the camera frame (m), where depth is known."""
        if q.req.depth is None:
            return None
        r = q.ranked[0]
        c = perspective.centroids(q.req.depth, q.req.camera, q.boxes[r:r + 1],
                                  self.cfg["perspective"]["centroid_inner"])[0]
        return c.tolist() if np.isfinite(c).all() else None

    def _own_phrase(self, expr: str) -> str:
        """What the S-LSTM scores in both stages: for an expression with a landmark phrase or a leading relation word
        the referent's own words ("the red cup" of "the red cup left of the bowl", "the jar" of "the second jar from
        the right"; config referent_phrase), else the whole expression."""
        rp = self.cfg["referent_phrase"]
        if rp["use"] != "landmark" or not (landmark_phrases(expr, self.rlstm.landmark_markers) or
                                           referent_phrase.leads_with_relation(expr, rp["stop_words"])):
            return expr
        return referent_phrase.head(expr, rp["stop_words"], int(rp["min_words"]))

    def _whole(self, rgb: np.ndarray, W: int, H: int) -> torch.Tensor:
        """The whole image's region feature (the R-LSTM's context "image"); the relational stage and every question
        candidate need it, so it is kept for the image it was computed from (by identity, so concurrent requests
        never share it)."""
        memo = self._whole_memo
        if memo is not None and memo[0] is rgb:
            return memo[1]
        g = RF.geometry(np.array([[0, 0, W, H]]), W, H)
        whole = self.slstm.features(torch.from_numpy(RF.normalise_crops(RF.whole_image(rgb))), torch.from_numpy(g))[0]
        self._whole_memo = (rgb, whole)
        return whole

    def _pairs(self, q: Query, refs_set: List[int], ctx_set: List[int], rel: List[int]) -> Pairs:
        """Every (referent in refs_set, context in ctx_set or the whole image) pair but a region with itself, and the
        R-LSTM's conditioning of each (one batched pass); `rel` is the set the spatial features rank within."""
        refs, ctxs = [], []
        for r in refs_set:
            for c in ctx_set + [-1]:
                if c != r:
                    refs.append(r)
                    ctxs.append(c)
        W, H = q.size
        sp = torch.from_numpy(pair_features(q.geo_boxes, q.geom, refs, ctxs, rel, W, H))
        fc = q.feats[np.maximum(ctxs, 0)].clone()
        fc[torch.from_numpy(np.array(ctxs) < 0)] = self._whole(q.req.rgb, W, H)
        return Pairs(refs, ctxs, self.rlstm.condition(q.feats[refs], fc, sp), fc)

    def _context_priors(self, feats: torch.Tensor, whole: torch.Tensor, exprs: List[str],
                        fits: Optional[Dict[str, torch.Tensor]] = None) -> List[Optional[torch.Tensor]]:
        """The landmark prior of every region as a context, then of the whole image ((N + 1,), None when the R-LSTM
        was trained without one), for each expression: all in one S-LSTM pass."""
        if self.rlstm.landmark_prior <= 0:
            return [None] * len(exprs)
        image = torch.zeros(len(feats) + 1, dtype=torch.bool)
        image[-1] = True
        return model_priors(self.rlstm, self.slstm, torch.cat([feats, whole[None]]), exprs, image, fits)
