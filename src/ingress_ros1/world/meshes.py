"""Procedural OBJ meshes (with UVs, so printed labels can be textured) for the objects pybullet_data lacks."""
from __future__ import annotations

import math
from typing import List, Sequence, Tuple

Vertex = Tuple[float, float, float]


class Mesh:
    """Vertices, UVs and triangles; written as a Wavefront OBJ that pybullet loads."""

    def __init__(self) -> None:
        self.v: List[Vertex] = []
        self.vt: List[Tuple[float, float]] = []
        self.f: List[Tuple[int, int, int]] = []

    def add_vertex(self, p: Vertex, uv: Tuple[float, float]) -> int:
        self.v.append(p)
        self.vt.append(uv)
        return len(self.v) - 1

    def merge(self, other: "Mesh") -> "Mesh":
        off = len(self.v)
        self.v += other.v
        self.vt += other.vt
        self.f += [(a + off, b + off, c + off) for a, b, c in other.f]
        return self

    def to_obj(self) -> str:
        lines = [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in self.v]
        lines += [f"vt {u:.4f} {t:.4f}" for u, t in self.vt]
        lines += [f"f {a + 1}/{a + 1} {b + 1}/{b + 1} {c + 1}/{c + 1}" for a, b, c in self.f]
        return "\n".join(lines) + "\n"


def revolve(profile: Sequence[Tuple[float, float]], segments: int = 32) -> Mesh:
    """Surface of revolution about z of a (radius, height) polyline; u runs round, v up the profile."""
    m = Mesh()
    n = len(profile)
    zs = [z for _, z in profile]
    zmin, zmax = min(zs), max(zs)
    rows = []
    for i, (r, z) in enumerate(profile):
        row = []
        for s in range(segments + 1):
            a = 2 * math.pi * s / segments
            v = (z - zmin) / max(zmax - zmin, 1e-9)
            row.append(m.add_vertex((r * math.cos(a), r * math.sin(a), z), (s / segments, v)))
        rows.append(row)
    for i in range(n - 1):
        for s in range(segments):
            a, b, c, d = rows[i][s], rows[i][s + 1], rows[i + 1][s + 1], rows[i + 1][s]
            m.f += [(a, b, c), (a, c, d)]
    return m


def box(sx: float, sy: float, sz: float, z0: float = 0.0) -> Mesh:
    """Axis-aligned cuboid sitting on z = z0; each face maps the whole texture (label on every side)."""
    m = Mesh()
    hx, hy = sx / 2, sy / 2
    faces = [  # (origin, u axis, v axis) in units of the half extents
        ((-hx, -hy, z0), (sx, 0, 0), (0, 0, sz)),
        ((hx, hy, z0), (-sx, 0, 0), (0, 0, sz)),
        ((hx, -hy, z0), (0, sy, 0), (0, 0, sz)),
        ((-hx, hy, z0), (0, -sy, 0), (0, 0, sz)),
        ((-hx, -hy, z0 + sz), (sx, 0, 0), (0, sy, 0)),
        ((-hx, hy, z0), (sx, 0, 0), (0, -sy, 0)),
    ]
    for o, u, w in faces:
        idx = [m.add_vertex((o[0] + u[0] * a + w[0] * b, o[1] + u[1] * a + w[1] * b, o[2] + u[2] * a + w[2] * b),
                            (a, b))
               for a, b in ((0, 0), (1, 0), (1, 1), (0, 1))]
        m.f += [(idx[0], idx[1], idx[2]), (idx[0], idx[2], idx[3])]
    return m


def bent_tube(radius: float, bend_radius: float, angle: float, rings: int = 16, segments: int = 16) -> Mesh:
    """A tube along a circular arc in the x-z plane, tapered at both ends (a banana)."""
    m = Mesh()
    rows = []
    for i in range(rings + 1):
        t = i / rings
        phi = -angle / 2 + angle * t
        cx, cz = bend_radius * math.sin(phi), bend_radius * (1 - math.cos(phi))
        r = radius * max(0.15, math.sin(math.pi * t) ** 0.5)
        nx, nz = math.sin(phi), -math.cos(phi)  # normal pointing towards the arc centre's opposite side
        row = []
        for s in range(segments + 1):
            a = 2 * math.pi * s / segments
            dx, dy = math.cos(a) * r, math.sin(a) * r
            p = (cx + dx * nx, dy, cz + dx * nz)
            row.append(m.add_vertex(p, (s / segments, t)))
        rows.append(row)
    for i in range(rings):
        for s in range(segments):
            a, b, c, d = rows[i][s], rows[i][s + 1], rows[i + 1][s + 1], rows[i + 1][s]
            m.f += [(a, c, b), (a, d, c)]
    zmin = min(p[2] for p in m.v)
    m.v = [(x, y, z - zmin + radius * 0.15) for x, y, z in m.v]
    return m


