"""Time-parameterises joint paths with toppra under velocity/acceleration limits, and checks every result.

Limits are planned with a margin (toppra overshoots slightly between gridpoints); the sampled check at 1 kHz uses
the true limits, the joint limits and the table, and a trajectory that fails it is never sent.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any, Dict, Optional, Sequence

import numpy as np

from . import kinematics as K
from .chain import CHAIN
from .failures import BlockedByTable, LimitExceeded, PlanningError
from . import urdf_gen as U
from .trajectory import Trajectory

logging.getLogger("toppra").setLevel(logging.WARNING)
import toppra as ta  # noqa: E402
import toppra.algorithm as algo  # noqa: E402
import toppra.constraint as constraint  # noqa: E402
import toppra.solverwrapper  # noqa: E402

# toppra looks for optional solver packages (importlib find_spec) every time an algorithm is built: ask once.
_SOLVERS = toppra.solverwrapper.available_solvers(output_msg=False)
toppra.solverwrapper.available_solvers = lambda output_msg=False: _SOLVERS

# Links whose frame origins must stay above the table (radius of the link's cylinder); the TCP has its own floor.
TABLE_LINKS = {"mico_link_3": 0.035, "mico_link_4": 0.032, "mico_link_5": 0.03, "mico_link_6": 0.03}
PALM_RADIUS = U.RADII["mico_link_6"]
PALM_END = -U.EE_JOINT[0][2] - U.HAND_LEN  # the palm cylinder ends this far before the end-effector frame (m)


@dataclass
class Limits:
    vel: np.ndarray  # (6,) rad/s
    acc: np.ndarray  # (6,) rad/s^2

    @staticmethod
    def from_cfg(cfg: Dict[str, Any]) -> "Limits":
        return Limits(np.asarray(cfg["max_velocity"], float), np.asarray(cfg["max_acceleration"], float))


class _ConstAccel:
    """toppra's ParametrizeConstAccel evaluated with numpy (toppra loops over the sample times in Python); falls back
    to toppra's own evaluation if its internals are not there."""

    def __init__(self, jt):
        self.jt = jt
        self.ok = all(hasattr(jt, a) for a in ("_ts", "_us", "_velocities", "_ss", "_path"))
        self.duration = float(jt.duration)

    def params(self, ts: np.ndarray):
        jt = self.jt
        idx = np.clip(np.searchsorted(jt._ts, ts, side="right") - 1, 0, len(jt._us) - 1)
        dt = ts - jt._ts[idx]
        u = np.asarray(jt._us)[idx]
        v0 = np.asarray(jt._velocities)[idx]
        return np.asarray(jt._ss)[idx] + dt * v0 + 0.5 * dt ** 2 * u, v0 + dt * u, u

    def __call__(self, ts, order: int = 0):
        ts = np.asarray(ts, float)
        if not self.ok:
            return self.jt(ts, order)
        ss, vs, us = self.params(ts)
        if order == 0:
            return self.jt._path(ss)
        if order == 1:
            return self.jt._path(ss, 1) * vs[:, None]
        return self.jt._path(ss, 2) * vs[:, None] ** 2 + self.jt._path(ss, 1) * us[:, None]

    def all(self, ts: np.ndarray):
        """(q, qd, qdd) at `ts` with one parameter evaluation."""
        if not self.ok:
            return tuple(np.asarray(self.jt(ts, k)) for k in range(3))
        ss, vs, us = self.params(np.asarray(ts, float))
        d1 = self.jt._path(ss, 1)
        return self.jt._path(ss), d1 * vs[:, None], self.jt._path(ss, 2) * vs[:, None] ** 2 + d1 * us[:, None]


_CONSTRAINTS: Dict[tuple, list] = {}


def _constraints(lim: Limits, m: float) -> list:
    """toppra's velocity and acceleration constraints at `m` times the limits, built once per set of limits (their
    constructors format the limit arrays into messages, a noticeable part of planning time)."""
    key = (tuple(lim.vel), tuple(lim.acc), m)
    if key not in _CONSTRAINTS:
        v = np.stack([-lim.vel * m, lim.vel * m], axis=1)
        a = np.stack([-lim.acc * m, lim.acc * m], axis=1)
        _CONSTRAINTS[key] = [constraint.JointVelocityConstraint(v), constraint.JointAccelerationConstraint(a)]
    return _CONSTRAINTS[key]


def plan(waypoints: np.ndarray, lim: Limits, cfg: Dict[str, Any], kin: Optional[K.Kinematics] = None,
         tcp_floor: Optional[float] = None) -> Trajectory:
    """A timed trajectory through `waypoints` that passed `check`; the margin doubles (up to 3 tries) if toppra's
    overshoot between gridpoints broke a limit. Raises PlanningError if the path itself is infeasible.
    `tcp_floor`: the TCP's lowest height for the hand shape of this segment (default min_tcp_height)."""
    margin = float(cfg["limit_margin"])
    for attempt in range(3):
        traj = time_parameterise(waypoints, lim, cfg, margin)
        try:
            check(traj, lim, cfg, kin, tcp_floor)
            return traj
        except LimitExceeded:
            if attempt == 2:
                raise
            margin *= 2
    raise AssertionError("unreachable")


