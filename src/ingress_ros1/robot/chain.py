"""The MICO arm chain as numpy: URDF joint origins -> batched link frames and the TCP Jacobian (no pybullet), and
Kinova's published m1n6s200 DH table to check those frames against."""
from __future__ import annotations

import math
from typing import Optional, Sequence

import numpy as np

from . import urdf_gen as U

TCP_LINK = "mico_tcp"
DH = [(0.0, 0.2755, math.pi / 2), (0.29, 0.0, math.pi), (0.0, -0.007, math.pi / 2),
      (0.0, -0.16608, math.pi / 3), (0.0, -0.08556, math.pi / 3), (0.0, -0.20278, math.pi)]


def dh_fk(q: Sequence[float]) -> np.ndarray:
    """4x4 pose of the end effector in the base frame from Kinova's standard DH parameters."""
    th = [-q[0], q[1] - math.pi / 2, q[2] + math.pi / 2, q[3], q[4] - math.pi, q[5] + math.pi / 2]
    T = np.eye(4)
    for (a, d, al), t in zip(DH, th):
        ct, st, ca, sa = math.cos(t), math.sin(t), math.cos(al), math.sin(al)
        T = T @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d],
                          [0, 0, 0, 1]])
    return T


def _rpy_matrix(rpy: Sequence[float]) -> np.ndarray:
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _origin(xyz: Sequence[float], rpy: Sequence[float]) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = _rpy_matrix(rpy), xyz
    return T


class Chain:
    """The URDF's arm chain (joint origins from urdf_gen, all axes local z) as numpy: batched FK of every link frame
    and the geometric Jacobian of the TCP. Same frames as pybullet's link frames of urdf/mico.urdf."""

    def __init__(self):
        self.origins = [_origin(j[3], j[4]) for j in U.ARM_JOINTS]
        self.ee = _origin(*U.EE_JOINT)
        self.tcp = np.eye(4)
        self.tcp[2, 3] = U.TCP_Z
        self.index = {f"mico_link_{i + 1}": i for i in range(6)}

    def frames1(self, q: Sequence[float]) -> np.ndarray:
        """(8, 4, 4) frames of one configuration (the fast path of `frames`)."""
        out = np.empty((8, 4, 4))
        T = np.eye(4)
        for i, O in enumerate(self.origins):
            c, s = math.cos(q[i]), math.sin(q[i])
            A = O.copy()
            A[:, 0] = c * O[:, 0] + s * O[:, 1]
            A[:, 1] = c * O[:, 1] - s * O[:, 0]
            T = T @ A
            out[i] = T
        out[6] = T @ self.ee
        out[7] = out[6] @ self.tcp
        return out

    def frames(self, q: np.ndarray) -> np.ndarray:
        """(N, 8, 4, 4): link 1..6, end effector and TCP frames in the base frame for configurations q (N, 6)."""
        q = np.atleast_2d(np.asarray(q, float))
        n = len(q)
        if n == 1:
            return self.frames1(q[0])[None]
        out = np.empty((n, 8, 4, 4))
        T = None
        c, s = np.cos(q), np.sin(q)
        for i, O in enumerate(self.origins):
            A = np.empty((n, 4, 4))
            A[:, :, 2:] = O[:, 2:]
            A[:, :, 0] = c[:, i, None] * O[:, 0] + s[:, i, None] * O[:, 1]
            A[:, :, 1] = c[:, i, None] * O[:, 1] - s[:, i, None] * O[:, 0]
            T = A if T is None else T @ A
            out[:, i] = T
        out[:, 6] = T @ self.ee
        out[:, 7] = out[:, 6] @ self.tcp
        return out

    def link(self, name: Optional[str]) -> int:
        if name is None or name == TCP_LINK:
            return 7
        if name == "mico_end_effector":
            return 6
        return self.index[name]

    def jacobian(self, F: np.ndarray) -> np.ndarray:
        """(N, 6, 6) geometric Jacobians of the TCP from frames F (N, 8, 4, 4)."""
        p = F[:, 7, :3, 3]
        z = F[:, :6, :3, 2]
        d = p[:, None, :] - F[:, :6, :3, 3]
        lin = np.stack([z[..., 1] * d[..., 2] - z[..., 2] * d[..., 1], z[..., 2] * d[..., 0] - z[..., 0] * d[..., 2],
                        z[..., 0] * d[..., 1] - z[..., 1] * d[..., 0]], axis=-1)
        return np.concatenate([lin, z], axis=2).transpose(0, 2, 1)


CHAIN = Chain()


def rotvecs(R: np.ndarray) -> np.ndarray:
    """(N, 3) axis * angle of rotation matrices (N, 3, 3); angles near pi get a unit-length axis from the diagonal."""
    tr = np.clip((R[:, 0, 0] + R[:, 1, 1] + R[:, 2, 2] - 1) / 2, -1.0, 1.0)
    ang = np.arccos(tr)
    v = np.stack([R[:, 2, 1] - R[:, 1, 2], R[:, 0, 2] - R[:, 2, 0], R[:, 1, 0] - R[:, 0, 1]], axis=1)
    s = np.sin(ang)
    out = v * np.where(ang < 1e-9, 0.5, ang / np.maximum(2 * s, 1e-12))[:, None]
    flip = ang > math.pi - 1e-3
    if flip.any():
        d = np.sqrt(np.maximum(np.stack([R[flip, 0, 0], R[flip, 1, 1], R[flip, 2, 2]], axis=1) + 1, 0) / 2)
        out[flip] = d * ang[flip, None]
    return out
