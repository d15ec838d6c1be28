"""What the language layer knows of a scene: per object its attributes and where it lies as the camera sees it."""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Sequence

import numpy as np

from ..world.catalog import CATEGORIES, SIZES


@dataclass(frozen=True)
class ObjFact:
    """One object: attributes, table-plane position seen from the camera (lateral: right +, depth: away +), image box."""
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
    """ObjFacts from SimWorld ground truth (ObjectTruth-like: category, colour, size, label, position, box, visible_pixels)."""
    axes = table_axes(np.asarray(R, float))
    out = []
    for i, o in enumerate(truth):
        lat, dep = axes @ (np.asarray(o.position, float) - np.asarray(t, float))
        out.append(ObjFact(i, o.category, o.colour, o.size, o.label, float(lat), float(dep),
                           CATEGORIES[o.category].footprint * SIZES[o.size], list(o.box), int(o.visible_pixels)))
    return out
