"""PutIt: resolve the target, set the held object down on it, and (for a rim grasp) look again and push the object
onto the target if it landed off it."""
from __future__ import annotations

import itertools
import math
import time
from typing import TYPE_CHECKING, List, Optional

import numpy as np

from . import motion as M
from . import pick
from . import timing as TR
from .failures import Failure, PlanningError, Stop, planning_failure
from .arm import Cancelled, Feedback
from .estimate import ObjectEstimate
from .failures import GoalError
from .goals import RELATIONS, PickGoal, PutGoal, Result, finite
from .grasp import Grasp, tilted
from .motion import Plan
from .place_check import find_placed
from .safety import check_goal_point

if TYPE_CHECKING:
    from .executor import Executor

DROPPED = "the object slipped out of the hand on the way to the target: nothing was put down there"
LOWERING = "lowering"  # the plan's phase that sets the object down: the hold is checked before it


def resolve_place(ex: "Executor", goal: PutGoal) -> np.ndarray:
    """The point (base frame) where the held object's bottom centre goes: given, or on / beside an object seen."""
    if goal.image is not None:
        if goal.relation not in RELATIONS:
            raise GoalError(f"unknown relation '{goal.relation}' (known: {', '.join(RELATIONS)})")
        est = ex.perceive(PickGoal(image=goal.image))
        c = est.centroid.copy()
        if goal.relation == "on":
            return np.array([c[0], c[1], est.top])
        half = float(max(est.extents[:2])) / 2 + float(ex.cfg["place_side_gap"])
        d = {"left": (0, 1), "right": (0, -1), "front": (-1, 0), "behind": (1, 0)}[goal.relation]
        return check_goal_point([c[0] + d[0] * half, c[1] + d[1] * half, 0.0], ex.cfg["workspace"],
                                f"the place {goal.relation} of the object")
    if goal.point is None:
        raise GoalError("the goal has neither a point nor a box with depth")
    return check_goal_point(finite(goal.point, 3, "the point"), ex.cfg["workspace"], "the point")


