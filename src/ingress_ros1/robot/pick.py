"""PickUp: plan the first grasp candidate whose whole motion plans, run it, check the fingers hold something, and
try once more after a fresh look if they closed on nothing."""
from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Tuple

import numpy as np

from . import motion as M
from .arm import Cancelled, Feedback
from .clearance import check_clear
from .estimate import ObjectEstimate
from .failures import Failure, GoalError, OutOfReach, PlanningError, TooLarge, WristFlip, planning_failure
from .goals import ImageTarget, PickGoal, Result
from .grasp import Grasp, candidates
from .hand import finger_gap, held_offset
from .motion import Plan

if TYPE_CHECKING:
    from .executor import Executor

PREGRASP_BATCH = 6  # candidates whose pre-grasp IK is solved together once the first one failed to plan

MISSED = "the fingers closed on nothing: the grasp missed or the object slipped"


def pick_up(ex: "Executor", goal: PickGoal, feedback: Feedback = lambda s: None,
            cancelled: Cancelled = lambda: False) -> Result:
    """Perceive, plan pre-grasp -> approach -> close -> lift, execute; success if the fingers hold something.
    If they closed on nothing and a fresh view is available, the object is looked at again from clear of the view
    and the pick tried once more with the hand opened wider (pick_retry_preshape_margin)."""
    t0 = (time.perf_counter(), time.thread_time())
    feedback("planning")
    est = None
    try:
        est = ex.perceive(goal)
        if ex.held is not None:
            raise GoalError("the hand already holds an object: put it down first")
        g, approach, lift = plan_pick(ex, est)
    except (GoalError, PlanningError) as e:
        return Result(False, str(e), estimate=est, planning_time=time.perf_counter() - t0[0],
                      refused=isinstance(e, (TooLarge, OutOfReach)), planning_cpu_time=time.thread_time() - t0[1],
                      failure=planning_failure(e))
    res = attempt(ex, est, g, approach, lift, t0, feedback, cancelled)
    if res.success or res.failure is not Failure.MISSED or goal.image is None or ex.view is None \
            or not ex.cfg["pick_retry"]:
        return res
    again = retry(ex, goal.image, feedback, cancelled)
    return again if again is not None else res


def plan_pick(ex: "Executor", est: ObjectEstimate, cfg: Optional[Dict[str, Any]] = None) -> Tuple[Grasp, Plan, Plan]:
    """The first grasp candidate (under `cfg`, default ex.cfg) whose whole motion plans: (grasp, approach plan,
    lift plan). OutOfReach if no candidate reaches its pre-grasp, else PlanningError with every candidate's reason."""
    q0 = np.asarray(ex.arm.arm_positions(), float)
    reasons, unreached = [], []  # unreached: IK error of each candidate whose pre-grasp is out of reach (m)
    cands = by_reach(ex, candidates(est, cfg or ex.cfg), q0)
    pres: Dict[int, tuple] = {}
    for k, g in enumerate(cands):
        try:
            R = g.rotation()
            if k not in pres:  # a few candidates at a time; the rest left off when this one's pre-grasp is reached
                pres.update(zip(range(k, len(cands)), pregrasps(ex, cands[k:k + PREGRASP_BATCH], q0)))
            pre, short, pre2 = pres[k]
            if pre.q is None:  # far objects: a shorter straight approach may still be in reach
                if pre2.q is None:
                    unreached.append(min(pre.error, pre2.error))
                    raise PlanningError(f"pre-grasp: {pre.reason}")
                pre, g.pregrasp = pre2, short
            line = approach_line(ex, pre.q, q0, g, R)
            approach = Plan()
            M.transit(ex, approach, "moving to pre-grasp", q0, line[0], g.tcp_floor)
            M.timed(ex, approach, "approaching", line, g.tcp_floor)
            if g.kind in ex.cfg["clearance_grasps"] and est.neighbours is not None:
                check_clear([t for _, t in approach.steps], est.neighbours, float(ex.cfg["link_clearance"]),
                            float(ex.cfg["finger_clearance"]), g.open_angle, g.tip_angle, float(ex.cfg["table_band"]))
            lift = Plan()
            M.timed(ex, lift, "lifting", lift_line(ex, line[-1], g, R), g.tcp_floor)
            ex.held_qs = [line[-1], line[0]]
            return g, approach, lift
        except PlanningError as e:
            reasons.append(f"{g.kind} grasp: {e}")
    if cands and len(unreached) == len(cands):
        c = est.centroid
        raise OutOfReach(f"out of reach: the object is {math.hypot(c[0], c[1]):.2f} m from the arm's base axis and "
                         f"none of the {len(cands)} grasps that can close on it reaches its pre-grasp (the nearest IK "
                         f"answer {1000 * min(unreached):.0f} mm off)")
    raise PlanningError("no reachable grasp (" + "; ".join(reasons) + ")")


