"""What the simulated world can hold: object categories (shape builders, colours, sizes), colour names, brand labels."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Tuple

from . import meshes as M

RGB = Tuple[float, float, float]

COLOURS: Dict[str, RGB] = {
    "red": (0.80, 0.08, 0.08),
    "green": (0.10, 0.60, 0.15),
    "blue": (0.10, 0.25, 0.85),
    "yellow": (0.95, 0.85, 0.10),
    "orange": (0.98, 0.50, 0.05),
    "purple": (0.50, 0.15, 0.65),
    "pink": (0.98, 0.55, 0.75),
    "white": (0.93, 0.93, 0.93),
    "black": (0.08, 0.08, 0.08),
    "brown": (0.45, 0.27, 0.10),
    "grey": (0.50, 0.50, 0.52),
}

# Printed "brand" labels: word, band colour, text colour. A label is a band round the object.
BRANDS: Dict[str, Tuple[RGB, RGB]] = {
    "zesty": ((1.0, 1.0, 1.0), (0.8, 0.0, 0.0)),
    "polar": ((0.1, 0.1, 0.1), (1.0, 1.0, 1.0)),
    "sunny": ((1.0, 0.85, 0.0), (0.1, 0.1, 0.6)),
    "koala": ((0.2, 0.7, 0.3), (1.0, 1.0, 1.0)),
    "nova": ((0.3, 0.0, 0.5), (1.0, 0.9, 0.2)),
}

SIZES: Dict[str, float] = {"small": 0.8, "medium": 1.0, "large": 1.25}  # scale factors


def _mug(s: float) -> M.Mesh:
    r, h = 0.04 * s, 0.095 * s
    body = M.revolve([(r * 0.9, 0.0), (r, 0.004), (r, h), (r * 0.88, h), (r * 0.88, 0.01)])
    body.merge(M.disc(r * 0.9, 0.0, up=False))
    handle = M.box(0.012 * s, 0.018 * s, h * 0.6, z0=h * 0.2)
    handle.v = [(x + r + 0.006 * s, y, z) for x, y, z in handle.v]
    return body.merge(handle)


def _cup(s: float) -> M.Mesh:
    r, h = 0.035 * s, 0.085 * s
    return M.revolve([(r * 0.7, 0.0), (r * 0.72, 0.003), (r, h), (r * 0.93, h), (r * 0.65, 0.006)]).merge(
        M.disc(r * 0.7, 0.0, up=False))


def _bowl_profiles(s: float):
    """(outer, inner) (r, z) profiles of a bowl: outer from the foot ring up to the rim, inner from the rim down."""
    r, h = 0.07 * s, 0.05 * s
    outer = [(r * math.sin(t) if t > 0.3 else r * 0.45,
              h * (1 - math.cos(t))) for t in [0.0] + [0.3 + i * 0.127 for i in range(10)]]
    outer[0] = (r * 0.45, 0.0)
    inner = [(pr * 0.9, pz + 0.004) for pr, pz in reversed(outer[1:])]
    return outer, inner


def _bowl(s: float) -> M.Mesh:
    outer, inner = _bowl_profiles(s)
    r = 0.07 * s
    return M.revolve(outer + [(outer[-1][0] * 0.95, outer[-1][1])] + inner).merge(M.disc(r * 0.45, 0.0,
                                                                                         up=False)).merge(
        M.disc(inner[-1][0], inner[-1][1]))


BOWL_WALL_BANDS = ((1, 4), (4, 6), (6, 8), (8, 10))  # outer-profile points spanned by one convex piece of the wall


def _bowl_collision(s: float) -> List[List[Tuple[float, float]]]:
    """Convex cross-sections of a bowl's material: the foot and floor (round the axis) and the wall in four bands
    (each band's hull fills < 1.5 mm of the curved inside)."""
    outer, inner = _bowl_profiles(s)
    inn = list(reversed(inner))  # inn[j - 1] lies inside outer[j]
    secs = [[(0.0, 0.0), outer[0], outer[1], inn[0], (0.0, inn[0][1])]]
    for a, b in BOWL_WALL_BANDS:
        sec = outer[a:b + 1]
        if b == len(outer) - 1:
            sec = sec + [(outer[-1][0] * 0.95, outer[-1][1])]
        secs.append(sec + inn[a - 1:b][::-1])
    return secs


def _plate_profile(s: float) -> List[Tuple[float, float]]:
    r = 0.1 * s
    return [(r * 0.6, 0.0), (r * 0.95, 0.008), (r, 0.018), (r * 0.97, 0.02), (r * 0.6, 0.01), (0.001, 0.01)]


def _plate(s: float) -> M.Mesh:
    return M.revolve(_plate_profile(s)).merge(M.disc(0.1 * s * 0.6, 0.0, up=False))


def _plate_collision(s: float) -> List[List[Tuple[float, float]]]:
    """Convex cross-sections of a plate: the flat centre (round the axis) and the raised rim round it."""
    p = _plate_profile(s)
    return [[(0.0, 0.0), p[0], p[4], (0.0, p[4][1])], p[:5]]


def _bottle(s: float) -> M.Mesh:
    r, h = 0.03 * s, 0.2 * s
    prof = [(r * 0.95, 0.0), (r, 0.01), (r, h * 0.62), (r * 0.45, h * 0.82), (r * 0.38, h * 0.95), (r * 0.38, h),
            (0.001, h)]
    return M.revolve(prof).merge(M.disc(r * 0.95, 0.0, up=False))


def _can(s: float) -> M.Mesh:
    r, h = 0.033 * s, 0.12 * s
    prof = [(r * 0.85, 0.0), (r, 0.008), (r, h - 0.008), (r * 0.88, h), (0.001, h - 0.002)]
    return M.revolve(prof).merge(M.disc(r * 0.85, 0.0, up=False))


def _jar(s: float) -> M.Mesh:
    r, h = 0.045 * s, 0.09 * s
    prof = [(r, 0.0), (r, h * 0.85), (r * 0.85, h * 0.88), (r * 0.85, h), (0.001, h)]
    return M.revolve(prof).merge(M.disc(r, 0.0, up=False))


def _sphere(radius: float, squash: float = 1.0, dent: float = 0.0) -> Callable[[float], M.Mesh]:
    return lambda s: M.revolve(M.sphere_profile(radius * s, 12, squash, dent * s), 24)


def _banana(s: float) -> M.Mesh:
    return M.bent_tube(0.018 * s, 0.11 * s, 1.6)


def _marker(s: float) -> M.Mesh:
    r, l = 0.009 * s, 0.13 * s
    m = M.revolve([(0.001, 0.0), (r * 0.5, 0.004), (r, 0.012), (r, l), (0.001, l)], 16)
    m.v = [(z - l / 2, y, x + r) for x, y, z in m.v]  # lying on its side along x
    return m


@dataclass(frozen=True)
class Category:
    """One object category: how to build it, which colours/labels it may take, and how to grasp it."""
    name: str
    build: Optional[Callable[[float], M.Mesh]]  # None -> loaded from pybullet_data (urdf below)
    colours: Tuple[str, ...]
    footprint: float  # radius in metres at scale 1 (for layout and the gripper's clearance)
    mass: float
    labelled: bool = False
    urdf: Optional[str] = None
    urdf_scale: float = 1.0
    urdf_roll: float = 0.0  # roll that stands the pybullet_data model upright
    shape_words: Tuple[str, ...] = field(default_factory=tuple)
    banded: bool = False  # painted with two white bands (toy balls), which also tells them from fruit
    # convex (r, z) cross-sections of a hollow revolved shape's material: pybullet collides a moving mesh as its
    # convex hull (a bowl or plate would be a solid lump); these make a compound that keeps the hollow. None: the hull
    collision: Optional[Callable[[float], List[List[Tuple[float, float]]]]] = None


_ALL = tuple(COLOURS)
CATEGORIES: Dict[str, Category] = {c.name: c for c in [
    Category("mug", _mug, ("red", "green", "blue", "yellow", "white", "black", "purple", "grey"), 0.052, 0.25),
    Category("cup", _cup, ("red", "green", "blue", "yellow", "white", "pink", "orange"), 0.038, 0.05),
    Category("bowl", _bowl, ("red", "green", "blue", "white", "yellow", "grey"), 0.072, 0.2, collision=_bowl_collision),
    Category("plate", _plate, ("white", "blue", "red", "green", "yellow"), 0.102, 0.2, shape_words=("flat", "round"),
             collision=_plate_collision),
    Category("bottle", _bottle, ("green", "blue", "brown", "white", "red"), 0.032, 0.3, True, shape_words=("tall",)),
    Category("can", _can, ("red", "blue", "green", "yellow", "grey", "black"), 0.034, 0.25, True),
    Category("box", lambda s: M.box(0.08 * s, 0.05 * s, 0.11 * s), ("red", "blue", "yellow", "brown", "white", "green"),
             0.05, 0.15, True, shape_words=("square",)),
    Category("book", lambda s: M.box(0.15 * s, 0.11 * s, 0.025 * s),
             ("red", "blue", "green", "black", "brown", "purple"), 0.095, 0.3, shape_words=("flat",)),
    Category("ball", _sphere(0.035), ("red", "blue", "green", "yellow", "orange", "purple", "pink"), 0.036, 0.06,
             shape_words=("round",), banded=True),
    Category("apple", _sphere(0.036, 0.92, 0.006), ("red", "green", "yellow"), 0.037, 0.15, shape_words=("round",)),
    Category("orange", _sphere(0.037, 0.95), ("orange",), 0.038, 0.15, shape_words=("round",)),
    Category("banana", _banana, ("yellow", "green"), 0.1, 0.12),
    Category("block", lambda s: M.box(0.045 * s, 0.045 * s, 0.045 * s),
             ("red", "green", "blue", "yellow", "orange", "purple"), 0.032, 0.08, shape_words=("square",)),
    Category("toy duck", None, ("yellow", "white", "orange", "pink"), 0.05, 0.1, urdf="duck_vhacd.urdf", urdf_scale=0.8,
             urdf_roll=1.5707963),
    Category("teddy bear", None, ("brown", "white", "pink", "grey"), 0.055, 0.15, urdf="teddy_vhacd.urdf",
             urdf_scale=1.4, urdf_roll=0.0),
    Category("marker", _marker, ("red", "blue", "green", "black"), 0.065, 0.02, shape_words=("thin",)),
    Category("jar", _jar, ("white", "red", "green", "yellow", "blue", "brown"), 0.046, 0.25, True),
]}
