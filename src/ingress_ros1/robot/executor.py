"""PickUp / PutIt / PointAt as plain Python: perceive, plan every segment (IK, toppra, checks), then execute.

ROS-free: the arm is anything with `ArmInterface`'s methods (the in-process sim arm, or the joint-trajectory
action client in ingress_ros1.ros). Every plan is complete and checked before the arm moves.
"""
from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
from scipy.spatial.transform import Rotation

from . import kinematics as K
from . import timing as TR
from . import urdf_gen as U
from .estimate import ObjectEstimate, estimate
from .failures import GoalError, TooLarge
from .grasp import Grasp, candidates, tilted
from .hand import finger_gap, held_offset
from .segmentation import segment_with_surroundings
from .place_check import find_placed
from .round_footprint import complete_round
from .safety import check_goal_point
from .trajectory import Trajectory
from ..geometry import Intrinsics

Feedback = Callable[[str], None]
View = Callable[[], Optional["ImageTarget"]]  # a fresh depth frame (box unused), or None if none came
Cancelled = Callable[[], bool]
RELATIONS = ("on", "left", "right", "front", "behind")
MISSED = "the fingers closed on nothing: the grasp missed or the object slipped"
DROPPED = "the object slipped out of the hand on the way to the target: nothing was put down there"


class ArmInterface:
    """What the executor needs from an arm: joint readings and blocking trajectory execution with a cancel hook."""

    def arm_positions(self) -> np.ndarray:  # 6 arm joints (rad)
        raise NotImplementedError

    def finger_positions(self) -> np.ndarray:  # 2 proximal finger joints (rad)
        raise NotImplementedError

    def tip_positions(self) -> Optional[np.ndarray]:  # 2 finger-tip joints (rad), None if the arm does not report them
        return None

    def execute(self, traj: Trajectory, cancelled: Cancelled) -> str:
        """Plays `traj` to the end: "" when done, "cancelled" after a cancel stopped the arm, else an error."""
        raise NotImplementedError


@dataclass
class ImageTarget:
    """An object seen in an image: its box, the depth frame it came from, intrinsics, and the camera pose in base."""
    box: Sequence[float]
    depth: np.ndarray
    K: Intrinsics
    T_base_cam: np.ndarray  # 4x4


@dataclass
class PickGoal:
    """Either `image` (box + depth), or `point` (object centre, base frame) with `extents` (dx, dy, dz) and `yaw`."""
    image: Optional[ImageTarget] = None
    point: Optional[Sequence[float]] = None
    extents: Optional[Sequence[float]] = None
    yaw: float = 0.0


@dataclass
class PutGoal:
    """Either `point` (where the held object's bottom centre goes, base frame) or `image` + `relation` to it."""
    point: Optional[Sequence[float]] = None
    image: Optional[ImageTarget] = None
    relation: str = "on"  # on | left | right | front | behind, in the robot's base frame (left = +y)


@dataclass
class PointGoal:
    point: Optional[Sequence[float]] = None
    image: Optional[ImageTarget] = None


@dataclass
class Result:
    """Outcome of an action: success, a message saying why not, the grasp used, and timing figures."""
    success: bool
    message: str
    grasp: Optional[Grasp] = None
    estimate: Optional[ObjectEstimate] = None
    planning_time: float = 0.0     # wall seconds spent planning
    trajectory_time: float = 0.0   # total timed duration of the arm trajectories (s)
    baseline_time: float = 0.0     # the same paths at the untimed constant baseline speed (s)
    target: Optional[np.ndarray] = None  # PutIt / PointAt: the resolved target (base frame)
    place_errors: List[float] = field(default_factory=list)  # PutIt's placement check: seen distance to the target per look (m)
    pushes: int = 0  # PutIt's placement check: pushes made to bring the object onto the target
    refused: bool = False  # PickUp: the object is too large for the hand (TooLarge), so nothing was tried
    planning_cpu_time: float = 0.0  # PickUp: CPU seconds of this thread spent planning (wall time less other load)


@dataclass
class _Plan:
    steps: List[Tuple[str, Trajectory]] = field(default_factory=list)  # (phase, trajectory)
    baseline: float = 0.0

    @property
    def duration(self) -> float:
        return sum(t.duration for _, t in self.steps)


