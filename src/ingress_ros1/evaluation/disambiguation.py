"""`ingress disambig-sim`: the disambiguation study with a simulated user (paper V-C).

Trials: scenes with 2-7 look-alikes (same category), the command names only the category ("pick up the cup").
The user knows the target. To "Do you mean E?" it says "yes" when right; otherwise, in a share of turns
(default 79 %), a correction that mirrors the robot's words with the target's true attribute or a true relation
("no, the blue cup"), else a plain "no". A confident wrong answer is stopped the same way and costs a turn.
Baseline: point at each candidate in turn ("do you mean this object?"), yes/no only."""
from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np
from tqdm import tqdm

from ..corpus.attributes import NOUNS
from ..grounding.types import GroundingRequest
from ..models.vocab import tokenize
from .samples import ImageStore, read_dataset


@dataclass
class Trial:
    image: str
    target: int
    command: str
    truth: List[Dict]
    known: List[str]  # unique expressions of the target (from the manifest): the user's knowledge
    record: object = None
    transcript: List[str] = field(default_factory=list)


def trials(dataset: str, max_per_image: int = 2, seed: int = 0) -> List[Trial]:
    root, records = read_dataset(dataset)
    rng = np.random.default_rng(seed)
    by_image: Dict[str, list] = defaultdict(list)
    for r in records:
        if r.split in ("testA", "testB"):
            by_image[r.image].append(r)
    out = []
    for image, recs in sorted(by_image.items()):
        p = (root / image).parent / "objects.json"
        if not p.exists():
            continue
        objs = {o["box_index"]: o for o in json.loads(p.read_text()) if o.get("box_index") is not None}
        truth = [objs[i] for i in range(len(recs[0].boxes))] if len(objs) == len(recs[0].boxes) else None
        if truth is None:
            continue
        groups = defaultdict(list)
        for i, o in enumerate(truth):
            groups[o["category"]].append(i)
        looks = [g for g in groups.values() if 2 <= len(g) <= 7]
        for g in looks[:max_per_image]:
            t = int(rng.choice(g))
            known = [r.expression for r in recs if r.target == t and r.kind != "ambiguous"]
            if known:
                out.append(Trial(image, t, f"the {NOUNS[truth[t]['category']][0][0]}", truth, known, recs[0]))
    return out


def correction(trial: Trial, asked_about: int, question: str) -> Optional[str]:
    """The user's "no, ..." that mirrors the robot's words with the target's true attribute or relation."""
    t, q = trial.truth[trial.target], trial.truth[asked_about]
    noun = NOUNS[t["category"]][0][0]
    if q["category"] == t["category"]:
        if q["colour"] != t["colour"]:
            return f"no, the {t['colour']} {noun}"
        if (q.get("label") or "") != (t.get("label") or "") and t.get("label"):
            return f"no, the {t['label']} {noun}"
    words = set(tokenize(question))
    return "no, " + max(trial.known, key=lambda e: (len(words & set(tokenize(e))), -len(e)))


def run_trial(grounder, trial: Trial, store: ImageStore, rng: np.random.Generator, correction_share: float,
              max_turns: int = 8) -> Dict:
    rgb, depth, cam = store.get(trial.record)
    boxes = np.asarray(trial.record.boxes, np.float32)
    expr, cands, excluded, questions = trial.command, [], [], 0
    for _ in range(max_turns):
        res = grounder.ground(GroundingRequest(rgb, expr, depth, cam, boxes, [c for c in cands if c not in excluded],
                                               excluded))
        about = res.question_idx if res.is_ambiguous else res.referred_idx
        said = res.question if res.is_ambiguous else f"(picks {res.captions[about]})"
        trial.transcript.append(f"robot: {said}")
        if about == trial.target:
            if res.is_ambiguous:
                questions += 1
                trial.transcript.append("user: yes")
            return {"solved": True, "questions": questions}
        questions += 1
        excluded.append(about)
        remaining = [c for c in (res.candidate_idxs if res.is_ambiguous else []) if c not in excluded]
        cands = remaining if trial.target in remaining else []
        if rng.random() < correction_share:
            expr = correction(trial, about, res.question or res.captions[about])
        else:
            expr = expr if expr.startswith("the ") else trial.command
        trial.transcript.append(f"user: {expr if expr.startswith('no') else 'no'}")
        if expr.startswith("no, "):
            expr = expr[4:]
    return {"solved": False, "questions": questions}


def baseline_questions(grounder, trial: Trial, store: ImageStore) -> int:
    """Pointing at candidates one by one in the first stage's order: questions until the target, yes/no only."""
    rgb, depth, cam = store.get(trial.record)
    res = grounder.ground(GroundingRequest(rgb, trial.command, depth, cam, np.asarray(trial.record.boxes, np.float32)),
                          "s-ingress")
    return res.candidate_idxs.index(trial.target) + 1


def study(grounder, dataset: str, correction_share: float = 0.79, seed: int = 0, limit: Optional[int] = None,
          progress: bool = True) -> Dict:
    root, _ = read_dataset(dataset)
    store = ImageStore(root)
    ts = trials(dataset, seed=seed)[:limit]
    rng = np.random.default_rng(seed)
    ing, base, examples = [], [], []
    for tr in tqdm(ts, desc="disambiguation trials", disable=not progress, unit="trial"):
        ing.append(run_trial(grounder, tr, store, rng, correction_share))
        base.append(baseline_questions(grounder, tr, store))
        if len(examples) < 5:
            examples.append({"command": tr.command, "transcript": tr.transcript})
    q = np.array([r["questions"] for r in ing], float)
    solved = np.array([r["solved"] for r in ing])
    looks = [sum(o["category"] == t.truth[t.target]["category"] for o in t.truth) for t in ts]
    return {"dataset": str(dataset), "trials": len(ts), "correction_share": correction_share,
            "ingress": {"mean_questions": float(q[solved].mean()) if solved.any() else float("nan"),
                        "mean_questions_all": float(q.mean()) if len(q) else float("nan"),
                        "solved_share": float(solved.mean()) if len(q) else float("nan")},
            "baseline": {"mean_questions": float(np.mean(base)) if base else float("nan"), "solved_share": 1.0},
            "mean_lookalikes": float(np.mean(looks)) if looks else float("nan"), "examples": examples}
