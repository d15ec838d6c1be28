"""Arm safety, ROS-free: joint trajectories are checked before anything moves, and goal points against the
workspace (keep-out volume round the robot, the table, reach). The simulated driver, the in-process sim arm and
the executor all call it, so a real driver written on the core gets the same refusals."""
from __future__ import annotations

import math
from typing import Any, Dict, Optional, Sequence

import numpy as np

from ..errors import InputError
from . import kinematics as K
from .failures import GoalError
from .urdf_gen import FINGER_MAX, TIP_MAX

# joint name -> (lower, upper) in rad; continuous joints get a plausibility bound (+-continuous_bound)
_FINITE_LIMITS = {**{n: (float(lo), float(hi)) for n, lo, hi in zip(K.ARM, K.LOWER, K.UPPER) if np.isfinite(lo)},
                  **{n: (0.0, FINGER_MAX) for n in K.FINGERS}, **{n: (0.0, TIP_MAX) for n in K.TIPS}}
CONTINUOUS_BOUND = 8 * math.pi  # a continuous joint commanded beyond this (rad) is a broken caller, not a goal
LIMIT_TOLERANCE = 1e-3  # rad: planned trajectories end exactly on a limit now and then
MAX_ARM_SPEED = 2.0  # rad/s: an arm joint faster than this (timing allows 1.2) is a broken caller, never a plan
START_SLACK = 0.1  # rad: how far the first point may be from where the arm is (goal_tolerance is 0.02)


class TrajectoryRejected(InputError):
    """A joint trajectory refused before any motion; `invalid_joints` tells the driver which result code it gets
    (FollowJointTrajectory INVALID_JOINTS when True, else INVALID_GOAL)."""

    def __init__(self, message: str, invalid_joints: bool = False):
        super().__init__(message)
        self.invalid_joints = invalid_joints


class WorkspaceError(GoalError):
    """A goal point the arm must not go to; `zone` says which rule ("keep-out", "table", "reach")."""

    def __init__(self, message: str, zone: str):
        super().__init__(message)
        self.zone = zone


def joint_limits(name: str) -> tuple:
    """(lower, upper) of a MICO joint in rad."""
    return _FINITE_LIMITS.get(name, (-CONTINUOUS_BOUND, CONTINUOUS_BOUND))


def check_joint_names(names: Sequence[str], known: Sequence[str]) -> None:
    """Refuses (INVALID_JOINTS) an empty, duplicated or unknown joint list, and an arm command naming only some of
    the six arm joints (the others would keep stale targets while the named ones move)."""
    names = list(names)
    if not names:
        raise TrajectoryRejected("the trajectory names no joints", True)
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise TrajectoryRejected(f"joint(s) named more than once: {', '.join(dup)}", True)
    unknown = [n for n in names if n not in known]
    if unknown:
        raise TrajectoryRejected(f"unknown joint(s): {', '.join(map(str, unknown))}", True)
    arm = [n for n in names if n in K.ARM]
    if arm and len(arm) != len(K.ARM):
        missing = [n for n in K.ARM if n not in names]
        raise TrajectoryRejected(f"arm joint(s) missing: {', '.join(missing)} (the six arm joints move together)", True)


def check_points(names: Sequence[str], t: Sequence[float], q: Sequence[Sequence[float]],
                 qd: Optional[Sequence[Sequence[float]]] = None, qdd: Optional[Sequence[Sequence[float]]] = None,
                 start: Optional[Sequence[float]] = None) -> None:
    """Refuses (INVALID_GOAL) ragged, non-finite or out-of-limit points, times that do not increase, and arm joints
    faster than MAX_ARM_SPEED between points (from `start`, the joints' positions now, where given) or in `qd`.
    `qd` / `qdd` rows may be empty (not given) or have one value per joint."""
    n = len(names)
    if len(q) == 0:
        raise TrajectoryRejected("the trajectory has no points")
    if len(t) != len(q):
        raise TrajectoryRejected("the trajectory has a different number of times and points")
    for what, one, rows, optional in (("positions", "position", q, False), ("velocities", "velocity", qd, True),
                                      ("accelerations", "acceleration", qdd, True)):
        if rows is None:
            continue
        for i, row in enumerate(rows):
            if len(row) == 0 and optional:
                continue
            if len(row) != n:
                raise TrajectoryRejected(f"point {i} has {len(row)} {what} for {n} joints")
            a = np.asarray(row, float)
            if not np.all(np.isfinite(a)):
                j = int(np.argmin(np.isfinite(a)))
                raise TrajectoryRejected(f"point {i} has a non-finite {one} for {names[j]}: {float(a[j])}")
    tt = np.asarray(t, float)
    if not np.all(np.isfinite(tt)):
        raise TrajectoryRejected("time_from_start has a non-finite value")
    if tt[0] < 0 or np.any(np.diff(tt) <= 0):
        raise TrajectoryRejected("time_from_start must start at 0 or later and increase from point to point")
    Q = np.asarray(q, float)
    for j, name in enumerate(names):
        lo, hi = joint_limits(name)
        bad = (Q[:, j] < lo - LIMIT_TOLERANCE) | (Q[:, j] > hi + LIMIT_TOLERANCE)
        if bad.any():
            i = int(np.argmax(bad))
            raise TrajectoryRejected(f"point {i} puts {name} at {Q[i, j]:.3f} rad, outside its limits [{lo:.3f}, "
                                     f"{hi:.3f}]")
    _check_speed(names, tt, Q, qd, start)