def _finite(v: Optional[Sequence[float]], n: int, what: str) -> np.ndarray:
    if v is None or len(v) != n:
        raise GoalError(f"{what} must have {n} numbers")
    a = np.asarray(v, float)
    if not np.all(np.isfinite(a)):
        raise GoalError(f"{what} has a NaN or infinite value: {list(map(float, a))}")
    return a


class Executor:
    """Plans and runs the three arm actions on `arm`; `kin` is the planning model (created if not given); `view`
    gives a fresh depth frame for PutIt's placement check (None: no check)."""

    def __init__(self, arm: ArmInterface, cfg: Dict[str, Any], kin: Optional[K.Kinematics] = None,
                 view: Optional[View] = None):
        self.arm, self.cfg, self.view = arm, cfg, view
        self.kin = kin or K.Kinematics(int(cfg["ik_iterations"]), float(cfg["ik_tolerance"]), int(cfg["ik_restarts"]))
        self.lim = TR.Limits.from_cfg(cfg)
        self.held: Optional[Grasp] = None
        self.held_offset = np.zeros(3)  # held object's centre from the TCP in the hand frame (m)
        self.grasp_offset = np.zeros(3)  # ... the part of it that is the grasp point's offset from the estimated centre
        self.held_size = 0.0  # the held object's largest footprint extent (m)
        self.held_qs: List[np.ndarray] = []  # the pick's pre-grasp and grasp joints: IK seeds for putting it down
        self.home = np.asarray(cfg["home_q"], float)
        self.ik_seeds = [np.asarray(q, float) for q in cfg.get("ik_seeds", [])]
        self.tip = float(cfg["tip_angle"])  # finger-tip angle last commanded (the arm interface reports proximals only)

    # ---- perception -------------------------------------------------------------------
    def perceive(self, goal: PickGoal) -> ObjectEstimate:
        if goal.image is not None:
            im = goal.image
            T = _finite(np.asarray(im.T_base_cam, float).ravel(), 16, "camera pose").reshape(4, 4)
            pts, around = segment_with_surroundings(im.depth, im.K, im.box, T, self.cfg, self.robot_segments(),
                                                    int(self.cfg["neighbour_window_px"]))
            est = estimate(pts, int(self.cfg["extent_trim_points"]), float(self.cfg["rect_axes_ratio"]))
            if self.cfg.get("round_completion", True):
                est = complete_round(pts, est, T[:2, 3], self.cfg) or est
            est.neighbours = around
            check_goal_point(est.centroid, self.cfg["workspace"], "the object seen in the box")
            return est
        if goal.point is None:
            raise GoalError("the goal has neither a box with depth nor a 3-D point")
        p = check_goal_point(_finite(goal.point, 3, "the point"), self.cfg["workspace"], "the point")
        ext = _finite(goal.extents, 3, "the extents")
        if np.any(ext <= 0):
            raise GoalError(f"the extents must be positive, got {list(map(float, ext))}")
        if not math.isfinite(goal.yaw):
            raise GoalError("the yaw is NaN")
        ext = np.sort(ext[:2])[::-1].tolist() + [float(ext[2])]
        return ObjectEstimate(np.array([p[0], p[1], ext[2] / 2]), np.array(ext), float(goal.yaw), float(ext[2]))

    def robot_segments(self) -> List[tuple]:
        """The arm's links as 3-D segments at its current joints (to cut the robot out of the depth points)."""
        q = np.asarray(self.arm.arm_positions(), float)
        names = ["mico_base", "mico_link_1", "mico_link_2", "mico_link_3", "mico_link_4", "mico_link_5",
                 "mico_link_6", "mico_end_effector", "mico_tcp"]
        pts = [np.zeros(3)] + [self.kin.fk(q, n)[:3, 3] for n in names[1:]]
        return list(zip(pts[:-1], pts[1:]))

    # ---- planning helpers -------------------------------------------------------------
    def _ik(self, pos: np.ndarray, R: np.ndarray, seeds: Sequence[np.ndarray]) -> K.IKResult:
        return self.kin.ik(pos, Rotation.from_matrix(R).as_quat(), list(seeds) + [self.home] + self.ik_seeds)

    def _line(self, q0: np.ndarray, p0: np.ndarray, p1: np.ndarray, R: np.ndarray, what: str) -> List[np.ndarray]:
        """Joint waypoints moving the TCP on the straight line p0 -> p1 at fixed orientation, each seeded by the last."""
        qs, q = [q0], q0
        n = int(self.cfg["cartesian_steps"])
        for i in range(1, n + 1):
            r = self.kin.ik(p0 + (p1 - p0) * i / n, Rotation.from_matrix(R).as_quat(), [q])
            if r.q is None:
                raise TR.PlanningError(f"{what}: {r.reason}")
            if np.max(np.abs(r.q - q)) > 0.6:
                raise TR.WristFlip(f"{what}: the straight line passes a wrist flip")
            qs.append(r.q)
            q = r.q
        return qs

    def _timed(self, plan: _Plan, phase: str, waypoints: List[np.ndarray], floor: Optional[float] = None,
               lim: Optional[TR.Limits] = None) -> np.ndarray:
        wp = np.asarray(waypoints)
        traj = TR.plan(wp, lim or self.lim, self.cfg, self.kin, floor)
        plan.steps.append((phase, traj))
        plan.baseline += TR.constant_speed_duration(wp, float(self.cfg["baseline_speed"]))
        return wp[-1]

    def _transit(self, plan: _Plan, phase: str, q0: np.ndarray, q1: np.ndarray, floor: Optional[float] = None) -> np.ndarray:
        """A joint-space move q0 -> q1; if that would sweep too near the table, go up to the safe height first."""
        try:
            return self._timed(plan, phase, [q0, q1], floor)
        except TR.PlanningError as e:
            if "table" not in str(e) and "fingertips" not in str(e):
                raise
        T0, T1 = self.kin.fk(q0), self.kin.fk(q1)
        safe = float(self.cfg["safe_height"])
        up0 = T0[:3, 3].copy()
        up0[2] = max(up0[2], safe)
        up1 = T1[:3, 3].copy()
        up1[2] = max(up1[2], safe)
        wp = self._line(q0, T0[:3, 3], up0, T0[:3, :3], f"{phase} (rising to a safe height)") if up0[2] > T0[2, 3] + 1e-3 else [q0]
        r = self._ik(up1, T1[:3, :3], [q1, wp[-1]])
        if r.q is None:
            raise TR.PlanningError(f"{phase}: {r.reason}")
        self._timed(plan, phase, wp, floor)
        self._timed(plan, phase, [wp[-1], r.q], floor)
        down = self._line(r.q, up1, T1[:3, 3], T1[:3, :3], phase) if up1[2] > T1[2, 3] + 1e-3 else [r.q]
        return self._timed(plan, phase, down, floor)

    def _gripper(self, close: bool, open_angle: Optional[float] = None, tip: Optional[float] = None) -> Trajectory:
        """Proximal fingers to closed (or `open_angle`) / open (or `open_angle`), tips from their last commanded angle
        to `tip`."""
        c = self.cfg
        now = np.r_[np.asarray(self.arm.finger_positions(), float), [self.tip] * 2]
        # a finger resting on its stop reads a little past it (-0.003 rad): the trajectory starts inside the limits
        now = np.clip(now, 0.0, [U.FINGER_MAX, U.FINGER_MAX, U.TIP_MAX, U.TIP_MAX])
        tip = self.tip if tip is None else float(tip)
        goal = float(c["finger_closed"] if close else c["finger_open"]) if open_angle is None else float(open_angle)
        goal = np.array([goal, goal, tip, tip])
        T = float(c["close_time"])
        ts = np.linspace(0, T, 11)
        ramp = np.clip(ts / max(float(np.max(np.abs(goal - now))) / float(c["finger_velocity"]), 1e-3), 0, 1)
        q = np.stack([now + (goal - now) * a for a in ramp])
        self.tip = tip
        return Trajectory(list(K.FINGERS) + list(K.TIPS), ts, q)

    def _run(self, plan: _Plan, feedback: Feedback, cancelled: Cancelled) -> str:
        for phase, traj in plan.steps:
            feedback(phase)
            err = self.arm.execute(traj, cancelled)
            if err:
                return err
        return ""

    def _run_gripper(self, close: bool, feedback: Feedback, cancelled: Cancelled, open_angle: Optional[float] = None,
                     tip: Optional[float] = None) -> str:
        feedback("closing" if close else "opening")
        return self.arm.execute(self._gripper(close, open_angle, tip), cancelled)

    # ---- actions ----------------------------------------------------------------------
    def plan_pick(self, est: ObjectEstimate, cfg: Optional[Dict[str, Any]] = None) -> Tuple[Grasp, _Plan, _Plan]:
        """The first grasp candidate (under `cfg`, default self.cfg) whose whole motion plans: (grasp, approach plan,
        lift plan)."""
        q0 = np.asarray(self.arm.arm_positions(), float)
        reasons = []
        for g in self._by_reach(candidates(est, cfg or self.cfg), q0):
            try:
                R = g.rotation()
                pre = self._ik(g.pregrasp, R, [q0])
                if pre.q is None:  # far objects: a shorter straight approach may still be in reach
                    short = g.position + (g.pregrasp - g.position) * float(self.cfg["short_approach_ratio"])
                    pre2 = self._ik(short, R, [q0])
                    if pre2.q is None:
                        raise TR.PlanningError(f"pre-grasp: {pre.reason}")
                    pre, g.pregrasp = pre2, short
                line = self._approach_line(pre.q, q0, g, R)
                approach = _Plan()
                self._transit(approach, "moving to pre-grasp", q0, line[0], g.tcp_floor)
                self._timed(approach, "approaching", line, g.tcp_floor)
                lift = _Plan()
                self._timed(lift, "lifting", self._lift_line(line[-1], g, R), g.tcp_floor)
                self.held_qs = [line[-1], line[0]]
                return g, approach, lift
            except TR.PlanningError as e:
                reasons.append(f"{g.kind} grasp: {e}")
        raise TR.PlanningError("no reachable grasp (" + "; ".join(reasons) + ")")

    def _by_reach(self, cands: List[Grasp], q0: np.ndarray) -> List[Grasp]:
        """The candidates whose grasp pose a few batched IK steps reach first, each group in its own order: a scene
        whose preferred grasps are out of reach no longer plans every one of them in full before one that works."""
        if len(cands) < 2:
            return cands
        err = self.kin.reach_errors([(g.position, g.rotation()) for g in cands], [q0, self.home] + self.ik_seeds,
                                    int(self.cfg["reach_iterations"]))
        near = err <= float(self.cfg["reach_tolerance"])
        return [g for g, ok in zip(cands, near) if ok] + [g for g, ok in zip(cands, near) if not ok]

    def _approach_line(self, q_pre: np.ndarray, q0: np.ndarray, g: Grasp, R: np.ndarray) -> List[np.ndarray]:
        """Joints from the pre-grasp down to the grasp. IK walked down from the pre-grasp can land on the other wrist
        branch near the grasp; then the grasp is solved first and the line walked back up from it."""
        try:
            return self._line(q_pre, g.pregrasp, g.position, R, "approach")
        except TR.WristFlip:
            at = self._ik(g.position, R, [q_pre, q0])
            if at.q is None:
                raise
            return self._line(at.q, g.position, g.pregrasp, R, "approach")[::-1]

    def _lift_line(self, q: np.ndarray, g: Grasp, R: np.ndarray) -> List[np.ndarray]:
        """Joints of the lift: up and back towards the robot, or straight up as high where that line flips the wrist
        (far objects, hand leaning out)."""
        try:
            return self._line(q, g.position, g.lift, R, "lift")
        except TR.WristFlip:
            g.lift = g.position + [0.0, 0.0, float(g.lift[2] - g.position[2])]
            return self._line(q, g.position, g.lift, R, "lift")

    def pick_up(self, goal: PickGoal, feedback: Feedback = lambda s: None, cancelled: Cancelled = lambda: False) -> Result:
        """Perceive, plan pre-grasp -> approach -> close -> lift, execute; success if the fingers hold something.
        If they closed on nothing and a fresh view is available, the object is looked at again from clear of the view
        and the pick tried once more with the hand opened wider (pick_retry_preshape_margin)."""
        t0 = (time.perf_counter(), time.thread_time())
        feedback("planning")
        est = None
        try:
            est = self.perceive(goal)
            if self.held is not None:
                raise GoalError("the hand already holds an object: put it down first")
            g, approach, lift = self.plan_pick(est)
        except (GoalError, TR.PlanningError) as e:
            return Result(False, str(e), estimate=est, planning_time=time.perf_counter() - t0[0],
                          refused=isinstance(e, TooLarge), planning_cpu_time=time.thread_time() - t0[1])
        res = self._attempt(est, g, approach, lift, t0, feedback, cancelled)
        if res.success or not res.message.startswith(MISSED) or goal.image is None or self.view is None \
                or not self.cfg["pick_retry"]:
            return res
        again = self._retry(goal.image, feedback, cancelled)
        return again if again is not None else res

    def _attempt(self, est: ObjectEstimate, g: Grasp, approach: _Plan, lift: _Plan, t0: tuple, feedback: Feedback,
                 cancelled: Cancelled) -> Result:
        res = Result(False, "", g, est, time.perf_counter() - t0[0], approach.duration + lift.duration,
                     approach.baseline + lift.baseline, planning_cpu_time=time.thread_time() - t0[1])
        err = self._run_gripper(False, feedback, cancelled, g.open_angle, g.tip_angle) or self._run(approach, feedback, cancelled) \
            or self._run_gripper(True, feedback, cancelled, g.close_proximal, g.close_tip) or self._run(lift, feedback, cancelled)
        if err:
            res.message = err
            return res
        if not self.holding(g):
            res.message = MISSED
            return res
        self.held = g
        # where the object's centre is in the hand frame: the grasp point's offset from the estimated centre (a rim
        # grasp holds a plate by its edge) plus how far off-centre the fingers hold it (from their angles, read again
        # when it is put down: a held object can slide between the fingers while the arm moves)
        d = np.array([est.centroid[0], est.centroid[1], g.position[2]]) - g.position
        self.grasp_offset = g.rotation().T @ d
        self.held_size = float(max(est.extents[:2]))
        self._update_held_offset(g)
        res.success, res.message = True, f"picked with a {g.kind} grasp"
        feedback("done")
        return res

    def _retry(self, image: ImageTarget, feedback: Feedback, cancelled: Cancelled) -> Optional[Result]:
        """The second try after a missed grasp: open, move clear of the view, segment the same box in a fresh depth
        frame, plan with the wider pre-shape and run. None if it cannot be tried (then the first result stands)."""
        try:
            if self._run_gripper(False, feedback, cancelled) or self._clear_view(feedback, cancelled):
                return None
        except TR.PlanningError:
            return None
        t0 = (time.perf_counter(), time.thread_time())  # planning: from the fresh look on (not the moves before it)
        v = self.view()
        if v is None:
            return None
        try:
            est = self.perceive(PickGoal(image=ImageTarget(image.box, v.depth, v.K, v.T_base_cam)))
            g, approach, lift = self.plan_pick(est, dict(self.cfg, preshape_margin=self.cfg["pick_retry_preshape_margin"]))
        except (GoalError, TR.PlanningError):
            return None
        feedback("trying again")
        res = self._attempt(est, g, approach, lift, t0, feedback, cancelled)
        if res.success:
            res.message += " at the second try"
        return res

    def _update_held_offset(self, g: Grasp) -> None:
        self.held_offset = self.grasp_offset.copy()
        if self.cfg.get("place_in_hand_offset", True):
            f, t = np.asarray(self.arm.finger_positions(), float), self._tips(g)
            self.held_offset[1] += held_offset(f[0], f[1], t[0], t[1])

    def _tips(self, g: Grasp) -> np.ndarray:
        t = self.arm.tip_positions()
        return np.asarray(t, float) if t is not None else np.full(2, g.close_tip if g.close_tip is not None else g.tip_angle)

    def holding(self, g: Grasp) -> bool:
        """Something is between the fingers if the closing joints stalled short of their targets with a gap left
        between the tips' inner faces (a thin object pushed off-centre may let one finger travel almost to its
        closed angle while the other stops early)."""
        f, t = np.asarray(self.arm.finger_positions(), float), self._tips(g)
        prox = float(self.cfg["finger_closed"]) if g.close_proximal is None else g.close_proximal
        tip = g.tip_angle if g.close_tip is None else g.close_tip
        stall = float(self.cfg["hold_stall"])
        stalled = np.any(prox - f > stall) or (g.close_tip is not None and np.any(tip - t > stall))
        return bool(stalled) and finger_gap(f[0], f[1], t[0], t[1]) > float(self.cfg["hold_min_gap"])

    def resolve_place(self, goal: PutGoal) -> np.ndarray:
        if goal.image is not None:
            if goal.relation not in RELATIONS:
                raise GoalError(f"unknown relation '{goal.relation}' (known: {', '.join(RELATIONS)})")
            est = self.perceive(PickGoal(image=goal.image))
            c = est.centroid.copy()
            if goal.relation == "on":
                return np.array([c[0], c[1], est.top])
            half = float(max(est.extents[:2])) / 2 + float(self.cfg["place_side_gap"])
            d = {"left": (0, 1), "right": (0, -1), "front": (-1, 0), "behind": (1, 0)}[goal.relation]
            return check_goal_point([c[0] + d[0] * half, c[1] + d[1] * half, 0.0], self.cfg["workspace"],
                                    f"the place {goal.relation} of the object")
        if goal.point is None:
            raise GoalError("the goal has neither a point nor a box with depth")
        return check_goal_point(_finite(goal.point, 3, "the point"), self.cfg["workspace"], "the point")

    def put_it(self, goal: PutGoal, feedback: Feedback = lambda s: None, cancelled: Cancelled = lambda: False) -> Result:
        """Move above the target, lower until the held object is just above the surface, open, retreat up; an object
        held by its rim is then looked at again and pushed onto the target if it landed off it (check_placement)."""
        t0 = time.perf_counter()
        feedback("planning")
        try:
            target = self.resolve_place(goal)
            if self.held is None:
                raise GoalError("the hand holds nothing to put down")
            g = self.held
            self._update_held_offset(g)
            z = target[2] + g.position[2] + float(self.cfg["place_clearance"])
            q0 = np.asarray(self.arm.arm_positions(), float)
            plan, reasons = None, []
            short = float(self.cfg["short_approach_ratio"])
            rots = self._place_rotations(g, target)
            rigid = [(R, k, self.held_offset, False) for k in (1.0, short, short * short) for R in rots]
            tries = rigid
            if g.kind == "rim" and self.cfg.get("rim_hangs", True):
                # two fingers on a thin rim hold no torque: the object hangs with its centre of mass under them; set
                # it down with that point over the target, coming down from high enough that it hangs clear of the
                # table (where that is out of reach, as if it were held rigidly)
                hanging = self.held_offset - self.grasp_offset
                tries = [(R, 1.0, hanging, True) for R in rots] + rigid
            for R, k, held, hangs in tries:
                try:
                    plan = _Plan()
                    # the object's centre sits `held` from the TCP (hand frame): move the TCP so that the centre lands on the target
                    off = R @ held
                    p = np.array([target[0] - off[0], target[1] - off[1], z])
                    above = p - R[:, 2] * float(self.cfg["pregrasp_height"]) * k  # back along the approach, as when picking
                    if hangs:
                        above = p + [0, 0, max(float(self.cfg["pregrasp_height"]), self.held_size + float(self.cfg["rim_hang_clearance"]))]
                    if g.kind == "side":
                        above = p - R[:, 2] * float(self.cfg["side_standoff"]) * k + [0, 0, 0.03]
                    r = self._ik(above, R, [q0] + self.held_qs)
                    if r.q is None:
                        raise TR.PlanningError(f"above the target: {r.reason}")
                    self._transit(plan, "moving above the target", q0, r.q, g.tcp_floor)
                    line = self._line(r.q, above, p, R, "lowering")
                    self._timed(plan, "lowering", line, g.tcp_floor)
                    retreat = _Plan()
                    # back out the way the hand came down (a side grasp: up and back)
                    away = p + [0, 0, float(self.cfg["pregrasp_height"])] - R[:, 2] * 0.05 if g.kind == "side" else above
                    self._timed(retreat, "retreating", self._line(line[-1], p, away, R, "retreat"), g.tcp_floor)
                    break
                except TR.PlanningError as e:
                    plan = None
                    reasons.append(str(e))
            if plan is None:
                raise TR.PlanningError("the target cannot be reached (" + "; ".join(reasons) + ")")
        except (GoalError, TR.PlanningError) as e:
            return Result(False, str(e), planning_time=time.perf_counter() - t0)
        res = Result(False, "", g, None, time.perf_counter() - t0, plan.duration + retreat.duration,
                     plan.baseline + retreat.baseline, target)
        err = self._run(plan, feedback, cancelled)
        dropped = not err and not self.holding(g)  # it slipped out on the way: opening the hand would place nothing
        if dropped:
            self.held = None
        elif not err:
            err = self._run_gripper(False, feedback, cancelled, None, g.tip_angle)
            if not err:
                self.held = None
                err = self._run(retreat, feedback, cancelled)
        if not err and g.kind in self.cfg["place_check_grasps"] and self.view is not None:
            # a dropped plate lies on the table somewhere near: the check may still find it and push it there
            err = self.check_placement(res, target, self.held_size, feedback, cancelled)
        if not err and dropped and not (res.place_errors and res.place_errors[-1] <= float(self.cfg["place_tolerance"])):
            err = DROPPED + res.message
        if err:
            res.message = err
            return res
        res.success = True
        seen = (f" (seen {100 * res.place_errors[-1]:.1f} cm from the target after {res.pushes} "
                f"push{'es' if res.pushes != 1 else ''})") if res.place_errors else ""
        res.message = ("placed after it slipped out of the hand on the way" if dropped else "placed") + seen + res.message
        feedback("done")
        return res

    def _clear_view(self, feedback: Feedback, cancelled: Cancelled) -> str:
        """Moves the arm to its home pose, out of the camera's view (nothing to do if it is there); returns the arm's
        error. Raises PlanningError if that move cannot be planned."""
        q = np.asarray(self.arm.arm_positions(), float)
        if np.max(np.abs(q - self.home)) <= 1e-3:
            return ""
        clear = _Plan()
        self._transit(clear, "clearing the view", q, self.home)
        return self._run(clear, feedback, cancelled)

    # ---- placement check ----------------------------------------------------------------
    def check_placement(self, res: Result, target: np.ndarray, size: float, feedback: Feedback,
                        cancelled: Cancelled) -> str:
        """Moves the arm out of the view and finds the object just put down (width `size`) in a fresh depth frame;
        while it is more than place_tolerance off (at most place_pushes times), pushes it straight onto the target
        with the closed hand. A plate hanging from its rim lands 2-17 cm short; pushing it along the table is
        accurate to a few millimetres. Returns an error only if it was cancelled; what it could not do (plan or
        finish a move, see the object) is noted in res.message and the placement stands."""
        c = self.cfg
        stopped = False
        for k in range(int(c["place_pushes"]) + 1):
            try:
                err = self._clear_view(feedback, cancelled)
            except TR.PlanningError as e:
                res.message = f"; not checked: cannot move out of the view: {e}"
                return ""
            if err in ("cancelled", "shutting down"):
                return err
            if err:  # the object is down already: a blocked move away only ends the check
                res.message = f"; not checked: moving out of the view was stopped: {err}"
                return ""
            feedback("checking the placement")
            v = self.view()
            est = find_placed(v.depth, v.K, np.asarray(v.T_base_cam, float), target, size, c,
                              self.robot_segments()) if v is not None else None
            if est is None:
                res.message = "; not checked: " + ("no depth frame came" if v is None else "the object was not seen near the target")
                return ""
            res.place_errors.append(float(np.hypot(*(np.asarray(target[:2], float) - est.centroid[:2]))))
            if res.place_errors[-1] <= float(c["place_tolerance"]) or k == int(c["place_pushes"]) or stopped:
                return ""
            try:
                push = self.plan_push(est, target)
            except TR.PlanningError as e:
                res.message = f"; cannot push it onto the target: {e}"
                return ""
            err = self._run_gripper(True, feedback, cancelled) or self._run(push, feedback, cancelled)
            if err in ("cancelled", "shutting down"):
                return err
            if err:  # blocked (another object in the way): the placement stands; look once more and stop
                res.message = f"; a push was stopped: {err}"
                stopped = True
            else:
                res.pushes += 1
        return ""

    def plan_push(self, est: ObjectEstimate, target: np.ndarray) -> _Plan:
        """Closed hand, pointing down, lowered beside the object's wall on the side away from the target, then moved
        straight along the table until the object's centre is at the target, slowly (push_speed_scale), then up.
        Where that start is out of reach (the object landed beyond the target), the hand comes down inside the
        object (a plate's flat middle) and moves its far wall instead."""
        c = self.cfg
        ctr, goal = np.asarray(est.centroid[:2], float), np.asarray(target[:2], float)
        u = (goal - ctr) / max(float(np.hypot(*(goal - ctr))), 1e-9)
        r = float(max(est.extents[:2])) / 2
        tip, reach = float(c["push_tip_height"]), float(c["push_tip_length"])
        wall = float(c["push_inside_wall_ratio"]) * r  # the inner wall where the fingertips meet it
        lines = [(ctr - u * (r + float(c["push_standoff"])), goal - u * (r + float(c["push_contact"]))),
                 (ctr, goal + u * (wall - float(c["push_contact"])))]
        down, radial = np.array([0.0, 0.0, -1.0]), np.r_[ctr / max(float(np.hypot(*ctr)), 1e-9), 0.0]
        slow = TR.Limits(self.lim.vel * float(c["push_speed_scale"]), self.lim.acc * float(c["push_speed_scale"]))
        q0 = np.asarray(self.arm.arm_positions(), float)
        reasons = []
        across = np.array([-u[1], u[0], 0.0])  # the fingers lie across the push, so that both touch the wall
        for (a, b), tilt, height, y in itertools.product(lines, c["top_tilts"], c["push_descent_heights"], (across, -across)):
            approach = tilted(down, y, radial, float(tilt))  # far objects: the hand leans away from the robot
            R = np.stack([np.cross(y, approach), y, approach], axis=1)
            start, end = np.r_[a, tip] - approach * reach, np.r_[b, tip] - approach * reach
            z = float(start[2]) - 1e-3  # the TCP floor of these segments
            try:
                plan = _Plan()
                above = start + [0.0, 0.0, float(height)]
                r1 = self._ik(above, R, [q0])
                if r1.q is None:
                    raise TR.PlanningError(f"above the push start: {r1.reason}")
                self._transit(plan, "moving to push", q0, r1.q)
                lower = self._line(r1.q, above, start, R, "lowering to push")
                self._timed(plan, "lowering to push", lower, z)
                line = self._line(lower[-1], start, end, R, "pushing")
                self._timed(plan, "pushing", line, z, slow)
                up = self._line(line[-1], end, end + [0.0, 0.0, float(height)], R, "retreat")
                self._timed(plan, "retreating", up, z)
                return plan
            except TR.PlanningError as e:
                reasons.append(str(e))
        raise TR.PlanningError("; ".join(dict.fromkeys(reasons)))

    def _place_rotations(self, g: Grasp, target: np.ndarray) -> List[np.ndarray]:
        if g.kind == "side":
            radial = np.array([target[0], target[1], 0.0])
            radial /= max(np.linalg.norm(radial), 1e-9)
            y = np.array([-radial[1], radial[0], 0.0])
            return [np.stack([np.cross(y, radial), y, radial], axis=1)]
        R = g.rotation()  # the object stays upright only if the hand keeps its tilt: turn it about the vertical only
        out = []
        for a in (0.0, math.pi, math.pi / 6, -math.pi / 6, 5 * math.pi / 6, -5 * math.pi / 6, math.pi / 3, -math.pi / 3):
            c, s_ = math.cos(a), math.sin(a)
            out.append(np.array([[c, -s_, 0.0], [s_, c, 0.0], [0.0, 0.0, 1.0]]) @ R)
        return out

    def point_at(self, goal: PointGoal, feedback: Feedback = lambda s: None, cancelled: Cancelled = lambda: False) -> Result:
        """Move the hand to a safe height above and behind the target, its approach axis aimed at the target."""
        t0 = time.perf_counter()
        feedback("planning")
        try:
            if goal.image is not None:
                est = self.perceive(PickGoal(image=goal.image))
                target = np.array([est.centroid[0], est.centroid[1], est.top])
            elif goal.point is not None:
                target = check_goal_point(_finite(goal.point, 3, "the point"), self.cfg["workspace"], "the point")
            else:
                raise GoalError("the goal has neither a point nor a box with depth")
            radial = np.array([target[0], target[1], 0.0])
            radial /= max(np.linalg.norm(radial), 1e-9)
            hand = target - radial * float(self.cfg["point_offset"]) + [0, 0, float(self.cfg["point_height"])]
            z = (target - hand) / np.linalg.norm(target - hand)
            y = np.cross(z, radial)
            y /= np.linalg.norm(y)
            R = np.stack([np.cross(y, z), y, z], axis=1)
            q0 = np.asarray(self.arm.arm_positions(), float)
            r = self._ik(hand, R, [q0])
            if r.q is None:
                raise TR.PlanningError(f"cannot point there: {r.reason}")
            plan = _Plan()
            self._transit(plan, "moving to point", q0, r.q)
        except (GoalError, TR.PlanningError) as e:
            return Result(False, str(e), planning_time=time.perf_counter() - t0)
        res = Result(False, "", None, None, time.perf_counter() - t0, plan.duration, plan.baseline, target)
        err = self._run(plan, feedback, cancelled)
        if err:
            res.message = err
            return res
        res.success, res.message = True, "pointing"
        feedback("done")
        return res