def by_reach(ex: "Executor", cands: List[Grasp], q0: np.ndarray) -> List[Grasp]:
    """The candidates whose grasp pose a few batched IK steps reach first, each group in its own order: a scene
    whose preferred grasps are out of reach no longer plans every one of them in full before one that works."""
    if len(cands) < 2:
        return cands
    err = ex.kin.reach_errors([(g.position, g.rotation()) for g in cands], [q0, ex.home] + ex.ik_seeds,
                                int(ex.cfg["reach_iterations"]))
    near = err <= float(ex.cfg["reach_tolerance"])
    return [g for g, ok in zip(cands, near) if ok] + [g for g, ok in zip(cands, near) if not ok]


def pregrasps(ex: "Executor", gs: List[Grasp], q0: np.ndarray) -> List[tuple]:
    """(pre-grasp IK, shorter pre-grasp point, its IK) of the candidates, solved in one batch: IK at each pre-grasp
    from q0, and where that fails at the point short_approach_ratio of the way (None where not needed). Only the
    first candidate's if its pre-grasp is reached (the others may not be needed)."""
    Rs = [g.rotation() for g in gs]
    pres = M.ik_many(ex, [(g.pregrasp, R) for g, R in zip(gs, Rs)], [q0], first=True)
    ratio = float(ex.cfg["short_approach_ratio"])
    miss = [i for i, r in enumerate(pres) if r.q is None]
    shorts = {i: gs[i].position + (gs[i].pregrasp - gs[i].position) * ratio for i in miss}
    again = dict(zip(miss, M.ik_many(ex, [(shorts[i], Rs[i]) for i in miss], [q0])))
    return [(r, shorts.get(i), again.get(i)) for i, r in enumerate(pres)]


def approach_line(ex: "Executor", q_pre: np.ndarray, q0: np.ndarray, g: Grasp, R: np.ndarray) -> List[np.ndarray]:
    """Joints from the pre-grasp down to the grasp. IK walked down from the pre-grasp can land on the other wrist
    branch near the grasp; then the grasp is solved first and the line walked back up from it."""
    try:
        return M.line(ex, q_pre, g.pregrasp, g.position, R, "approach")
    except WristFlip:
        at = M.ik(ex, g.position, R, [q_pre, q0])
        if at.q is None:
            raise
        return M.line(ex, at.q, g.position, g.pregrasp, R, "approach")[::-1]


def lift_line(ex: "Executor", q: np.ndarray, g: Grasp, R: np.ndarray) -> List[np.ndarray]:
    """Joints of the lift: up and back towards the robot, or straight up as high where that line flips the wrist
    (far objects, hand leaning out)."""
    try:
        return M.line(ex, q, g.position, g.lift, R, "lift")
    except WristFlip:
        g.lift = g.position + [0.0, 0.0, float(g.lift[2] - g.position[2])]
        return M.line(ex, q, g.position, g.lift, R, "lift")


