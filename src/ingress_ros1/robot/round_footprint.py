"""Completes the footprint of a round object seen from one side.

One depth camera sees only the near half of a ball, an apple or a bottle, so the spread of its points stops short
of the far side and the footprint centre lands ~r(1 - sin(elevation))/2 towards the camera (0.7-1.0 cm for fruit
and balls in the benchmark scenes), which PutIt then carries into where it sets the object down. The outline of
the near half is still a circular arc (the equator, or a cylinder's wall): a circle fitted to it gives the centre
and the width that the far side would show. Boxes and books fail the test (their near outline is two straight
edges with few hull vertices), and keep the estimate from the points' spread. A ball resting on the table is first
tried as a sphere fitted to all its points: that holds even when a nearer object hides its lower half."""
from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, Dict, Optional, Tuple

import cv2
import numpy as np

from .estimate import ObjectEstimate


def fit_round(p: np.ndarray) -> Tuple[np.ndarray, float, float]:
    """Least-squares circle (2-D points) or sphere (3-D points), algebraic fit: centre, radius, rms distance of the
    points to it."""
    A = np.c_[2 * p, np.ones(len(p))]
    sol, *_ = np.linalg.lstsq(A, (p ** 2).sum(1), rcond=None)
    c, k = sol[:-1], sol[-1]
    r = float(np.sqrt(max(k + c @ c, 0.0)))
    return c, r, float(np.sqrt(np.mean((np.linalg.norm(p - c, axis=1) - r) ** 2)))


def _as_round(est: ObjectEstimate, centre_xy: np.ndarray, r: float) -> ObjectEstimate:
    """`est` centred on `centre_xy` and at least 2r wide both ways."""
    d = 2 * r
    return replace(est, centroid=np.array([centre_xy[0], centre_xy[1], est.centroid[2]]),
                   extents=np.array([max(d, est.extents[0]), max(d, est.extents[1]), est.extents[2]]),
                   fill=math.pi / 4)  # a disc


def resting_ball(points: np.ndarray, est: ObjectEstimate, width: float,
                 cfg: Dict[str, Any]) -> Optional[ObjectEstimate]:
    """`est` with the centre and width of the sphere that fits its points, if it is a sphere resting on the table
    (its centre as high as its radius) as wide as the object looks across the view (`width`); None otherwise
    (a flat face fits a huge sphere)."""
    if len(points) < 20:
        return None
    c, r, rms = fit_round(points)
    tol = float(cfg["round_fit_width_tolerance"])
    if rms > float(cfg["round_fit_max_rms"]) or abs(c[2] - r) > tol * r or abs(2 * r - width) > tol * width:
        return None
    return _as_round(est, c[:2], r)


def near_outline(xy: np.ndarray, centre: np.ndarray, to_camera: np.ndarray) -> np.ndarray:
    """The convex hull's vertices on the camera's side of `centre` (the part of the outline the camera saw)."""
    hull = cv2.convexHull(xy.astype(np.float32)).reshape(-1, 2).astype(float)
    return hull[(hull - centre) @ to_camera >= 0]


def complete_round(points: np.ndarray, est: ObjectEstimate, camera_xy: np.ndarray,
                   cfg: Dict[str, Any]) -> Optional[ObjectEstimate]:
    """`est` with the centre and width of the sphere that fits a resting ball, else of the circle that fits the near
    outline; None when neither is round (too few hull vertices, a poor fit, or a radius that disagrees with the
    width across the view)."""
    xy = points[:, :2]
    to_cam = camera_xy - est.centroid[:2]
    if len(xy) < 3 or np.linalg.norm(to_cam) < 1e-6:
        return None
    to_cam = to_cam / np.linalg.norm(to_cam)
    a = xy @ np.array([-to_cam[1], to_cam[0]])
    width = float(a.max() - a.min())  # the width across the view is seen whole
    ball = resting_ball(points, est, width, cfg)
    if ball is not None:
        return ball
    arc = near_outline(xy, est.centroid[:2], to_cam)
    if len(arc) < int(cfg["round_fit_min_vertices"]):
        return None
    c, r, rms = fit_round(arc)
    if rms > float(cfg["round_fit_max_rms"]) or abs(2 * r - width) > float(cfg["round_fit_width_tolerance"]) * width:
        return None
    if (c - est.centroid[:2]) @ to_cam > 0:  # the hidden half can only move the centre away from the camera
        return None
    return _as_round(est, c, r)
