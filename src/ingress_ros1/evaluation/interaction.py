"""`ingress interaction`: when the robot asks, whether it acts rightly without asking, how fast its questions find
the object, and whether they are true. On a corpus's test splits, given boxes:
- unambiguous items: asked, right without asking, wrong without asking;
- ambiguous items (kind ambiguous): asked, and dialogues with a simulated user who means the item's target (answers
  "yes", or "no" with a correction in a share of turns, or a user who says only yes/no), played as the dialogue
  manager plays them (an answer re-grounds every object not rejected);
- questions: true of the asked object and of no other offered candidate, judged from the scene's ground truth with
  the corpus's own reader and fact checker (corpus/reading.py, uniqueness.resolve), never by the networks.
Both the calibrated rule with listener-checked questions and the paper's rule (clusters, most informative caption):
the unambiguous items are grounded once (the answer is the same under both; the paper's verdict comes with it), so
the paper's questions are judged on its dialogues."""
from __future__ import annotations

import json
import re
from collections import defaultdict
from contextlib import contextmanager
from types import SimpleNamespace
from typing import Dict, List, Optional

import numpy as np
from tqdm import tqdm

from .. import config
from ..corpus.facts import facts_from_truth
from ..corpus.reading import read
from ..corpus.relations import RelCfg
from ..corpus.uniqueness import resolve
from ..dialogue.commands import merge_correction
from ..grounding.types import GroundingRequest
from .. import geometry as C
from .disambiguation import Trial, correction
from .samples import ImageStore, read_dataset

RULES = {"calibrated": ("calibrated", "listener"), "paper": ("clusters", "paper")}


@contextmanager
def rule(grounder, name: str):
    """The grounder deciding and asking by one of RULES for the duration."""
    d, q = grounder.cfg["decision"], grounder.cfg["questions"]
    old = d["rule"], q["method"]
    d["rule"], q["method"] = RULES[name]
    try:
        yield grounder
    finally:
        d["rule"], q["method"] = old


class Scene:
    """One image's ground truth: objects.json as corpus facts, box index -> fact index, the manifest lines."""

    def __init__(self, root, recs, world_cfg):
        objs = json.loads(((root / recs[0].image).parent / "objects.json").read_text())
        cam = world_cfg["camera"]
        R, t = C.look_at(cam["eye"], cam["target"])
        truth = [SimpleNamespace(**{k: o[k] for k in ("category", "colour", "size", "label", "position", "box",
                                                      "visible_pixels")}) for o in objs]
        self.facts = facts_from_truth(truth, R, t)
        self.obj_of = {o["box_index"]: i for i, o in enumerate(objs) if o.get("box_index") is not None}
        n = len(recs[0].boxes)
        self.by_box = [objs[self.obj_of[i]] for i in range(n)] if len(self.obj_of) == n else None
        self.recs = recs


def judge(question: str, asked: int, offered: List[int], scene: Scene, template: str, rel: RelCfg) -> str:
    """true (fits the asked object and no other offered one) | false | unreadable | pointing (no description)."""
    pre, _, post = template.partition("{}")
    m = re.match(f"^{re.escape(pre)}(.*){re.escape(post)}$", question.strip(), re.I)
    if not m or asked not in scene.obj_of:
        return "pointing"
    if set(m.group(1).lower().split()) <= {"this", "that", "one", "object", "here"}:
        return "pointing"  # "Do you mean this one?": the arm's gesture says which
    meaning = read(m.group(1))
    if meaning is None:
        return "unreadable"
    res = resolve(meaning, scene.facts, rel)
    if res.error:
        return "false"
    fits = set(res.definite) | set(res.unclear)
    others = {scene.obj_of[c] for c in offered if c != asked and c in scene.obj_of}
    return "true" if scene.obj_of[asked] in res.definite and not fits & others else "false"


def _ground(g, store, rec, expr, cands=(), excl=()):
    rgb, depth, cam = store.get(rec)
    return g.ground(GroundingRequest(rgb, expr, depth, cam, np.asarray(rec.boxes, np.float32), list(cands), list(excl)))


def dialogue(g, store, rec, scene: Scene, share: float, rng, rel: RelCfg, max_turns: int = 8) -> Dict:
    """One ambiguous item played to the end as the dialogue manager plays it."""
    known = [r.expression for r in scene.recs if r.target == rec.target and r.kind != "ambiguous"]
    trial = Trial(rec.image, rec.target, rec.expression, scene.by_box, known or [rec.expression], rec)
    expr, excl, asked, truths, first, said = rec.expression, [], 0, [], None, [f"user: {rec.expression}"]
    end = lambda solved: {"asked": first, "solved": solved, "questions": asked, "truth": truths, "transcript": said}
    for _ in range(max_turns):
        res = _ground(g, store, rec, expr, (), excl)  # every object not rejected, as the manager grounds it
        first = res.is_ambiguous if first is None else first
        if not res.is_ambiguous:
            said.append(f"robot: (picks box {res.referred_idx}; meant {rec.target})")
            return end(res.referred_idx == rec.target)
        asked += 1
        q = res.question_idx
        truths.append(judge(res.question, q, res.candidate_idxs, scene, g.cfg["questions"]["template"], rel))
        said.append(f"robot: {res.question} (box {q} of {res.candidate_idxs}; {truths[-1]})")
        if q == rec.target:
            said.append("user: yes")
            return end(True)
        excl.append(q)
        left = [c for c in res.candidate_idxs if c not in excl]
        if not left:
            break  # "no" to the last one offered: the manager gives up ("describe it differently")
        if share > 0 and rng.random() < share and known and scene.by_box:
            expr = merge_correction(rec.expression, correction(trial, q, res.question)[4:])
            said.append(f"user: no, {expr}")
        else:
            said.append("user: no")
    return end(False)