def attempt(ex: "Executor", est: ObjectEstimate, g: Grasp, approach: Plan, lift: Plan, t0: tuple, feedback: Feedback,
            cancelled: Cancelled) -> Result:
    """Runs a planned pick (open, approach, close, lift) and checks the fingers hold something; records the hold."""
    res = Result(False, "", g, est, time.perf_counter() - t0[0], approach.duration + lift.duration,
                 approach.baseline + lift.baseline, planning_cpu_time=time.thread_time() - t0[1])
    err = M.run_gripper(ex, False, feedback, cancelled, g.open_angle, g.tip_angle) \
        or M.run(ex, approach, feedback, cancelled) \
        or M.run_gripper(ex, True, feedback, cancelled, g.close_proximal, g.close_tip) \
        or M.run(ex, lift, feedback, cancelled)
    if err:
        res.message, res.failure = err.message, err.kind
        return res
    if not ex.holding(g):
        res.message, res.failure = MISSED, Failure.MISSED
        return res
    ex.held = g
    # where the object's centre is in the hand frame: the grasp point's offset from the estimated centre (a rim
    # grasp holds a plate by its edge) plus how far off-centre the fingers hold it (from their angles, read again
    # when it is put down: a held object can slide between the fingers while the arm moves)
    d = np.array([est.centroid[0], est.centroid[1], g.position[2]]) - g.position
    ex.grasp_offset = g.rotation().T @ d
    ex.held_size = float(max(est.extents[:2]))
    update_held_offset(ex, g)
    res.success, res.message = True, f"picked with a {g.kind} grasp"
    feedback("done")
    return res


def retry(ex: "Executor", image: ImageTarget, feedback: Feedback, cancelled: Cancelled) -> Optional[Result]:
    """The second try after a missed grasp: open, move clear of the view, segment the same box in a fresh depth
    frame, plan with the wider pre-shape and run. None if it cannot be tried (then the first result stands)."""
    try:
        if M.run_gripper(ex, False, feedback, cancelled) or ex.clear_view(feedback, cancelled):
            return None
    except PlanningError:
        return None
    v = ex.view()
    if v is None:
        return None
    # planning: from the fresh frame on, as for the first try (not the moves before it, nor rendering the frame)
    t0 = (time.perf_counter(), time.thread_time())
    try:
        est = ex.perceive(PickGoal(image=ImageTarget(image.box, v.depth, v.K, v.T_base_cam)))
        g, approach, lift = plan_pick(ex, est, dict(ex.cfg, preshape_margin=ex.cfg["pick_retry_preshape_margin"]))
    except (GoalError, PlanningError):
        return None
    feedback("trying again")
    res = attempt(ex, est, g, approach, lift, t0, feedback, cancelled)
    if res.success:
        res.message += " at the second try"
    return res


def update_held_offset(ex: "Executor", g: Grasp) -> None:
    """Where the held object's centre is from the TCP (hand frame), read again from the fingers' angles."""
    ex.held_offset = ex.grasp_offset.copy()
    if ex.cfg["place_in_hand_offset"]:
        f, t = np.asarray(ex.arm.finger_positions(), float), tips(ex, g)
        ex.held_offset[1] += held_offset(f[0], f[1], t[0], t[1])


def tips(ex: "Executor", g: Grasp) -> np.ndarray:
    """The finger-tip angles: read from the arm, else the ones the grasp commanded."""
    t = ex.arm.tip_positions()
    if t is not None:
        return np.asarray(t, float)
    return np.full(2, g.close_tip if g.close_tip is not None else g.tip_angle)


def holding(ex: "Executor", g: Grasp) -> bool:
    """Something is between the fingers if the closing joints stalled short of their targets with a gap left
    between the tips' inner faces (a thin object pushed off-centre may let one finger travel almost to its
    closed angle while the other stops early)."""
    f, t = np.asarray(ex.arm.finger_positions(), float), tips(ex, g)
    prox = float(ex.cfg["finger_closed"]) if g.close_proximal is None else g.close_proximal
    tip = g.tip_angle if g.close_tip is None else g.close_tip
    stall = float(ex.cfg["hold_stall"])
    stalled = np.any(prox - f > stall) or (g.close_tip is not None and np.any(tip - t > stall))
    return bool(stalled) and finger_gap(f[0], f[1], t[0], t[1]) > float(ex.cfg["hold_min_gap"])
