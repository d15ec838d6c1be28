"""Shape variants of the built categories: several procedural meshes per category, drawn per object by a look's
`shape_variant` (world/looks.py). Variant 0 is the category's own shape (catalog.py), unchanged; every variant keeps
the category's footprint, size and shape words (a cup stays conical, a bowl deep, a plate flat and round, a box
square). The ball, the toy duck and the teddy bear have one shape, whatever the variant drawn."""
from __future__ import annotations

import math
from typing import Callable, Dict, List, Optional, Sequence, Tuple

from . import catalog as C
from . import meshes as M
from ..errors import InputError

Build = Callable[[float], M.Mesh]
Sections = Callable[[float], List[List[Tuple[float, float]]]]


def _solid(profile: Sequence[Tuple[float, float]], segments: int = 32) -> M.Mesh:
    """A revolved shape closed by a bottom disc at its first profile point."""
    return M.revolve(profile, segments).merge(M.disc(profile[0][0], profile[0][1], segments, up=False))


def _loop(rx: float, rz: float, r_tube: float, cx: float, cz: float, rings: int = 14, segments: int = 10) -> M.Mesh:
    """A round handle: half an elliptic ring (semi-axes rx, rz) in the x-z plane about (cx, cz), bulging to +x."""
    m = M.Mesh()
    rows = []
    for i in range(rings + 1):
        phi = -math.pi / 2 + math.pi * i / rings
        px, pz = cx + rx * math.cos(phi), cz + rz * math.sin(phi)
        nx, nz = math.cos(phi) * rz, math.sin(phi) * rx
        n = math.hypot(nx, nz)
        nx, nz = nx / n, nz / n
        ring = [2 * math.pi * j / segments for j in range(segments + 1)]
        rows.append([m.add_vertex((px + r_tube * math.cos(a) * nx, r_tube * math.sin(a),
                                   pz + r_tube * math.cos(a) * nz), (j / segments, i / rings))
                     for j, a in enumerate(ring)])
    for i in range(rings):
        for j in range(segments):
            a, b, c, d = rows[i][j], rows[i][j + 1], rows[i + 1][j + 1], rows[i + 1][j]
            m.f += [(a, b, c), (a, c, d)]
    return m


