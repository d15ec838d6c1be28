"""Chooses true, unique meanings for each target of a scene and words them: self-referential and relational
expressions."""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import relations as rel
from .attributes import Desc, candidates, is_specific, true_descs
from .facts import ObjFact
from .templates import render
from .uniqueness import Meaning, is_unique


@dataclass(frozen=True)
class GenCfg:
    """How many expressions to write per target and how to weigh the choices (config/corpus.yaml)."""
    self_per_object: int
    relational_per_object: int
    target_min_pixels: int
    colour_weight: float
    generic_weight: float
    relations: rel.RelCfg

    @staticmethod
    def from_dict(d: Dict) -> "GenCfg":
        """From config.load("corpus") (or a changed copy of it); the relations are checked like the file's."""
        return GenCfg(int(d["self_per_object"]), int(d["relational_per_object"]), int(d["target_min_pixels"]),
                      float(d["colour_weight"]), float(d["generic_weight"]),
                      rel.RelCfg.from_dict(d["relations"]))


@dataclass(frozen=True)
class Expression:
    target: int  # index into the scene's objects
    text: str
    kind: str  # self | relational
    template: str
    meaning: Meaning
    fits: Tuple[int, ...] = ()  # kind ambiguous: every object (scene index) the expression fits, the target among them


def landmark_desc(obj: ObjFact, objs: Sequence[ObjFact], rng: np.random.Generator) -> Optional[Desc]:
    """A short description that picks out `obj` alone (category first, then + colour/label/size), or None."""
    unique = [d for d in true_descs(obj, objs) if is_specific(d) and len(candidates(d, objs)) == 1]
    if not unique:
        return None
    fewest = min(_n_attrs(d) for d in unique)
    best = [d for d in unique if _n_attrs(d) <= fewest + (1 if rng.random() < 0.3 else 0)]
    return best[rng.integers(len(best))]


def _n_attrs(d: Desc) -> int:
    return sum(v is not None for v in (d.colour, d.size, d.label))


def self_meanings(t: ObjFact, objs: Sequence[ObjFact], cfg: GenCfg) -> List[Meaning]:
    return [m for m in (Meaning(d) for d in true_descs(t, objs)) if is_unique(m, t.index, objs, cfg.relations)]


def relational_meanings(t: ObjFact, objs: Sequence[ObjFact], cfg: GenCfg,
                        rng: np.random.Generator) -> Dict[str, List[Meaning]]:
    """Unique relational meanings for target `t`, grouped by relation."""
    rc, mp = cfg.relations, cfg.target_min_pixels
    tdescs = [d for d in true_descs(t, objs) if _n_attrs(d) <= 1]
    others = [o for o in objs if o.index != t.index and o.pixels >= mp]
    lmd = {o.index: landmark_desc(o, objs, rng) for o in others}
    lms = [o for o in others if lmd[o.index] is not None]
    out: Dict[str, List[Meaning]] = {}
    for d in tdescs:
        tries = [Meaning(d, r) for r in rel.SET_SUPERLATIVE]
        for o in lms:
            tries += [Meaning(d, r, (lmd[o.index],)) for r in rel.BINARY + rel.RELATIVE_SUPERLATIVE]
        for a, b in itertools.combinations(lms, 2):
            tries.append(Meaning(d, "between", (lmd[a.index], lmd[b.index])))
        for m in tries:
            if is_unique(m, t.index, objs, rc, mp):
                out.setdefault(m.relation, []).append(m)
    return out


def expressions_for_scene(objs: Sequence[ObjFact], cfg: GenCfg, rng: np.random.Generator) -> List[Expression]:
    """Up to cfg.self_per_object + cfg.relational_per_object distinct expressions for every visible target."""
    out: List[Expression] = []
    for t in objs:
        if t.pixels < cfg.target_min_pixels:
            continue
        kin = sum(o.category == t.category for o in objs)
        seen = set()
        selfs = self_meanings(t, objs, cfg)
        if selfs:
            w = np.array([(cfg.colour_weight if m.target.colour else 1.0)
                          * (1.0 if is_specific(m.target) else cfg.generic_weight) for m in selfs])
            order = rng.choice(len(selfs), size=len(selfs), replace=False, p=w / w.sum())
            for m in _cycle([selfs[i] for i in order], cfg.self_per_object):
                _add(out, seen, t, m, rng, objs, kin)
        rels = relational_meanings(t, objs, cfg, rng)
        names = list(rels)
        rng.shuffle(names)
        for name in _cycle(names, cfg.relational_per_object):
            opts = rels[name]
            w = np.array([(2.0 if _n_attrs(m.target) == 0 else 1.0)
                          * (1.0 if is_specific(m.target) else cfg.generic_weight) for m in opts])
            _add(out, seen, t, opts[rng.choice(len(opts), p=w / w.sum())], rng, objs, kin)
    return out


def _cycle(items: list, n: int) -> list:
    return [items[i % len(items)] for i in range(n)] if items else []


def _add(out: List[Expression], seen: set, t: ObjFact, m: Meaning, rng: np.random.Generator, objs: Sequence[ObjFact],
         kin: int) -> None:
    pool = len(candidates(m.target, objs))
    for _ in range(3):  # a repeat wording of the same meaning is re-drawn
        text, tid = render(m, rng, pool, kin)
        if text not in seen:
            seen.add(text)
            out.append(Expression(t.index, text, m.kind, tid, m))
            return


def ambiguous_for_scene(objs: Sequence[ObjFact], cfg: GenCfg, rng: np.random.Generator, per_scene: int,
                        visible: Sequence[int]) -> List[Expression]:
    """Up to `per_scene` expressions that fit several objects ("the cup" among three cups, "the red cup" among two red
    ones), each with a target drawn among them. Every object it fits must be a clearly visible one of `visible`
    (objects with a box), so that the fit set is exactly what a person sees."""
    mp, ok = cfg.target_min_pixels, set(visible)
    found: Dict[Desc, Tuple[int, ...]] = {}
    for t in objs:
        for d in true_descs(t, objs):
            fit = candidates(d, objs)
            if d.size is None and d not in found and len(fit) >= 2 \
                    and all(o.index in ok and o.pixels >= mp for o in fit):
                found[d] = tuple(o.index for o in fit)
    descs = list(found)
    if not descs:
        return []
    w = np.array([(cfg.colour_weight if d.colour else 1.0) * (1.0 if is_specific(d) else cfg.generic_weight)
                  for d in descs])
    picks = rng.choice(len(descs), size=min(per_scene, len(descs)), replace=False, p=w / w.sum())
    out: List[Expression] = []
    for i in picks:
        d, fit = descs[i], found[descs[i]]
        target = int(fit[rng.integers(len(fit))])
        text, tid = render(Meaning(d), rng, len(fit), sum(o.category == objs[target].category for o in objs),
                           unique=False)
        out.append(Expression(target, text, "ambiguous", tid, Meaning(d), fit))
    return out