def put_it(ex: "Executor", goal: PutGoal, feedback: Feedback = lambda s: None,
           cancelled: Cancelled = lambda: False) -> Result:
    """Move above the target, check the hold, lower until the held object is just above the surface, open, retreat
    up; an object held by its rim is then looked at again and pushed onto the target if it landed off it
    (check_placement). Lost before the lowering it has slipped out on the way; lost during it, it is placed."""
    t0 = time.perf_counter()
    feedback("planning")
    try:
        target = resolve_place(ex, goal)
        if ex.held is None:
            raise GoalError("the hand holds nothing to put down")
        g = ex.held
        pick.update_held_offset(ex, g)
        z = target[2] + g.position[2] + float(ex.cfg["place_clearance"])
        q0 = np.asarray(ex.arm.arm_positions(), float)
        plan, reasons = None, []
        short = float(ex.cfg["short_approach_ratio"])
        rots = place_rotations(ex, g, target)
        rigid = [(R, k, ex.held_offset, False) for k in (1.0, short, short * short) for R in rots]
        tries = rigid
        if g.kind == "rim" and ex.cfg["rim_hangs"]:
            # two fingers on a thin rim hold no torque: the object hangs with its centre of mass under them; set
            # it down with that point over the target, coming down from high enough that it hangs clear of the
            # table (where that is out of reach, as if it were held rigidly)
            hanging = ex.held_offset - ex.grasp_offset
            tries = [(R, 1.0, hanging, True) for R in rots] + rigid
        for R, k, held, hangs in tries:
            try:
                plan = Plan()
                # the object's centre sits `held` from the TCP (hand frame): move the TCP so that the centre lands
                # on the target
                off = R @ held
                p = np.array([target[0] - off[0], target[1] - off[1], z])
                above = p - R[:, 2] * float(ex.cfg["pregrasp_height"]) * k  # back along the approach, as when picking
                if hangs:
                    above = p + [0, 0, max(float(ex.cfg["pregrasp_height"]),
                                           ex.held_size + float(ex.cfg["rim_hang_clearance"]))]
                if g.kind == "side":
                    above = p - R[:, 2] * float(ex.cfg["side_standoff"]) * k + [0, 0, 0.03]
                r = M.ik(ex, above, R, [q0] + ex.held_qs)
                if r.q is None:
                    raise PlanningError(f"above the target: {r.reason}")
                M.transit(ex, plan, "moving above the target", q0, r.q, g.tcp_floor)
                line = M.line(ex, r.q, above, p, R, LOWERING)
                M.timed(ex, plan, LOWERING, line, g.tcp_floor)
                retreat = Plan()
                # back out the way the hand came down (a side grasp: up and back)
                away = p + [0, 0, float(ex.cfg["pregrasp_height"])] - R[:, 2] * 0.05 if g.kind == "side" else above
                M.timed(ex, retreat, "retreating", M.line(ex, line[-1], p, away, R, "retreat"), g.tcp_floor)
                break
            except PlanningError as e:
                plan = None
                reasons.append(str(e))
        if plan is None:
            raise PlanningError("the target cannot be reached (" + "; ".join(reasons) + ")")
    except (GoalError, PlanningError) as e:
        return Result(False, str(e), planning_time=time.perf_counter() - t0, failure=planning_failure(e))
    res = Result(False, "", g, None, time.perf_counter() - t0, plan.duration + retreat.duration,
                 plan.baseline + retreat.baseline, target)
    k = next(i for i, (phase, _) in enumerate(plan.steps) if phase == LOWERING)  # every plan above has one
    err = M.run(ex, Plan(plan.steps[:k]), feedback, cancelled)
    dropped = not err and not ex.holding(g)  # it slipped out on the way: opening the hand would place nothing
    let_go = False
    if not err and not dropped:
        err = M.run(ex, Plan(plan.steps[k:]), feedback, cancelled)
        # held over the target, out of the fingers on the way down onto it (pregrasp_height): it is down at the
        # target, as if let go
        let_go = not err and not ex.holding(g)
    if dropped:
        ex.held = None
    elif not err:
        err = M.run_gripper(ex, False, feedback, cancelled, None, g.tip_angle)
        if not err:
            ex.held = None
            err = M.run(ex, retreat, feedback, cancelled)
    looks = g.kind in ex.cfg["place_check_grasps"] and ex.view is not None
    if not err and looks:
        # a dropped plate lies on the table somewhere near: the check may still find it and push it there
        err = check_placement(ex, res, target, ex.held_size, feedback, cancelled)
    if not err and dropped and not (res.place_errors and res.place_errors[-1] <= float(ex.cfg["place_tolerance"])):
        err = Stop(Failure.SLIPPED, DROPPED + res.message)
    if err:
        res.message, res.failure = err.message, err.kind
        return res
    res.success = True
    seen = (f" (seen {100 * res.place_errors[-1]:.1f} cm from the target after {res.pushes} "
            f"push{'es' if res.pushes != 1 else ''})") if res.place_errors else ""
    unseen = "" if looks else "; where it lies is not checked"
    res.message = ("placed after it slipped out of the hand on the way" if dropped else
                   f"placed (it left the fingers as it was set down{unseen})" if let_go else "placed") + seen + \
        res.message
    feedback("done")
    return res


def place_rotations(ex: "Executor", g: Grasp, target: np.ndarray) -> List[np.ndarray]:
    """Hand orientations to try for setting the object down: the grasp's turned about the vertical (side: radial)."""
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


