"""What the executor sees of an object: the estimate from a box in a depth frame (or a given point and size), with
the robot's own links cut out of the view."""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, List

import numpy as np

from .estimate import ObjectEstimate, estimate
from .failures import GoalError
from .goals import PickGoal, finite
from .round_footprint import complete_round
from .safety import check_goal_point
from .segmentation import segment_with_surroundings

if TYPE_CHECKING:
    from .executor import Executor


def perceive(ex: "Executor", goal: PickGoal) -> ObjectEstimate:
    """The object of a goal: segmented from the box in its depth frame, or the given point, extents and yaw."""
    if goal.image is not None:
        im = goal.image
        T = finite(np.asarray(im.T_base_cam, float).ravel(), 16, "camera pose").reshape(4, 4)
        pts, around = segment_with_surroundings(im.depth, im.K, im.box, T, ex.cfg, ex.robot_segments(),
                                                int(ex.cfg["neighbour_window_px"]))
        est = estimate(pts, int(ex.cfg["extent_trim_points"]), float(ex.cfg["rect_axes_ratio"]))
        if ex.cfg["round_completion"]:
            est = complete_round(pts, est, T[:2, 3], ex.cfg) or est
        est.neighbours = around
        check_goal_point(est.centroid, ex.cfg["workspace"], "the object seen in the box")
        return est
    if goal.point is None:
        raise GoalError("the goal has neither a box with depth nor a 3-D point")
    p = check_goal_point(finite(goal.point, 3, "the point"), ex.cfg["workspace"], "the point")
    ext = finite(goal.extents, 3, "the extents")
    if np.any(ext <= 0):
        raise GoalError(f"the extents must be positive, got {list(map(float, ext))}")
    if not math.isfinite(goal.yaw):
        raise GoalError("the yaw is NaN")
    ext = np.sort(ext[:2])[::-1].tolist() + [float(ext[2])]
    return ObjectEstimate(np.array([p[0], p[1], ext[2] / 2]), np.array(ext), float(goal.yaw), float(ext[2]))


def robot_segments(ex: "Executor") -> List[tuple]:
    """The arm's links as 3-D segments at its current joints (to cut the robot out of the depth points)."""
    q = np.asarray(ex.arm.arm_positions(), float)
    names = ["mico_base", "mico_link_1", "mico_link_2", "mico_link_3", "mico_link_4", "mico_link_5",
             "mico_link_6", "mico_end_effector", "mico_tcp"]
    pts = [np.zeros(3)] + [ex.kin.fk(q, n)[:3, 3] for n in names[1:]]
    return list(zip(pts[:-1], pts[1:]))
