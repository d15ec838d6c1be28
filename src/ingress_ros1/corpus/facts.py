"""What the language layer knows of a scene: per object its attributes and where it lies as the camera sees it."""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Sequence

import numpy as np

from ..world.catalog import CATEGORIES, SIZES


@dataclass(frozen=True)
class ObjFact:
    """One object: attributes, table-plane position seen from the camera (lateral: right +, depth: away +), image
    box."""
    index: int
    category: str
    colour: str
    size: str  # small | medium | large (absolute; relative size words come from attributes.size_word)
    label: Optional[str]
    lateral: float  # metres, to the camera's right
    depth: float  # metres, away from the camera along the table
    radius: float  # footprint radius (m)
    box: Sequence[float]  # [x1, y1, x2, y2] pixels
    pixels: int  # visible pixels

    @property
    def u(self) -> float:
        return 0.5 * (self.box[0] + self.box[2])

    @property
    def scale(self) -> float:
        return SIZES[self.size]


def table_axes(R: np.ndarray) -> np.ndarray:
    """Camera right and forward directions projected onto the table plane (rows, unit length)."""
    right = np.array([R[0, 0], R[1, 0], 0.0])
    fwd = np.array([R[0, 2], R[1, 2], 0.0])
    return np.stack([right / np.linalg.norm(right), fwd / np.linalg.norm(fwd)])


def facts_from_truth(truth: Sequence, R: np.ndarray, t: np.ndarray) -> List[ObjFact]:
    """ObjFacts from SimWorld ground truth (ObjectTruth-like: category, colour, size, label, position, box,
    visible_pixels)."""
    axes = table_axes(np.asarray(R, float))
    out = []
    for i, o in enumerate(truth):
        lat, dep = axes @ (np.asarray(o.position, float) - np.asarray(t, float))
        out.append(ObjFact(i, o.category, o.colour, o.size, o.label, float(lat), float(dep),
                           CATEGORIES[o.category].footprint * SIZES[o.size], list(o.box), int(o.visible_pixels)))
    return out


def facts_from_spec(spec, world_cfg) -> List[ObjFact]:
    """Approximate ObjFacts straight from a SceneSpec (no physics, no rendering): for tests and corpus statistics."""
    from .. import geometry as C
    cam = world_cfg["camera"]
    R, t = C.look_at(cam["eye"], cam["target"])
    K = C.Intrinsics(int(cam["width"]), int(cam["height"]), cam["fx"], cam["fy"], cam["cx"], cam["cy"])
    axes = table_axes(R)
    z = world_cfg["table_top_z"]
    out = []
    for i, o in enumerate(spec.objects):
        r = CATEGORIES[o.category].footprint * SIZES[o.size]
        p = np.array([o.x, o.y, z])
        lat, dep = axes @ (p - t)
        (u, v), = C.project(C.world_to_cam(p[None], R, t), K)
        half = K.fx * r / max(float(C.world_to_cam(p[None], R, t)[0, 2]), 0.1)
        out.append(ObjFact(i, o.category, o.colour, o.size, o.label, float(lat), float(dep), r,
                           [u - half, v - 2 * half, u + half, v], int(4 * half * half)))
    return out