def study(g, dataset: str, shares=(0.79, 0.0), limit: Optional[int] = None, seed: int = 0, progress: bool = True,
          splits=("testA", "testB")) -> Dict:
    root, records = read_dataset(dataset)
    records = [r for r in records if r.split in splits]
    by_image = defaultdict(list)
    for r in records:
        by_image[r.image].append(r)
    store, wc = ImageStore(root), config.load("world")
    rel = config.settings("corpus").relations
    scenes = {im: Scene(root, recs, wc) for im, recs in by_image.items()}
    plain = spread([r for r in records if r.kind != "ambiguous"], limit)
    amb = spread([r for r in records if r.kind == "ambiguous"], limit)
    out = {"dataset": str(dataset), "unambiguous_items": len(plain), "ambiguous_items": len(amb),
           "ask_below": float(g.cfg["decision"]["ask_below"]), "correction_share": shares[0]}
    items = {"calibrated": [], "paper": []}
    with rule(g, "calibrated"):  # one pass: the answer is the same under both rules, the paper's verdict rides along
        for r in tqdm(plain, desc="unambiguous", disable=not progress, unit="expr"):
            res = _ground(g, store, r, r.expression)
            right = res.referred_idx == r.target
            items["calibrated"].append({
                "asked": res.is_ambiguous, "right": right, "kind": r.kind, "question": res.question,
                "conf": res.scores["confidence"] if res.referred_idx >= 0 else 0.0,
                "truth": judge(res.question, res.question_idx, res.candidate_idxs, scenes[r.image],
                               g.cfg["questions"]["template"], rel) if res.is_ambiguous else None})
            items["paper"].append({"asked": bool(res.scores.get("clusters_ambiguous")), "right": right, "kind": r.kind,
                                   "question": "", "conf": 0.0, "truth": None})
    for name in RULES:
        with rule(g, name):
            users = {}
            for share in shares:
                rng = np.random.default_rng(seed)
                users[str(share)] = [dialogue(g, store, r, scenes[r.image], share, rng, rel)
                                     for r in tqdm(amb, desc=f"{name}: ambiguous, corrections {share:.2f}",
                                                   disable=not progress, unit="trial")]
            out[name] = summary(items[name], users)
    out["curve"] = curve(items["calibrated"])
    return out


def spread(xs: List, limit: Optional[int]) -> List:
    """At most `limit` items spread evenly over the list (every scene's share kept), or all of them."""
    if not limit or limit >= len(xs):
        return list(xs)
    return [xs[int(k * len(xs) / limit)] for k in range(limit)]


def _share(xs, f) -> float:
    return float(np.mean([bool(f(x)) for x in xs])) if xs else float("nan")


def summary(items: List[Dict], users: Dict[str, List[Dict]]) -> Dict:
    truths = [x["truth"] for x in items if x["truth"]] + [t for ds in users.values() for d in ds for t in d["truth"]]
    s = {"asked": _share(items, lambda x: x["asked"]),
         "right_without_asking": _share(items, lambda x: not x["asked"] and x["right"]),
         "wrong_without_asking": _share(items, lambda x: not x["asked"] and not x["right"]),
         "first_pick_right": _share(items, lambda x: x["right"]),
         "questions_judged": len(truths), "questions_true": _share(truths, lambda t: t == "true"),
         "questions_pointing": _share(truths, lambda t: t == "pointing"),
         "questions_unreadable": _share(truths, lambda t: t == "unreadable"),
         "examples": [x["question"] for x in items if x["asked"]][:5]}
    for k, ds in users.items():
        solved = [d for d in ds if d["solved"]]
        s[f"user_{k}"] = {"asked": _share(ds, lambda d: d["asked"]), "solved": _share(ds, lambda d: d["solved"]),
                          "mean_questions": float(np.mean([d["questions"] for d in solved])) if solved
                          else float("nan"),
                          "mean_questions_all": float(np.mean([d["questions"] for d in ds])) if ds else float("nan")}
    return s


def curve(items: List[Dict], steps: int = 201) -> List[Dict]:
    """Asked and wrong-without-asking shares of the unambiguous items over the ask threshold (risk-coverage)."""
    conf = np.array([x["conf"] for x in items])
    right = np.array([x["right"] for x in items])
    return [{"threshold": float(t), "asked": float((conf < t).mean()), "wrong": float(((conf >= t) & ~right).mean())}
            for t in np.linspace(0, 1, steps)] if len(items) else []
