"""pybullet's camera: OpenGL view and projection matrices for a pinhole camera, and its depth buffer in metres."""
from __future__ import annotations

import numpy as np

from ..geometry import Intrinsics


def gl_view_matrix(R: np.ndarray, t: np.ndarray) -> list:
    """pybullet (OpenGL, column-major) view matrix for an optical frame; GL cameras look along -z with y up."""
    gl_from_opt = np.diag([1.0, -1.0, -1.0])
    Rc = R @ gl_from_opt  # GL camera axes in world
    V = np.eye(4)
    V[:3, :3] = Rc.T
    V[:3, 3] = -Rc.T @ t
    return V.T.reshape(-1).tolist()


def gl_projection_matrix(K: Intrinsics, near: float, far: float) -> list:
    """OpenGL projection reproducing the pinhole intrinsics (row 0 of the image at the top)."""
    w, h = K.width, K.height
    P = np.array([
        [2 * K.fx / w, 0, 1 - 2 * K.cx / w, 0],
        [0, 2 * K.fy / h, 2 * K.cy / h - 1, 0],
        [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)],
        [0, 0, -1, 0],
    ])
    return P.T.reshape(-1).tolist()


def depth_buffer_to_metres(d: np.ndarray, near: float, far: float) -> np.ndarray:
    """pybullet's non-linear depth buffer in [0, 1] to metric depth along the optical axis."""
    return (far * near / (far - (far - near) * d)).astype(np.float32)
