"""Grounder: the INGRESS pipeline end to end. Loads both networks once; `ground()` answers one request.

Stages: proposals -> region features (one batched CNN pass) -> S-LSTM CEL + captions + METEOR -> relevancy
clustering (R') -> R-LSTM on all pairs (R in R', Rc in the contexts that could be the landmark + whole image)
-> unique or question."""
from __future__ import annotations

import time
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np
import torch

from .. import config, paths
from ..errors import InputError
from ..models import checkpoint, device
from ..models import region_features as RF
from ..models.landmark_prior import landmark_phrases, model_prior, pair_cel
from ..models.pair_features import pair_features
from . import calibration, listener, perspective, proposals, questions, referent_phrase, relevancy_clustering
from .meteor import meteor, warm_up
from .types import GroundingRequest, GroundingResult
from .validation import check_indices, check_request
from .words import WordMapper, strip_commands

ROOT = paths.ROOT  # the package's files (source tree or install space); model paths in config are relative to it
METHODS = ("ingress", "s-ingress", "exhaustive", "baseline")


class Grounder:
    def __init__(self, cfg: Optional[Dict] = None, slstm_path: Optional[str] = None, rlstm_path: Optional[str] = None,
                 calibration_path: Optional[str] = None):
        self.cfg = cfg or config.load("grounding")
        self.calibration = calibration.Calibration.load(self._path(calibration_path or self.cfg["decision"]["calibration"]))
        torch.set_num_threads(int(self.cfg["threads"]))
        self.slstm, _ = checkpoint.load(self._path(slstm_path or self.cfg["slstm_model"]), "slstm")
        self.rlstm, _ = checkpoint.load(self._path(rlstm_path or self.cfg["rlstm_model"]), "rlstm")
        self.device = device.resolve(self.cfg.get("device", "auto"))  # auto: CUDA when torch sees a GPU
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
        t = {}
        t0 = time.perf_counter()
        req = check_request(req, self.cfg)
        H, W = req.rgb.shape[:2]
        view, expr = perspective.detect(strip_commands(req.expression, self.commands), self.cfg["perspective"])
        used = self.words.apply(expr)  # unknown words mapped through WordNet, or refused naming them (words.py)
        expr = used.text
        if req.depth is None and view != "camera":
            perspective.apply(view, np.zeros((0, 4)), None, None, {}, self.cfg["perspective"])  # raises the message
        boxes = req.boxes if req.boxes is not None else \
            proposals.propose(req.rgb, req.depth, req.camera, self.cfg["proposals"]).astype(np.float32)
        if len(boxes) > int(self.cfg["max_proposals"]):
            boxes = boxes[: int(self.cfg["max_proposals"])]
        t["proposals"] = time.perf_counter() - t0
        n = len(boxes)
        cands = check_indices("candidate", req.candidate_idxs, n)
        excl = set(check_indices("excluded", req.excluded_idxs, n))
        empty = lambda msg: GroundingResult(-1, False, [], "", -1, boxes.tolist(), [""] * n, [], [], [], view, expr,
                                            message=msg, timings=t, words_mapped=used.mapped,
                                            words_unknown=used.unknown)
        if n == 0:
            return empty("no objects found")
        allowed = [i for i in (cands or range(n)) if i not in excl]
        if not allowed:
            return empty("every candidate object has been excluded")
        geo_boxes = perspective.apply(view, boxes, req.depth, req.camera, req.viewpoints, self.cfg["perspective"])

        t1 = time.perf_counter()
        fx, fy = (req.camera.fx, req.camera.fy) if req.camera else (None, None)
        crops = RF.normalise_crops(RF.crops(req.rgb, boxes))
        geom = RF.geometry(geo_boxes, W, H, req.depth, fx, fy)
        feats = self.slstm.features(torch.from_numpy(crops), torch.from_numpy(geom))
        own = self._own_phrase(expr)
        cel = self.slstm.cel(feats, own).numpy()
        captions = self.slstm.captions(feats, self.cfg["self_stage"]["beam"])
        t["self_stage"] = time.perf_counter() - t1
        t2 = time.perf_counter()
        met = np.array([meteor(c, own) for c in captions])
        t["meteor"] = time.perf_counter() - t2

        t3 = time.perf_counter()
        sc = self.cfg["self_stage"]
        a = np.array(allowed)
        if method == "s-ingress":
            order = list(a[np.argsort(cel[a], kind="stable")])
            relevant = order
        elif method == "exhaustive":
            relevant = list(a[np.argsort(cel[a], kind="stable")])
        else:
            relevant = [allowed[i] for i in relevancy_clustering.relevant(
                cel[a], met[a], sc["cel_scale"], sc["meteor_weight"], sc["min_cluster_gap"])]
        t["clustering"] = time.perf_counter() - t3

        t4 = time.perf_counter()
        rel_scores, group = None, "self"
        if method == "baseline":
            ranked, ambiguous = self._single_stage(req, boxes, geo_boxes, geom, feats, expr, allowed, W, H), False
        elif method == "s-ingress" or len(relevant) == 1:
            ranked, ambiguous = relevant, False
        else:
            ranked, ambiguous, rel_scores, group = self._relational(req, boxes, geo_boxes, geom, feats, expr, relevant,
                                                                    W, H, cel)
        t["relational_stage"] = time.perf_counter() - t4

        t6 = time.perf_counter()  # the calibrated distribution, and from it whether to ask and whom to offer
        dc = self.cfg["decision"]
        clusters_ambiguous = bool(ambiguous)  # the paper's rule, kept for comparison
        self_scores = relevancy_clustering.score(cel, met, sc["cel_scale"], sc["meteor_weight"])
        probs = calibration.distribution(n, allowed, self_scores, relevant, rel_scores, group, self.calibration)
        if method in ("ingress", "exhaustive") and dc["rule"] == "calibrated":
            ambiguous = bool(probs[ranked[0]] < float(dc["ask_below"]) and len(allowed) > 1)
            ranked = calibration.prediction_set(probs, self.calibration.candidate_share, ranked[0], 2 if ambiguous else 1)
        t["decision"] = time.perf_counter() - t6

        question, q_idx = "", -1
        if ambiguous and self.cfg["questions"]["method"] == "listener":
            t5 = time.perf_counter()
            question, q_idx = self._listened_question(ranked, feats, boxes, geo_boxes, geom, req.rgb, W, H,
                                                      captions[ranked[0]] if sc["beam"] <= 1 else None)
            t["question"] = time.perf_counter() - t5
        elif ambiguous:
            t5 = time.perf_counter()
            qb = self.cfg["questions"]["beam"]
            caps = [captions[i] for i in ranked] if qb == self.cfg["self_stage"]["beam"] else \
                self.slstm.captions(feats[ranked], qb)  # the self stage's captions, where decoded alike
            question, q_idx, _ = questions.ask(
                ranked, caps, lambda r: self._relational_caption(r, ranked, boxes, geo_boxes, geom, feats, req.rgb, W, H),
                self.cfg["questions"])
            t["question"] = time.perf_counter() - t5
        referred = ranked[0]
        point = None
        if req.depth is not None:
            c = perspective.centroids(req.depth, req.camera, boxes[referred:referred + 1], self.cfg["perspective"]["centroid_inner"])[0]
            point = c.tolist() if np.isfinite(c).all() else None
        t["total"] = time.perf_counter() - t0
        scores = {"self": self_scores.tolist(), "allowed": [int(i) for i in allowed], "group": group,
                  "clusters_ambiguous": clusters_ambiguous,
                  "relational": {int(k): float(v) for k, v in (rel_scores or {}).items()}}
        return GroundingResult(int(referred), bool(ambiguous), [int(i) for i in ranked], question, int(q_idx),
                               boxes.tolist(), captions, cel.tolist(), met.tolist(), [int(i) for i in relevant], view,
                               expr, point, "ambiguous: asking a question" if ambiguous else "grounded", t,
                               probs.tolist(), scores, words_mapped=used.mapped,
                               words_unknown=used.unknown)

    def _listened_question(self, ranked, feats, boxes, geo_boxes, geom, rgb, W, H, own=None):
        """(question, asked) about the most probable candidate, ranked[0]: of its generated descriptions one that the
        listener brings back to it over the other candidates (listener.choose); the fallback question (the arm
        points) when none does."""
        qc, asked = self.cfg["questions"], ranked[0]
        k, heard = -1, []
        for relational in (False, True):  # relational descriptions only when no self-referential one comes back
            texts = listener.descriptions(self, asked, feats, boxes, geo_boxes, geom, rgb, W, H,
                                          int(qc["listener_contexts"]), int(qc["listener_beam"]), relational, own)
            if not texts:
                continue
            scores = listener.listen(self, texts, list(ranked), feats, boxes, geo_boxes, geom, rgb, W, H,
                                     float(self.cfg["relational_stage"]["self_weight"]))
            heard, k = listener.choose(texts, scores, list(ranked), asked, float(qc["listener_margin"]))
            if k >= 0:
                break
        return (qc["template"].format(heard[k].text) if k >= 0 else qc["fallback"]), asked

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

    def _pairs(self, refs_set: List[int], ctx_set: List[int], boxes, geo_boxes, geom, feats, whole, rel, W, H):
        refs, ctxs = [], []
        for r in refs_set:
            for c in ctx_set + [-1]:
                if c != r:
                    refs.append(r)
                    ctxs.append(c)
        sp = torch.from_numpy(pair_features(geo_boxes, geom, refs, ctxs, rel, W, H))
        fc = feats[np.maximum(ctxs, 0)].clone()
        fc[torch.from_numpy(np.array(ctxs) < 0)] = whole
        return refs, ctxs, self.rlstm.condition(feats[refs], fc, sp), fc

    def _relational(self, req, boxes, geo_boxes, geom, feats, expr, relevant, W, H, self_cel):
        rc = self.cfg["relational_stage"]
        ctx_set = relevant if rc["context_regions"] == "relevant" else list(range(len(boxes)))
        whole = self._whole(req.rgb, W, H)
        prior = self._context_prior(feats, whole, expr)
        ctx_set = self._likely_landmarks(ctx_set, prior, float(rc["landmark_margin"]))
        refs, ctxs, cond, fc = self._pairs(relevant, ctx_set, boxes, geo_boxes, geom, feats, whole, relevant, W, H)
        # log p(E | R, Rc) from the R-LSTM (+ its landmark prior on Rc), plus the S-LSTM's log p(E' | R) of the first
        # stage (E' = the referent's own phrase, _own_phrase), weighted by the kind of expression: plain, with a
        # landmark phrase, or with a relation but no landmark
        rp = self.cfg["referent_phrase"]
        plain = not referent_phrase.names_a_relation(expr, rp["stop_words"] + rp["position_words"])
        if plain:
            w = rc["self_weight_plain"]  # "the small red cup": nothing for the R-LSTM to add but noise
        else:
            w = rc["self_weight"] if landmark_phrases(expr, self.rlstm.landmark_markers) else rc["self_weight_no_landmark"]
        pair_prior = None if prior is None else prior[torch.from_numpy(np.array(ctxs))]  # -1 (the image) is the last
        cel = pair_cel(self.rlstm, self.slstm, cond, fc, ctxs, expr, pair_prior).numpy() + w * self_cel[np.array(refs)]
        caps = self.rlstm.captions(cond)
        met = np.array([meteor(c, expr) for c in caps])
        top = relevancy_clustering.relevant(cel, met, rc["cel_scale"], rc["meteor_weight"], rc["min_cluster_gap"])
        ranked: List[int] = []
        for p in top:  # referents of the top cluster, best pair first
            if refs[p] not in ranked:
                ranked.append(refs[p])
        best: Dict[int, float] = {}  # each referent's best pair score, for its probability (calibration.py)
        for r, v in zip(refs, relevancy_clustering.score(cel, met, rc["cel_scale"], rc["meteor_weight"])):
            best[r] = max(best.get(r, -np.inf), float(v))
        return ranked, len(ranked) > 1, best, "plain" if plain else "relational"

    def _context_prior(self, feats: torch.Tensor, whole: torch.Tensor, expr: str) -> Optional[torch.Tensor]:
        """The landmark prior of every region as a context, then of the whole image: (N + 1,); None when the R-LSTM
        was trained without one."""
        if self.rlstm.landmark_prior <= 0:
            return None
        image = torch.zeros(len(feats) + 1, dtype=torch.bool)
        image[-1] = True
        return model_prior(self.rlstm, self.slstm, torch.cat([feats, whole[None]]), expr, image)

    @staticmethod
    def _likely_landmarks(ctx_set: List[int], prior: Optional[torch.Tensor], margin: float) -> List[int]:
        """The contexts whose landmark prior is within `margin` of the best one's (0 = all). A pair's loss carries
        its context's prior times the R-LSTM's weight, so a context far behind on it cannot make a pair win."""
        if prior is None or margin <= 0 or len(ctx_set) <= 1:
            return ctx_set
        best = float(prior[ctx_set].min())
        return [c for c in ctx_set if float(prior[c]) <= best + margin]

    def _single_stage(self, req, boxes, geo_boxes, geom, feats, expr, allowed, W, H) -> List[int]:
        """UMD-Refexp-style baseline: every region is a referent, scored by its best of at most 9 randomly
        sampled context objects (plus the whole image); no first stage, no clustering."""
        rng = np.random.default_rng(int(self.cfg["baseline"]["seed"]))
        whole = self._whole(req.rgb, W, H)
        best = {}
        everyone = list(range(len(boxes)))
        for r in allowed:
            others = [c for c in everyone if c != r]
            ctx = list(rng.choice(others, min(len(others), int(self.cfg["baseline"]["max_contexts"])), replace=False)) \
                if others else []
            refs, ctxs, cond, fc = self._pairs([r], [int(c) for c in ctx], boxes, geo_boxes, geom, feats, whole, everyone,
                                               W, H)
            best[r] = float(pair_cel(self.rlstm, self.slstm, cond, fc, ctxs, expr).min())
        return sorted(allowed, key=lambda r: best[r])

    def _relational_caption(self, r, ranked, boxes, geo_boxes, geom, feats, rgb, W, H) -> str:
        """R-LSTM caption of candidate r for the question: of its captions against each other candidate and the
        whole image, the first that names the object as the S-LSTM does (same noun); else the S-LSTM caption."""
        whole = self._whole(rgb, W, H)
        others = [c for c in ranked if c != r]
        _, ctxs, cond, _ = self._pairs([r], others, boxes, geo_boxes, geom, feats, whole, ranked, W, H)
        caps = self.rlstm.captions(cond, self.cfg["questions"]["beam"])
        own = self.slstm.captions(feats[[r]], self.cfg["questions"]["beam"])[0]
        noun = own.split()[-1] if own.split() else ""
        order = np.argsort(self.rlstm.cel(cond, own).numpy())  # contexts that best fit this object first
        for k in order:
            if noun and noun in caps[k].split() and caps[k] != own:
                return caps[k]
        return own
