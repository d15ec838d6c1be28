"""The executor's motion steps: IK with its seeds, straight Cartesian lines, timed joint moves that rise to a safe
height when a direct one would sweep the table, gripper trajectories, and running a plan on the arm."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, List, Optional, Sequence, Tuple

import numpy as np
from scipy.spatial.transform import Rotation

from . import kinematics as K
from . import timing as TR
from . import urdf_gen as U
from .arm import Cancelled, Feedback
from .failures import BlockedByTable, PlanningError, Stop, WristFlip
from .trajectory import Trajectory

if TYPE_CHECKING:
    from .executor import Executor


@dataclass
class Plan:
    """Trajectories to run one after another, each with the phase name its feedback gives, and the baseline time."""
    steps: List[Tuple[str, Trajectory]] = field(default_factory=list)  # (phase, trajectory)
    baseline: float = 0.0

    @property
    def duration(self) -> float:
        return sum(t.duration for _, t in self.steps)


def ik(ex: "Executor", pos: np.ndarray, R: np.ndarray, seeds: Sequence[np.ndarray]) -> K.IKResult:
    """IK for the TCP at `pos` turned `R`, from `seeds`, then the home pose and the configured seeds."""
    return ex.kin.ik(pos, Rotation.from_matrix(R).as_quat(), list(seeds) + [ex.home] + ex.ik_seeds)


def ik_many(ex: "Executor", targets: Sequence[Tuple[np.ndarray, np.ndarray]], seeds: Sequence[np.ndarray],
            first: bool = False) -> List[K.IKResult]:
    """`ik` of each (position, rotation) target, the targets solved in one batch (the same answers); `first`: only
    the first target's answer if it is reached (Kinematics.ik_many)."""
    return ex.kin.ik_many([(p, Rotation.from_matrix(R).as_quat()) for p, R in targets],
                          list(seeds) + [ex.home] + ex.ik_seeds, first)


def line(ex: "Executor", q0: np.ndarray, p0: np.ndarray, p1: np.ndarray, R: np.ndarray, what: str) -> List[np.ndarray]:
    """Joint waypoints moving the TCP on the straight line p0 -> p1 at fixed orientation, each seeded by the last."""
    qs, q = [q0], q0
    n = int(ex.cfg["cartesian_steps"])
    quat = Rotation.from_matrix(R).as_quat()
    for i in range(1, n + 1):
        r = ex.kin.ik(p0 + (p1 - p0) * i / n, quat, [q])
        if r.q is None:
            raise PlanningError(f"{what}: {r.reason}")
        if np.max(np.abs(r.q - q)) > 0.6:
            raise WristFlip(f"{what}: the straight line passes a wrist flip")
        qs.append(r.q)
        q = r.q
    return qs


def timed(ex: "Executor", plan: Plan, phase: str, waypoints: List[np.ndarray], floor: Optional[float] = None,
          lim: Optional[TR.Limits] = None) -> np.ndarray:
    """Times and checks the path through `waypoints`, appends it to `plan` as `phase`; its last point."""
    wp = np.asarray(waypoints)
    traj = TR.plan(wp, lim or ex.lim, ex.cfg, ex.kin, floor)
    plan.steps.append((phase, traj))
    plan.baseline += TR.constant_speed_duration(wp, float(ex.cfg["baseline_speed"]))
    return wp[-1]


def transit(ex: "Executor", plan: Plan, phase: str, q0: np.ndarray, q1: np.ndarray,
            floor: Optional[float] = None) -> np.ndarray:
    """A joint-space move q0 -> q1; if that would sweep too near the table, go up to the safe height first."""
    try:
        return timed(ex, plan, phase, [q0, q1], floor)
    except BlockedByTable:
        pass
    T0, T1 = ex.kin.fk(q0), ex.kin.fk(q1)
    safe = float(ex.cfg["safe_height"])
    up0 = T0[:3, 3].copy()
    up0[2] = max(up0[2], safe)
    up1 = T1[:3, 3].copy()
    up1[2] = max(up1[2], safe)
    rising = up0[2] > T0[2, 3] + 1e-3
    wp = line(ex, q0, T0[:3, 3], up0, T0[:3, :3], f"{phase} (rising to a safe height)") if rising else [q0]
    r = ik(ex, up1, T1[:3, :3], [q1, wp[-1]])
    if r.q is None:
        raise PlanningError(f"{phase}: {r.reason}")
    timed(ex, plan, phase, wp, floor)
    timed(ex, plan, phase, [wp[-1], r.q], floor)
    down = line(ex, r.q, up1, T1[:3, 3], T1[:3, :3], phase) if up1[2] > T1[2, 3] + 1e-3 else [r.q]
    return timed(ex, plan, phase, down, floor)


def gripper(ex: "Executor", close: bool, open_angle: Optional[float] = None, tip: Optional[float] = None) -> Trajectory:
    """Proximal fingers to closed (or `open_angle`) / open (or `open_angle`), tips from their last commanded angle
    to `tip`."""
    c = ex.cfg
    now = np.r_[np.asarray(ex.arm.finger_positions(), float), [ex.tip] * 2]
    # a finger resting on its stop reads a little past it (-0.003 rad): the trajectory starts inside the limits
    now = np.clip(now, 0.0, [U.FINGER_MAX, U.FINGER_MAX, U.TIP_MAX, U.TIP_MAX])
    tip = ex.tip if tip is None else float(tip)
    goal = float(c["finger_closed"] if close else c["finger_open"]) if open_angle is None else float(open_angle)
    goal = np.array([goal, goal, tip, tip])
    T = float(c["close_time"])
    ts = np.linspace(0, T, 11)
    ramp = np.clip(ts / max(float(np.max(np.abs(goal - now))) / float(c["finger_velocity"]), 1e-3), 0, 1)
    q = np.stack([now + (goal - now) * a for a in ramp])
    ex.tip = tip
    return Trajectory(list(K.FINGERS) + list(K.TIPS), ts, q)


def run(ex: "Executor", plan: Plan, feedback: Feedback, cancelled: Cancelled) -> Optional[Stop]:
    """Plays the plan's steps on the arm, telling `feedback` each phase; the first Stop of the arm, or None."""
    for phase, traj in plan.steps:
        feedback(phase)
        err = ex.arm.execute(traj, cancelled)
        if err:
            return err
    return None


def run_gripper(ex: "Executor", close: bool, feedback: Feedback, cancelled: Cancelled,
                open_angle: Optional[float] = None, tip: Optional[float] = None) -> Optional[Stop]:
    """Closes (or opens) the hand on the arm: the arm's Stop, or None."""
    feedback("closing" if close else "opening")
    return ex.arm.execute(gripper(ex, close, open_angle, tip), cancelled)


def clear_view(ex: "Executor", feedback: Feedback, cancelled: Cancelled) -> Optional[Stop]:
    """Moves the arm to its home pose, out of the camera's view (nothing to do if it is there); returns the arm's
    Stop, or None. Raises PlanningError if that move cannot be planned."""
    q = np.asarray(ex.arm.arm_positions(), float)
    if np.max(np.abs(q - ex.home)) <= 1e-3:
        return None
    clear = Plan()
    transit(ex, clear, "clearing the view", q, ex.home)
    return run(ex, clear, feedback, cancelled)