def _check_speed(names, tt: np.ndarray, Q: np.ndarray, qd, start) -> None:
    """Arm joints at most MAX_ARM_SPEED: point to point, from `start` to the first point (START_SLACK allowed at
    once), and in the given velocities."""
    arm = [j for j, n in enumerate(names) if n in K.ARM]
    if not arm:
        return
    steps = np.abs(np.diff(Q[:, arm], axis=0)) / np.diff(tt)[:, None] if len(Q) > 1 else np.zeros((0, len(arm)))
    if start is not None:
        first = np.abs(Q[0, arm] - np.asarray(start, float)[arm]) - START_SLACK
        steps = np.vstack([np.maximum(first, 0) / max(tt[0], 1e-9), steps])
    rows = [] if qd is None else [r for r in qd if len(r)]
    if rows:
        steps = np.vstack([steps, np.abs(np.asarray(rows, float)[:, arm])])
    if steps.size and steps.max() > MAX_ARM_SPEED:
        i, j = np.unravel_index(int(np.argmax(steps)), steps.shape)
        raise TrajectoryRejected(f"{names[arm[j]]} would move at {steps[i, j]:.2f} rad/s; at most {MAX_ARM_SPEED} "
                                 "(a point too far from the one before, or from where the arm is)")


def check_trajectory(traj: Any, known: Sequence[str], start: Optional[Sequence[float]] = None) -> None:
    """A playback Trajectory (names, t, q, qd) checked as a whole: names, then points (`start`: the named joints'
    positions now, in traj.names' order, where the caller knows them)."""
    check_joint_names(traj.names, known)
    check_points(traj.names, np.asarray(traj.t, float), np.asarray(traj.q, float),
                 None if traj.qd is None else np.asarray(traj.qd, float), start=start)


def check_goal_point(p: Sequence[float], cfg: Dict[str, Any], what: str = "the goal") -> np.ndarray:
    """`p` (base frame, m) as an array if the arm may go there; else WorkspaceError naming the rule it breaks:
    inside the keep-out cylinder round the robot's base and column (straight above it included), below the table
    top, or beyond the reach from the shoulder."""
    a = np.asarray(p, float).reshape(-1)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise WorkspaceError(f"{what} must be three finite numbers, got {a.tolist()}", "point")
    r = float(math.hypot(a[0], a[1]))
    keep = float(cfg["keepout_radius"])
    if r < keep:
        raise WorkspaceError(f"{what} ({_fmt(a)}) is inside the robot's keep-out volume: {r * 100:.1f} cm from the "
                             f"base axis, nearer than {keep * 100:.0f} cm", "keep-out")
    floor = -float(cfg["below_table_tolerance"])
    if a[2] < floor:
        raise WorkspaceError(f"{what} ({_fmt(a)}) is {-a[2] * 100:.1f} cm below the table top", "table")
    shoulder = np.array([0.0, 0.0, float(cfg["shoulder_height"])])
    d = float(np.linalg.norm(a - shoulder))
    if d > float(cfg["max_reach"]) or r > float(cfg["max_horizontal_reach"]):
        raise WorkspaceError(f"{what} ({_fmt(a)}) is out of reach: {d * 100:.0f} cm from the shoulder, "
                             f"{r * 100:.0f} cm from the base axis", "reach")
    return a


def _fmt(a: np.ndarray) -> str:
    return ", ".join(f"{v:.3f}" for v in a) + " m in mico_base"
