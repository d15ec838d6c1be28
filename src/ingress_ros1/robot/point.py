"""PointAt: the hand at a safe height above and behind the target, its approach axis aimed at it."""
from __future__ import annotations

import time
from typing import TYPE_CHECKING

import numpy as np

from . import motion as M
from .arm import Cancelled, Feedback
from .failures import GoalError, PlanningError, planning_failure
from .goals import PickGoal, PointGoal, Result, finite
from .motion import Plan
from .safety import check_goal_point

if TYPE_CHECKING:
    from .executor import Executor


def point_at(ex: "Executor", goal: PointGoal, feedback: Feedback = lambda s: None,
             cancelled: Cancelled = lambda: False) -> Result:
    """Move the hand to a safe height above and behind the target, its approach axis aimed at the target."""
    t0 = time.perf_counter()
    feedback("planning")
    try:
        if goal.image is not None:
            est = ex.perceive(PickGoal(image=goal.image))
            target = np.array([est.centroid[0], est.centroid[1], est.top])
        elif goal.point is not None:
            target = check_goal_point(finite(goal.point, 3, "the point"), ex.cfg["workspace"], "the point")
        else:
            raise GoalError("the goal has neither a point nor a box with depth")
        radial = np.array([target[0], target[1], 0.0])
        radial /= max(np.linalg.norm(radial), 1e-9)
        hand = target - radial * float(ex.cfg["point_offset"]) + [0, 0, float(ex.cfg["point_height"])]
        z = (target - hand) / np.linalg.norm(target - hand)
        y = np.cross(z, radial)
        y /= np.linalg.norm(y)
        R = np.stack([np.cross(y, z), y, z], axis=1)
        q0 = np.asarray(ex.arm.arm_positions(), float)
        r = M.ik(ex, hand, R, [q0])
        if r.q is None:
            raise PlanningError(f"cannot point there: {r.reason}")
        plan = Plan()
        M.transit(ex, plan, "moving to point", q0, r.q)
    except (GoalError, PlanningError) as e:
        return Result(False, str(e), planning_time=time.perf_counter() - t0, failure=planning_failure(e))
    res = Result(False, "", None, None, time.perf_counter() - t0, plan.duration, plan.baseline, target)
    err = M.run(ex, plan, feedback, cancelled)
    if err:
        res.message, res.failure = err.message, err.kind
        return res
    res.success, res.message = True, "pointing"
    feedback("done")
    return res