def time_parameterise(waypoints: np.ndarray, lim: Limits, cfg: Dict[str, Any],
                      margin: Optional[float] = None) -> Trajectory:
    """A time-optimal trajectory through `waypoints` (N, 6), starting and ending at rest, sampled at sample_rate_hz."""
    wp = np.asarray(waypoints, float)
    wp = wp[np.r_[True, np.linalg.norm(np.diff(wp, axis=0), axis=1) > 1e-6]]  # drop repeated points
    if len(wp) < 2:
        return Trajectory(list(K.ARM), np.array([0.0]), wp[:1].copy(), np.zeros((1, 6)))
    ss = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(wp, axis=0), axis=1))]
    ss /= ss[-1]
    path = ta.SplineInterpolator(ss, wp, bc_type="clamped")
    m = 1.0 - float(cfg["limit_margin"] if margin is None else margin)
    inst = algo.TOPPRA(_constraints(lim, m), path,
                       gridpoints=np.linspace(0, 1, int(cfg["toppra_gridpoints"]) + 1), solver_wrapper="seidel",
                       parametrizer="ParametrizeConstAccel")
    jt = inst.compute_trajectory(0, 0)
    if jt is None:
        raise PlanningError("toppra found no feasible time-parameterisation")
    jt = _ConstAccel(jt)
    T = jt.duration
    n = max(2, int(np.ceil(T * float(cfg["sample_rate_hz"]))) + 1)
    ts = np.linspace(0, T, n)
    traj = Trajectory(list(K.ARM), ts, np.asarray(jt(ts)), np.asarray(jt(ts, 1)))
    traj.spline = jt  # kept for the 1 kHz check
    return traj


def check(traj: Trajectory, lim: Limits, cfg: Dict[str, Any], kin: Optional[K.Kinematics] = None,
          tcp_floor: Optional[float] = None) -> None:
    """Raises PlanningError unless the trajectory, sampled at check_rate_hz, keeps within velocity, acceleration and
    joint limits, and (given `kin`) keeps every link above the table and the TCP above its floor."""
    if traj.duration <= 0:
        return
    ts = np.arange(0.0, traj.duration, 1.0 / float(cfg["check_rate_hz"]))
    ts = np.r_[ts, traj.duration]
    spline = getattr(traj, "spline", None)
    if spline is not None:
        q, qd, qdd = spline.all(ts) if hasattr(spline, "all") else (np.asarray(spline(ts, k)) for k in range(3))
    else:
        q = np.stack([traj.at(t)[0] for t in ts])
        qd = np.gradient(q, ts, axis=0)
        qdd = np.gradient(qd, ts, axis=0)
    for name, val, bound in (("velocity", qd, lim.vel), ("acceleration", qdd, lim.acc)):
        over = np.abs(val) > bound * (1 + 1e-6)
        if over.any():
            i, j = np.argwhere(over)[0]
            raise LimitExceeded(f"joint {j + 1} {name} {val[i, j]:.3f} exceeds its limit {bound[j]:.3f} "
                                f"at t={ts[i]:.3f} s")
    lim_ok = np.all((q[:, 1:3] >= K.LOWER[1:3]) & (q[:, 1:3] <= K.UPPER[1:3]), axis=1)
    if not lim_ok.all():
        raise PlanningError(f"joint 2 or 3 leaves its range at t={ts[np.argmin(lim_ok)]:.3f} s")
    if kin is not None:
        step = max(1, int(round(float(cfg["check_rate_hz"]) / float(cfg["table_check_hz"]))))
        check_table(np.r_[q[::step], q[-1:]], kin, cfg, tcp_floor)


def check_table(qs: Sequence[np.ndarray], kin: K.Kinematics, cfg: Dict[str, Any],
                tcp_floor: Optional[float] = None) -> None:
    """Every configuration keeps its links `table_margin` and its TCP `tcp_floor` (default `min_tcp_height`: the
    lowest fingertip of any hand shape then clears the table) above the table (base z = 0)."""
    margin = float(cfg["table_margin"])
    floor = float(cfg["min_tcp_height"] if tcp_floor is None else tcp_floor) - 1e-3
    qs = np.atleast_2d(np.asarray(qs, float))
    if not len(qs):
        return
    F = CHAIN.frames(qs)  # every link frame of every configuration at once
    for link, r in TABLE_LINKS.items():
        z = F[:, CHAIN.link(link), 2, 3]
        if np.any(z - r < margin):
            raise BlockedByTable(f"{link} would come within {max(float(z.min()) - r, 0) * 1000:.0f} mm of the table")
    ee = F[:, CHAIN.link("mico_end_effector")]
    palm = ee[:, 2, 3] - ee[:, 2, 2] * PALM_END
    if np.any(palm - PALM_RADIUS < margin):
        gap = max(float(palm.min()) - PALM_RADIUS, 0)
        raise BlockedByTable(f"the palm would come within {gap * 1000:.0f} mm of the table")
    z = F[:, CHAIN.link(None), 2, 3]
    if np.any(z < floor):
        raise BlockedByTable(f"the fingertips would touch the table (TCP {float(z.min()) * 1000:.0f} mm above it)")


def constant_speed_duration(waypoints: np.ndarray, speed: float) -> float:
    """Duration of the same path moved at a constant joint speed (the slowest joint sets the pace): the baseline."""
    wp = np.asarray(waypoints, float)
    return float(np.sum(np.max(np.abs(np.diff(wp, axis=0)), axis=1)) / speed) if len(wp) > 1 else 0.0
