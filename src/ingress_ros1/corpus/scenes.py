"""Which split each scene index belongs to, and seeded scene sampling that gives each split its defining property."""
from __future__ import annotations

from collections import defaultdict
from typing import Any, Dict, List

import numpy as np

from ..world.catalog import CATEGORIES
from ..world.scene import SceneError, SceneSpec, sample_scene
from .attributes import candidates, is_specific, true_descs
from .facts import ObjFact, facts_from_spec


def split_of(index: int, seed: int, cycle: Dict[str, int]) -> str:
    """Scene `index`'s split: position (index + seed) in the repeating cycle train*14, val*2, testA*2, testB*2
    (config)."""
    order = [name for name, n in cycle.items() for _ in range(int(n))]
    return order[(index + seed) % len(order)]


def describable(o: ObjFact, objs: List[ObjFact]) -> bool:
    """Whether some self-referential description (category, colour, size, label) picks out `o` alone."""
    return any(is_specific(d) and len(candidates(d, objs)) == 1 for d in true_descs(o, objs))


def has_style(style: str, objs: List[ObjFact]) -> bool:
    """testA: a category repeats, yet every object is self-describable; testB: some object needs a relation."""
    if style == "testA":
        cats = [o.category for o in objs]
        return len(set(cats)) < len(cats) and all(describable(o, objs) for o in objs)
    if style == "testB":
        return any(not describable(o, objs) for o in objs)
    return True


def _restyle(spec: SceneSpec, style: str, rng: np.random.Generator) -> None:
    """Recolours (never moves or resizes) objects so that the scene tends to have `style`'s property."""
    groups: Dict[str, List[int]] = defaultdict(list)
    for i, o in enumerate(spec.objects):
        groups[o.category].append(i)
    if style == "testA":
        for cat, idx in groups.items():
            cols = list(CATEGORIES[cat].colours)
            if len(idx) <= len(cols):
                for i, c in zip(idx, rng.choice(len(cols), size=len(idx), replace=False)):
                    spec.objects[i].colour = cols[c]
    elif style == "testB":
        multi = [idx for idx in groups.values() if len(idx) >= 2]
        if multi:
            idx = multi[rng.integers(len(multi))]
            twins = idx[: 2 + int(len(idx) > 2 and rng.random() < 0.3)]
            for i in twins[1:]:
                spec.objects[i].colour = spec.objects[twins[0]].colour
                spec.objects[i].label = spec.objects[twins[0]].label


def scene_for(index: int, seed: int, split: str, world_cfg: Dict[str, Any], cfg: Dict[str, Any]) -> SceneSpec:
    """The scene at `index` (deterministic in seed and index): few categories per scene, styled for its split."""
    rng = np.random.default_rng([seed, index])
    if split in ("testA", "testB"):
        style = split
    else:
        names = list(cfg["train_styles"])
        p = np.array([float(cfg["train_styles"][k]) for k in names])
        style = names[rng.choice(len(names), p=p / p.sum())]
    cats_all = sorted(CATEGORIES)
    lo, hi = cfg["objects"]
    klo, khi = cfg["categories_per_scene"]
    spec = None
    for _ in range(int(cfg["style_attempts"])):
        n = int(rng.integers(lo, hi + 1))
        k = int(rng.integers(klo, min(khi, n) + 1))
        cats = [cats_all[i] for i in rng.choice(len(cats_all), size=k, replace=False)]
        try:
            spec = sample_scene(int(rng.integers(2 ** 31)), n, world_cfg, cats)
        except SceneError:
            continue
        _restyle(spec, style, rng)
        if has_style(style, facts_from_spec(spec, world_cfg)):
            return spec
    if spec is None:
        raise SceneError(f"could not sample scene {index}")
    return spec
