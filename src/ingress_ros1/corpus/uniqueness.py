"""Checks that an expression's meaning picks out exactly its target in a scene's ground truth, with no borderline
case."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

from . import relations as rel
from .attributes import Desc, candidates
from .facts import ObjFact


@dataclass(frozen=True)
class Meaning:
    """What an expression says: the target's description, and optionally a relation to landmarks (or to its own
    kind)."""
    target: Desc
    relation: Optional[str] = None  # None (self-referential), or a name from relations.BINARY/TERNARY/*SUPERLATIVE
    landmarks: Tuple[Desc, ...] = ()

    @property
    def kind(self) -> str:
        return "self" if self.relation is None else "relational"


@dataclass
class Resolution:
    """Objects the meaning is clearly true of, and objects where it is too close to call (either way)."""
    definite: List[int] = field(default_factory=list)
    unclear: List[int] = field(default_factory=list)
    error: Optional[str] = None  # why the meaning cannot be evaluated (e.g. a landmark that is not unique)


def _landmark(desc: Desc, objs: Sequence[ObjFact], min_pixels: int) -> Tuple[Optional[ObjFact], Optional[str]]:
    found = candidates(desc, objs)
    if len(found) != 1:
        return None, f"landmark {desc} matches {len(found)} objects"
    if found[0].pixels < min_pixels:
        return None, f"landmark {desc} is hardly visible"
    return found[0], None


def resolve(meaning: Meaning, objs: Sequence[ObjFact], cfg: rel.RelCfg, min_pixels: int = 0) -> Resolution:
    """Which objects of the scene the meaning refers to."""
    lms = []
    for d in meaning.landmarks:
        lm, err = _landmark(d, objs, min_pixels)
        if err:
            return Resolution(error=err)
        lms.append(lm)
    lm_ids = {o.index for o in lms}
    if len(lm_ids) != len(lms):
        return Resolution(error="the same object is named twice as a landmark")
    pool = [o for o in candidates(meaning.target, objs) if o.index not in lm_ids]
    r = meaning.relation
    if r is None:
        return Resolution(definite=[o.index for o in pool])
    if r in rel.BINARY or r in rel.TERNARY:
        out = Resolution()
        for o in pool:
            v = rel.binary(r, o, lms[0], cfg) if r in rel.BINARY else rel.between(o, lms[0], lms[1], cfg)
            if v is True:
                out.definite.append(o.index)
            elif v is None:
                out.unclear.append(o.index)
        return out
    if r in rel.RELATIVE_SUPERLATIVE or r in rel.SET_SUPERLATIVE:
        if len(pool) < 2:
            return Resolution(error=f"'{r}' needs at least two candidates, found {len(pool)}")
        win, close = rel.superlative(r, pool, cfg, lms[0] if lms else None)
        if win is None and not close:
            return Resolution(error=f"'{r}' does not apply to {len(pool)} candidates")
        return Resolution(definite=[win.index] if win else [], unclear=[o.index for o in close])
    raise ValueError(f"unknown relation '{r}'")


def is_unique(meaning: Meaning, target: int, objs: Sequence[ObjFact], cfg: rel.RelCfg, min_pixels: int = 0) -> bool:
    """True iff the meaning is clearly true of `target` and clearly false of every other object."""
    res = resolve(meaning, objs, cfg, min_pixels)
    return res.error is None and res.definite == [target] and not res.unclear
