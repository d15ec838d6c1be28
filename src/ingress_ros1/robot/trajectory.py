"""Time-parameterises joint paths with toppra under velocity/acceleration limits, and checks every result.

Limits are planned with a margin (toppra overshoots slightly between gridpoints); the sampled check at 1 kHz uses
the true limits, the joint limits and the table, and a trajectory that fails it is never sent.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from . import kinematics as K
from . import urdf_gen as U
from .mico_sim import Trajectory

logging.getLogger("toppra").setLevel(logging.WARNING)
import toppra as ta  # noqa: E402
import toppra.algorithm as algo  # noqa: E402
import toppra.constraint as constraint  # noqa: E402

# Links whose frame origins must stay above the table (radius of the link's cylinder); the TCP has its own floor.
TABLE_LINKS = {"mico_link_3": 0.035, "mico_link_4": 0.032, "mico_link_5": 0.03, "mico_link_6": 0.03}
PALM_RADIUS = U.RADII["mico_link_6"]
PALM_END = -U.EE_JOINT[0][2] - U.HAND_LEN  # the palm cylinder ends this far before the end-effector frame (m)


class PlanningError(RuntimeError):
    """A path that cannot be timed or that breaks a limit; the message says which and where."""


@dataclass
class Limits:
    vel: np.ndarray  # (6,) rad/s
    acc: np.ndarray  # (6,) rad/s^2

    @staticmethod
    def from_cfg(cfg: Dict[str, Any]) -> "Limits":
        return Limits(np.asarray(cfg["max_velocity"], float), np.asarray(cfg["max_acceleration"], float))


def plan(waypoints: np.ndarray, lim: Limits, cfg: Dict[str, Any], kin: Optional[K.Kinematics] = None) -> Trajectory:
    """A timed trajectory through `waypoints` that passed `check`; the margin doubles (up to 3 tries) if toppra's
    overshoot between gridpoints broke a limit. Raises PlanningError if the path itself is infeasible."""
    margin = float(cfg["limit_margin"])
    for attempt in range(3):
        traj = time_parameterise(waypoints, lim, cfg, margin)
        try:
            check(traj, lim, cfg, kin)
            return traj
        except PlanningError as e:
            if "exceeds its limit" not in str(e) or attempt == 2:
                raise
            margin *= 2
    raise AssertionError("unreachable")


def time_parameterise(waypoints: np.ndarray, lim: Limits, cfg: Dict[str, Any], margin: Optional[float] = None) -> Trajectory:
    """A time-optimal trajectory through `waypoints` (N, 6), starting and ending at rest, sampled at sample_rate_hz."""
    wp = np.asarray(waypoints, float)
    wp = wp[np.r_[True, np.linalg.norm(np.diff(wp, axis=0), axis=1) > 1e-6]]  # drop repeated points
    if len(wp) < 2:
        return Trajectory(list(K.ARM), np.array([0.0]), wp[:1].copy(), np.zeros((1, 6)))
    ss = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(wp, axis=0), axis=1))]
    ss /= ss[-1]
    path = ta.SplineInterpolator(ss, wp, bc_type="clamped")
    m = 1.0 - float(cfg["limit_margin"] if margin is None else margin)
    v = np.stack([-lim.vel * m, lim.vel * m], axis=1)
    a = np.stack([-lim.acc * m, lim.acc * m], axis=1)
    inst = algo.TOPPRA([constraint.JointVelocityConstraint(v), constraint.JointAccelerationConstraint(a)], path,
                       gridpoints=np.linspace(0, 1, int(cfg["toppra_gridpoints"]) + 1), parametrizer="ParametrizeConstAccel")
    jt = inst.compute_trajectory(0, 0)
    if jt is None:
        raise PlanningError("toppra found no feasible time-parameterisation")
    T = float(jt.duration)
    n = max(2, int(np.ceil(T * float(cfg["sample_rate_hz"]))) + 1)
    ts = np.linspace(0, T, n)
    traj = Trajectory(list(K.ARM), ts, np.asarray(jt(ts)), np.asarray(jt(ts, 1)))
    traj.spline = jt  # kept for the 1 kHz check
    return traj


def check(traj: Trajectory, lim: Limits, cfg: Dict[str, Any], kin: Optional[K.Kinematics] = None) -> None:
    """Raises PlanningError unless the trajectory, sampled at check_rate_hz, keeps within velocity, acceleration and
    joint limits, and (given `kin`) keeps every link above the table and the TCP above its floor."""
    if traj.duration <= 0:
        return
    ts = np.arange(0.0, traj.duration, 1.0 / float(cfg["check_rate_hz"]))
    ts = np.r_[ts, traj.duration]
    spline = getattr(traj, "spline", None)
    if spline is not None:
        q, qd, qdd = np.asarray(spline(ts)), np.asarray(spline(ts, 1)), np.asarray(spline(ts, 2))
    else:
        q = np.stack([traj.at(t)[0] for t in ts])
        qd = np.gradient(q, ts, axis=0)
        qdd = np.gradient(qd, ts, axis=0)
    for name, val, bound in (("velocity", qd, lim.vel), ("acceleration", qdd, lim.acc)):
        over = np.abs(val) > bound * (1 + 1e-6)
        if over.any():
            i, j = np.argwhere(over)[0]
            raise PlanningError(f"joint {j + 1} {name} {val[i, j]:.3f} exceeds its limit {bound[j]:.3f} at t={ts[i]:.3f} s")
    lim_ok = np.all((q[:, 1:3] >= K.LOWER[1:3]) & (q[:, 1:3] <= K.UPPER[1:3]), axis=1)
    if not lim_ok.all():
        raise PlanningError(f"joint 2 or 3 leaves its range at t={ts[np.argmin(lim_ok)]:.3f} s")
    if kin is not None:
        check_table(q[:: max(1, len(q) // 60)], kin, cfg)
        check_table(q[-1:], kin, cfg)


def check_table(qs: Sequence[np.ndarray], kin: K.Kinematics, cfg: Dict[str, Any]) -> None:
    """Every configuration keeps its links `table_margin` and its TCP `min_tcp_height` above the table (base z = 0)."""
    margin, floor = float(cfg["table_margin"]), float(cfg["min_tcp_height"]) - 1e-3
    for q in qs:
        for link, r in TABLE_LINKS.items():
            z = kin.fk(q, link)[2, 3]
            if z - r < margin:
                raise PlanningError(f"{link} would come within {max(z - r, 0) * 1000:.0f} mm of the table")
        ee = kin.fk(q, "mico_end_effector")
        palm = ee[:3, 3] - ee[:3, 2] * PALM_END
        if palm[2] - PALM_RADIUS < margin:
            raise PlanningError(f"the palm would come within {max(palm[2] - PALM_RADIUS, 0) * 1000:.0f} mm of the table")
        z = kin.fk(q)[2, 3]
        if z < floor:
            raise PlanningError(f"the fingertips would touch the table (TCP {z * 1000:.0f} mm above it)")


def constant_speed_duration(waypoints: np.ndarray, speed: float) -> float:
    """Duration of the same path moved at a constant joint speed (the slowest joint sets the pace): the baseline."""
    wp = np.asarray(waypoints, float)
    return float(np.sum(np.max(np.abs(np.diff(wp, axis=0)), axis=1)) / speed) if len(wp) > 1 else 0.0
