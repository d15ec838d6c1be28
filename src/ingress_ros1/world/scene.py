"""Scene specs: which objects, where, in what colour and size; seeded sampling of uncluttered layouts."""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from ..errors import InputError

from .catalog import BRANDS, CATEGORIES, SIZES


class SceneError(InputError):
    """A scene request that cannot be met (bad count, unknown category, no room); the message says why."""


@dataclass
class ObjectSpec:
    category: str
    colour: str
    size: str  # small | medium | large
    x: float
    y: float
    yaw: float
    label: Optional[str] = None  # brand word printed on it, if any

    @property
    def radius(self) -> float:
        return CATEGORIES[self.category].footprint * SIZES[self.size]


@dataclass
class SceneSpec:
    """Everything needed to rebuild a scene exactly (plus optional render randomisation)."""
    seed: int
    objects: List[ObjectSpec]
    light_direction: List[float] = field(default_factory=lambda: [0.4, -0.6, 1.0])
    camera_offset: List[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    table_rgb: List[float] = field(default_factory=lambda: [0.62, 0.48, 0.33])
    look: Optional[Dict[str, Any]] = None  # the settings of a look it is drawn with (world/looks.py); None: standard

    def to_json(self) -> str:
        d = asdict(self)
        if d["look"] is None:
            d.pop("look")  # a standard scene's file stays as it was
        return json.dumps(d, indent=1)

    @staticmethod
    def from_dict(d: Dict[str, Any]) -> "SceneSpec":
        try:
            objs = [ObjectSpec(**o) for o in d["objects"]]
            spec = SceneSpec(seed=int(d.get("seed", 0)), objects=objs,
                             **{k: list(map(float, d[k])) for k in ("light_direction", "camera_offset",
                                                                    "table_rgb") if k in d})
            look = d.get("look")
            if look is not None and not isinstance(look, dict):
                raise TypeError("look must be an object")
            spec.look = look
        except (KeyError, TypeError) as e:
            raise SceneError(f"scene spec is malformed: {e}") from None
        validate(spec)
        return spec

    @staticmethod
    def from_json(text: str) -> "SceneSpec":
        try:
            return SceneSpec.from_dict(json.loads(text))
        except json.JSONDecodeError as e:
            raise SceneError(f"scene spec is not valid JSON: {e}") from None


def validate(spec: SceneSpec) -> None:
    for o in spec.objects:
        if o.category not in CATEGORIES:
            raise SceneError(f"unknown category '{o.category}' (known: {', '.join(sorted(CATEGORIES))})")
        if o.size not in SIZES:
            raise SceneError(f"unknown size '{o.size}' (known: {', '.join(SIZES)})")
        if o.colour not in CATEGORIES[o.category].colours:
            raise SceneError(f"a {o.category} cannot be {o.colour} (allowed: "
                             f"{', '.join(CATEGORIES[o.category].colours)})")
        if o.label is not None and o.label not in BRANDS:
            raise SceneError(f"unknown label '{o.label}' (known: {', '.join(BRANDS)})")


def sample_scene(seed: int, num_objects: int, cfg: Dict[str, Any], categories: Optional[Sequence[str]] = None,
                 randomise: bool = False) -> SceneSpec:
    """A reproducible uncluttered layout of `num_objects` objects within the arm's reach."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise SceneError(f"seed must be an integer, got {seed!r}")
    lo, hi = int(cfg["min_objects"]), int(cfg["max_objects"])
    if not lo <= num_objects <= hi:
        raise SceneError(f"number of objects must be between {lo} and {hi}, got {num_objects}")
    cats = list(categories) if categories else sorted(CATEGORIES)
    bad = [c for c in cats if c not in CATEGORIES]
    if bad:
        raise SceneError(f"unknown category '{bad[0]}' (known: {', '.join(sorted(CATEGORIES))})")
    rng = np.random.default_rng(seed)
    for _attempt in range(200):
        objs: List[ObjectSpec] = []
        for _ in range(num_objects):
            cat = CATEGORIES[cats[rng.integers(len(cats))]]
            size = list(SIZES)[rng.choice(3, p=[0.3, 0.45, 0.25])]
            label = None
            if cat.labelled and rng.random() < cfg["label_probability"]:
                label = sorted(BRANDS)[rng.integers(len(BRANDS))]
            obj = ObjectSpec(cat.name, cat.colours[rng.integers(len(cat.colours))], size, 0.0, 0.0,
                             float(rng.uniform(-math.pi, math.pi)), label)
            if not _place(obj, objs, cfg, rng):
                break
            objs.append(obj)
        if len(objs) == num_objects:
            spec = SceneSpec(seed=int(seed), objects=objs)
            if randomise:
                _randomise(spec, cfg["randomise"], rng)
            return spec
    raise SceneError(f"could not fit {num_objects} objects without clutter (seed {seed})")


def _place(obj: ObjectSpec, placed: List[ObjectSpec], cfg: Dict[str, Any], rng: np.random.Generator) -> bool:
    bx, by = cfg["robot_base_xyz"][:2]
    for _ in range(60):
        x = float(rng.uniform(*cfg["workspace_x"]))
        y = float(rng.uniform(*cfg["workspace_y"]))
        d = math.hypot(x - bx, y - by)
        if not cfg["reach_min"] <= d <= cfg["reach_max"]:
            continue
        if all(math.hypot(x - o.x, y - o.y) >= obj.radius + o.radius + cfg["clearance"] for o in placed):
            obj.x, obj.y = round(x, 4), round(y, 4)
            return True
    return False


def _randomise(spec: SceneSpec, knobs: Dict[str, float], rng: np.random.Generator) -> None:
    lj, cj, tt = knobs["light_jitter"], knobs["camera_jitter_m"], knobs["table_tint"]
    spec.light_direction = [float(a + rng.uniform(-lj, lj)) for a in spec.light_direction]
    spec.camera_offset = [float(rng.uniform(-cj, cj)) for _ in range(6)]
    spec.table_rgb = [float(np.clip(a + rng.uniform(-tt, tt), 0, 1)) for a in spec.table_rgb]