def disc(radius: float, z: float, segments: int = 32, up: bool = True) -> Mesh:
    """A flat cap (bottom or lid) for revolved shapes."""
    m = Mesh()
    c = m.add_vertex((0, 0, z), (0.5, 0.5))
    ring = [m.add_vertex((radius * math.cos(2 * math.pi * s / segments), radius * math.sin(2 * math.pi * s / segments),
                          z),
                         (0.5 + 0.5 * math.cos(2 * math.pi * s / segments),
                          0.5 + 0.5 * math.sin(2 * math.pi * s / segments)))
            for s in range(segments)]
    for s in range(segments):
        a, b = ring[s], ring[(s + 1) % segments]
        m.f.append((c, a, b) if up else (c, b, a))
    return m


def revolved_hulls(sections: Sequence[Sequence[Tuple[float, float]]], segments: int = 32) -> List[List[Vertex]]:
    """Convex pieces (vertex lists) of a solid of revolution given as convex (r, z) cross-sections of its material:
    a section that touches the axis (r = 0) is revolved whole (one convex piece); any other is swept over each of
    `segments` equal sectors (the same angles as `revolve`, so the pieces' faces lie on the visual mesh's facets).
    pybullet can only collide a moving mesh as its convex hull, which fills a bowl or a plate; a compound of these
    pieces keeps the hollow."""
    out: List[List[Vertex]] = []
    angles = [2 * math.pi * s / segments for s in range(segments + 1)]
    for sec in sections:
        if min(r for r, _ in sec) <= 1e-9:
            out.append([(r * math.cos(a), r * math.sin(a), z) for a in angles[:-1] for r, z in sec if r > 1e-9]
                       + [(0.0, 0.0, z) for r, z in sec if r <= 1e-9])
            continue
        for s in range(segments):
            out.append([(r * math.cos(a), r * math.sin(a), z) for a in (angles[s], angles[s + 1]) for r, z in sec])
    return out


def hulls_obj(pieces: Sequence[Sequence[Vertex]]) -> str:
    """A Wavefront OBJ with one object (`o`) per convex piece, each as its triangulated hull: pybullet makes a
    compound of one convex shape per object."""
    import numpy as np
    from scipy.spatial import ConvexHull
    lines: List[str] = []
    base = 1
    for k, piece in enumerate(pieces):
        pts = np.asarray(piece, float)
        hull = ConvexHull(pts)
        used = sorted(set(hull.simplices.ravel().tolist()))
        index = {v: i for i, v in enumerate(used)}
        lines.append(f"o part{k}")
        lines += [f"v {pts[v, 0]:.5f} {pts[v, 1]:.5f} {pts[v, 2]:.5f}" for v in used]
        centre = pts[used].mean(axis=0)
        for tri in hull.simplices:
            a, b, c = (pts[v] for v in tri)
            if np.dot(np.cross(b - a, c - a), a - centre) < 0:  # outward winding
                tri = tri[[0, 2, 1]]
            lines.append("f " + " ".join(str(base + index[v]) for v in tri))
        base += len(used)
    return "\n".join(lines) + "\n"


def sphere_profile(radius: float, n: int = 12, squash: float = 1.0, dent: float = 0.0) -> List[Tuple[float, float]]:
    """(r, z) profile of a sphere resting on z = 0, optionally squashed and dented at the poles (apple)."""
    pts = []
    for i in range(n + 1):
        t = math.pi * i / n
        r = radius * math.sin(t)
        z = radius * squash * (1 - math.cos(t))
        if dent and (i == 0 or i == n):
            z += dent * (1 if i == 0 else -1)
        pts.append((max(r, 1e-4), z))
    return pts