def check_placement(ex: "Executor", res: Result, target: np.ndarray, size: float, feedback: Feedback,
                    cancelled: Cancelled) -> Optional[Stop]:
    """Moves the arm out of the view and finds the object just put down (width `size`) in a fresh depth frame;
    while it is more than place_tolerance off (at most place_pushes times), pushes it straight onto the target
    with the closed hand. A plate hanging from its rim lands 2-17 cm short; pushing it along the table is
    accurate to a few millimetres. Returns a Stop only for a cancel or a shutdown; what it could not do (plan or
    finish a move, see the object) is noted in res.message and the placement stands."""
    c = ex.cfg
    stopped = False
    for k in range(int(c["place_pushes"]) + 1):
        try:
            err = ex.clear_view(feedback, cancelled)
        except PlanningError as e:
            res.message = f"; not checked: cannot move out of the view: {e}"
            return None
        if err is not None and err.ends_action:
            return err
        if err:  # the object is down already: a blocked move away only ends the check
            res.message = f"; not checked: moving out of the view was stopped: {err}"
            return None
        feedback("checking the placement")
        v = ex.view()
        est = find_placed(v.depth, v.K, np.asarray(v.T_base_cam, float), target, size, c,
                          ex.robot_segments()) if v is not None else None
        if est is None:
            res.message = "; not checked: " + ("no depth frame came" if v is None
                                               else "the object was not seen near the target")
            return None
        res.place_errors.append(float(np.hypot(*(np.asarray(target[:2], float) - est.centroid[:2]))))
        if res.place_errors[-1] <= float(c["place_tolerance"]) or k == int(c["place_pushes"]) or stopped:
            return None
        try:
            push = plan_push(ex, est, target)
        except PlanningError as e:
            res.message = f"; cannot push it onto the target: {e}"
            return None
        err = M.run_gripper(ex, True, feedback, cancelled) or M.run(ex, push, feedback, cancelled)
        if err is not None and err.ends_action:
            return err
        if err:  # blocked (another object in the way): the placement stands; look once more and stop
            res.message = f"; a push was stopped: {err}"
            stopped = True
        else:
            res.pushes += 1
    return None


def plan_push(ex: "Executor", est: ObjectEstimate, target: np.ndarray) -> Plan:
    """Closed hand, pointing down, lowered beside the object's wall on the side away from the target, then moved
    straight along the table until the object's centre is at the target, slowly (push_speed_scale), then up.
    Where that start is out of reach (the object landed beyond the target), the hand comes down inside the
    object (a plate's flat middle) and moves its far wall instead."""
    c = ex.cfg
    ctr, goal = np.asarray(est.centroid[:2], float), np.asarray(target[:2], float)
    u = (goal - ctr) / max(float(np.hypot(*(goal - ctr))), 1e-9)
    r = float(max(est.extents[:2])) / 2
    tip, reach = float(c["push_tip_height"]), float(c["push_tip_length"])
    wall = float(c["push_inside_wall_ratio"]) * r  # the inner wall where the fingertips meet it
    lines = [(ctr - u * (r + float(c["push_standoff"])), goal - u * (r + float(c["push_contact"]))),
             (ctr, goal + u * (wall - float(c["push_contact"])))]
    down, radial = np.array([0.0, 0.0, -1.0]), np.r_[ctr / max(float(np.hypot(*ctr)), 1e-9), 0.0]
    slow = TR.Limits(ex.lim.vel * float(c["push_speed_scale"]), ex.lim.acc * float(c["push_speed_scale"]))
    q0 = np.asarray(ex.arm.arm_positions(), float)
    reasons = []
    across = np.array([-u[1], u[0], 0.0])  # the fingers lie across the push, so that both touch the wall
    for (a, b), tilt, height, y in itertools.product(lines, c["top_tilts"], c["push_descent_heights"],
                                                     (across, -across)):
        approach = tilted(down, y, radial, float(tilt))  # far objects: the hand leans away from the robot
        R = np.stack([np.cross(y, approach), y, approach], axis=1)
        start, end = np.r_[a, tip] - approach * reach, np.r_[b, tip] - approach * reach
        z = float(start[2]) - 1e-3  # the TCP floor of these segments
        try:
            plan = Plan()
            above = start + [0.0, 0.0, float(height)]
            r1 = M.ik(ex, above, R, [q0])
            if r1.q is None:
                raise PlanningError(f"above the push start: {r1.reason}")
            M.transit(ex, plan, "moving to push", q0, r1.q)
            lower = M.line(ex, r1.q, above, start, R, "lowering to push")
            M.timed(ex, plan, "lowering to push", lower, z)
            line = M.line(ex, lower[-1], start, end, R, "pushing")
            M.timed(ex, plan, "pushing", line, z, slow)
            up = M.line(ex, line[-1], end, end + [0.0, 0.0, float(height)], R, "retreat")
            M.timed(ex, plan, "retreating", up, z)
            return plan
        except PlanningError as e:
            reasons.append(str(e))
    raise PlanningError("; ".join(dict.fromkeys(reasons)))