def _shifted(m: M.Mesh, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> M.Mesh:
    m.v = [(x + dx, y + dy, z + dz) for x, y, z in m.v]
    return m


def _cuboid(sx: float, sy: float, sz: float, top: float, bottom: float = 0.0) -> M.Mesh:
    """A cuboid with chamfered top (and bottom) edges: a four-sided revolve turned 45 deg and stretched to sx x sy;
    `top`/`bottom` are the chamfers as fractions of the half extents."""
    prof = ([(1.0 - bottom, 0.0), (1.0, bottom * sz / 2)] if bottom else [(1.0, 0.0)]) + \
        [(1.0, sz - top * sz / 2), (1.0 - top, sz), (1e-4, sz)]
    m = _solid(prof, 4)
    m.v = [((x - y) * sx / 2, (x + y) * sy / 2, z) for x, y, z in m.v]  # corners (1, 0), (0, 1).. to (+-sx/2, ..)
    return m


# ---- mugs, cups, bowls, plates -------------------------------------------------------------------------
def _mug_body(s: float, barrel: float, taper: float) -> Tuple[M.Mesh, float, float]:
    r, h = 0.04 * s, 0.095 * s
    rb = r * (1 - taper)  # radius at the bottom (taper > 0: wider at the top)
    prof = [(rb * 0.9, 0.0), (rb, 0.004)] + [(rb + (r - rb) * t + r * barrel * math.sin(math.pi * t), h * t)
                                              for t in (0.25, 0.5, 0.75)] + [(r, h), (r * 0.88, h), (r * 0.88, 0.01)]
    return _solid(prof), r, h


def _mug_barrel(s: float) -> M.Mesh:
    body, r, h = _mug_body(s, 0.08, 0.0)
    body.v = [(x * 0.93, y * 0.93, z) for x, y, z in body.v]  # the bulge stays inside the footprint
    return body.merge(_loop(0.011 * s, h * 0.27, 0.005 * s, r * 0.93 - 0.002 * s, h * 0.52))


def _mug_d_handle(s: float) -> M.Mesh:
    body, r, h = _mug_body(s, 0.0, 0.0)
    t, w = 0.008 * s, 0.016 * s
    for sx, sz, x0, z0 in ((0.012 * s, t, r - 0.002, h * 0.72), (0.012 * s, t, r - 0.002, h * 0.2),
                           (t, h * 0.52 + t, r + 0.004 * s, h * 0.2)):
        body.merge(_shifted(M.box(sx, w, sz, z0=z0), dx=x0 + sx / 2))
    return body


def _mug_tapered_loop(s: float) -> M.Mesh:
    body, r, h = _mug_body(s, 0.0, -0.12)  # wider at the foot
    body.v = [(x * 0.9, y * 0.9, z) for x, y, z in body.v]
    return body.merge(_loop(0.0125 * s, h * 0.3, 0.0045 * s, r * 0.9 - 0.001 * s, h * 0.5))


def _cup(s: float, bottom: float, flare: float) -> M.Mesh:
    """A conical cup: rim radius r, foot `bottom` x r; `flare` bends the wall out near the rim (a tulip)."""
    r, h = 0.035 * s, 0.085 * s
    wall = [(r * (bottom + (1 - bottom) * (t ** (1 + flare))), h * t) for t in (0.0, 0.35, 0.7, 1.0)]
    wall[0] = (r * bottom, 0.003)
    inner = [(x * 0.93, z) for x, z in reversed(wall)]
    inner[-1] = (r * bottom * 0.93, 0.006)
    return _solid([(r * bottom * 0.98, 0.0)] + wall + inner)


def _bowl_variant(depth: float, foot: float) -> Tuple[Build, Sections]:
    """A bowl `depth` x as deep, standing on a foot `foot` m tall at scale 1 (its profile lifted by it)."""
    def profiles(s: float):
        outer, inner = C._bowl_profiles(s)
        outer = [outer[0]] + [(r, z * depth + foot * s) for r, z in outer[1:]]
        inner = [(r, z * depth + foot * s) for r, z in inner]
        return outer, inner

    def build(s: float) -> M.Mesh:
        outer, inner = profiles(s)
        return M.revolve(outer + [(outer[-1][0] * 0.95, outer[-1][1])] + inner).merge(
            M.disc(outer[0][0], 0.0, up=False)).merge(M.disc(inner[-1][0], inner[-1][1]))

    def collision(s: float) -> List[List[Tuple[float, float]]]:
        outer, inner = profiles(s)
        inn = list(reversed(inner))
        secs = [[(0.0, 0.0), outer[0], outer[1], inn[0], (0.0, inn[0][1])]]
        for a, b in C.BOWL_WALL_BANDS:
            sec = outer[a:b + 1] + ([(outer[-1][0] * 0.95, outer[-1][1])] if b == len(outer) - 1 else [])
            secs.append(sec + inn[a - 1:b][::-1])
        return secs
    return build, collision


def _plate_variant(points: Sequence[Tuple[float, float]]) -> Tuple[Build, Sections]:
    """A plate from five (radius fraction, height m at scale 1) profile points, as catalog's plate: foot, rim
    outside, rim top, rim inside, well."""
    def profile(s: float) -> List[Tuple[float, float]]:
        r = 0.1 * s
        return [(r * f, z * s) for f, z in points] + [(0.001, points[4][1] * s)]

    def build(s: float) -> M.Mesh:
        p = profile(s)
        return M.revolve(p).merge(M.disc(p[0][0], 0.0, up=False))

    def collision(s: float) -> List[List[Tuple[float, float]]]:
        p = profile(s)
        return [[(0.0, 0.0), p[0], p[4], (0.0, p[4][1])], p[:5]]
    return build, collision


# ---- bottles, cans, jars ---------------------------------------------------------------------------------
def _bottle(shoulder: float, neck: float, cap: bool, square: bool = False) -> Build:
    """A bottle whose shoulder starts at `shoulder` x its height and whose neck starts at `neck` x it."""
    def build(s: float) -> M.Mesh:
        r, h = 0.03 * s, 0.2 * s
        if square:
            mid = [(r, h * shoulder), (r * 0.4, h * (shoulder + 0.04))]
        else:
            mid = [(r, h * shoulder), (r * 0.85, h * (shoulder + (neck - shoulder) * 0.4)),
                   (r * 0.55, h * (shoulder + (neck - shoulder) * 0.8)), (r * 0.38, h * neck)]
        top = [(r * 0.38, h * 0.9), (r * 0.45, h * 0.9), (r * 0.45, h), (0.001, h)] if cap else \
            [(r * 0.38, h), (0.001, h)]
        return _solid([(r * 0.95, 0.0), (r, 0.01)] + mid + top)
    return build


def _can(radius: float, height: float, ribs: int = 0) -> Build:
    def build(s: float) -> M.Mesh:
        r, h = radius * s, height * s
        body = [(r, 0.008 * s)]
        for k in range(ribs):
            z = h * (k + 1) / (ribs + 1)
            body += [(r, z - 0.004 * s), (r * 0.96, z), (r, z + 0.004 * s)]
        return _solid([(r * 0.85, 0.0)] + body + [(r, h - 0.008 * s), (r * 0.88, h), (0.001, h - 0.002 * s)])
    return build


def _jar_domed(s: float) -> M.Mesh:
    r, h = 0.045 * s, 0.09 * s
    return _solid([(r * 0.97, 0.0), (r * 0.97, h * 0.8), (r, h * 0.8), (r, h * 0.9), (r * 0.8, h * 0.97),
                   (r * 0.45, h * 1.02), (0.001, h * 1.03)])


def _jar_tall_lid(s: float) -> M.Mesh:
    r, h = 0.042 * s, 0.1 * s
    return _solid([(r, 0.0), (r, h * 0.72), (r * 0.9, h * 0.74), (r * 0.9, h * 0.77), (r * 1.05, h * 0.77),
                   (r * 1.05, h), (0.001, h)])


def _jar_knob(s: float) -> M.Mesh:
    r, h = 0.045 * s, 0.085 * s
    return _solid([(r, 0.0), (r, h * 0.7), (r * 0.75, h * 0.82), (r * 0.7, h * 0.88), (r * 0.78, h * 0.88),
                   (r * 0.78, h * 0.95), (r * 0.2, h * 0.97), (r * 0.2, h * 1.1), (0.001, h * 1.12)])


# ---- boxes, books, blocks, markers, fruit ----------------------------------------------------------------
def _lidded_box(s: float) -> M.Mesh:
    sx, sy, sz = 0.078 * s, 0.048 * s, 0.11 * s
    return M.box(sx, sy, sz * 0.85).merge(M.box(sx + 0.003 * s, sy + 0.003 * s, sz * 0.18, z0=sz * 0.82))


def _hardcover(s: float) -> M.Mesh:
    sx, sy, t = 0.15 * s, 0.11 * s, 0.003 * s
    pages = _shifted(M.box(sx - 0.006 * s, sy - 0.006 * s, 0.026 * s, z0=t), dx=0.003 * s)
    return M.box(sx, sy, t).merge(pages).merge(M.box(sx, sy, t, z0=0.026 * s + t)).merge(
        _shifted(M.box(t, sy, 0.026 * s + 2 * t), dx=-sx / 2 + t / 2))


def _marker(cap: str) -> Build:
    """A marker lying along x: body, then a cap: 'band' (a wider cap), 'chisel' (a blunt flat tip), 'round'."""
    def build(s: float) -> M.Mesh:
        r, length = 0.009 * s, 0.13 * s
        if cap == "band":
            prof = [(0.001, 0.0), (r * 0.5, 0.004), (r, 0.014), (r, length * 0.62), (r * 1.15, length * 0.62),
                    (r * 1.15, length), (0.001, length)]
        elif cap == "chisel":
            prof = [(0.001, 0.0), (r * 0.35, 0.0), (r * 0.6, 0.006), (r, 0.016), (r, length), (0.001, length)]
        else:
            prof = [(0.001, 0.0), (r * 0.5, 0.004), (r, 0.012), (r, length * 0.6), (r * 1.1, length * 0.6),
                    (r * 1.1, length - r), (r * 0.7, length - 0.3 * r), (0.001, length)]
        m = M.revolve(prof, 16)
        m.v = [(z - length / 2, y, x + r * (1.15 if cap != "chisel" else 1.0)) for x, y, z in m.v]
        return m
    return build


def _banana(radius: float, length: float, angle: float) -> Build:
    return lambda s: M.bent_tube(radius * s, length * s / angle, angle)


def _own(name: str) -> Tuple[Build, Optional[Sections]]:
    cat = C.CATEGORIES[name]
    return cat.build, cat.collision


def _plain(*builds: Build) -> List[Tuple[Build, Optional[Sections]]]:
    return [(b, None) for b in builds]


VARIANTS: Dict[str, List[Tuple[Build, Optional[Sections]]]] = {
    "mug": [_own("mug")] + _plain(_mug_barrel, _mug_d_handle, _mug_tapered_loop),
    "cup": [_own("cup")] + _plain(lambda s: _cup(s, 0.85, 0.0), lambda s: _cup(s, 0.62, 1.2),
                                  lambda s: _cup(s, 0.55, -0.4)),
    "bowl": [_own("bowl"), _bowl_variant(0.85, 0.0), _bowl_variant(1.25, 0.0), _bowl_variant(1.0, 0.008)],
    "plate": [_own("plate"),
              _plate_variant([(0.6, 0.0), (0.95, 0.005), (1.0, 0.01), (0.97, 0.012), (0.6, 0.008)]),
              _plate_variant([(0.55, 0.0), (0.9, 0.01), (1.0, 0.026), (0.97, 0.028), (0.55, 0.01)]),
              _plate_variant([(0.75, 0.0), (0.88, 0.004), (1.0, 0.022), (0.96, 0.024),
                              (0.8, 0.008)])],
    "bottle": [_own("bottle")] + _plain(_bottle(0.7, 0.86, False), _bottle(0.5, 0.78, True),
                                        _bottle(0.55, 0.6, True, square=True)),
    "can": [_own("can")] + _plain(_can(0.033, 0.085), _can(0.028, 0.15), _can(0.033, 0.07, ribs=2)),
    "jar": [_own("jar")] + _plain(_jar_domed, _jar_tall_lid, _jar_knob),
    "box": [_own("box")] + _plain(lambda s: M.box(0.07 * s, 0.045 * s, 0.13 * s),
                                  lambda s: _cuboid(0.075 * s, 0.055 * s, 0.09 * s, 0.12), _lidded_box),
    "book": [_own("book")] + _plain(lambda s: M.box(0.13 * s, 0.095 * s, 0.035 * s),
                                    lambda s: _cuboid(0.155 * s, 0.105 * s, 0.028 * s, 0.02, 0.02), _hardcover),
    "block": [_own("block")] + _plain(lambda s: _cuboid(0.045 * s, 0.045 * s, 0.045 * s, 0.12),
                                      lambda s: M.box(0.045 * s, 0.045 * s, 0.05 * s),
                                      lambda s: _cuboid(0.045 * s, 0.045 * s, 0.045 * s, 0.25, 0.25)),
    "marker": [_own("marker")] + _plain(_marker("band"), _marker("chisel"), _marker("round")),
    "apple": [_own("apple")] + _plain(C._sphere(0.036, 0.86, 0.008), C._sphere(0.035, 1.0, 0.004),
                                      C._sphere(0.037, 0.8, 0.011)),
    "orange": [_own("orange")] + _plain(C._sphere(0.037, 0.9), C._sphere(0.036, 1.0),
                                        C._sphere(0.038, 0.84, 0.003)),
    "banana": [_own("banana")] + _plain(_banana(0.018, 0.176, 1.2), _banana(0.017, 0.176, 2.0),
                                        _banana(0.021, 0.17, 2.3)),
}
COUNT = 4  # variants per category that has several (0 .. COUNT - 1)


def _pick(category: str, variant: int) -> Tuple[Build, Optional[Sections]]:
    options = VARIANTS.get(category) or [_own(category)]
    if len(options) == 1:
        return options[0]
    if not 0 <= int(variant) < len(options):
        raise InputError(f"shape_variant {variant} of a {category}: its variants are 0..{len(options) - 1}")
    return options[int(variant)]


def build(category: str, s: float, variant: int = 0) -> M.Mesh:
    return _pick(category, variant)[0](s)


def collision(category: str, s: float, variant: int = 0) -> Optional[List[List[Tuple[float, float]]]]:
    """Convex (r, z) cross-sections of a hollow variant's material (bowls, plates), else None (the visual's hull)."""
    sec = _pick(category, variant)[1]
    return sec(s) if sec else None


def variant_of(look, i: int) -> int:
    """Object i's shape variant in a recorded look (0, the category's own shape, without one)."""
    return int(look["shape_variant"][i]) if look and "shape_variant" in look else 0
