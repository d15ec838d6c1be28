"""PickUp / PutIt / PointAt as plain Python: perceive, plan every segment (IK, toppra, checks), then execute.

ROS-free: the arm is anything with `ArmInterface`'s methods (the in-process sim arm, or the joint-trajectory
action client in ingress_ros1.ros). Every plan is complete and checked before the arm moves. The Executor holds
the arm's state (what it holds, how, the tips' last angle); the steps live in motion, perception, pick, place
and point.
"""
from __future__ import annotations

from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np

from . import kinematics as K
from . import motion
from . import perception
from . import pick
from . import place
from . import point
from . import timing as TR
from .arm import ArmInterface, Cancelled, Feedback
from .estimate import ObjectEstimate
from .goals import ImageTarget, PickGoal, PointGoal, PutGoal, Result
from .grasp import Grasp
from .motion import Plan

View = Callable[[], Optional[ImageTarget]]  # a fresh depth frame (box unused), or None if none came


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
        self.ik_seeds = [np.asarray(q, float) for q in cfg["ik_seeds"]]
        self.tip = float(cfg["tip_angle"])  # finger-tip angle last commanded (the arm interface reports proximals only)

    # ---- the three actions --------------------------------------------------------------
    def pick_up(self, goal: PickGoal, feedback: Feedback = lambda s: None,
                cancelled: Cancelled = lambda: False) -> Result:
        return pick.pick_up(self, goal, feedback, cancelled)

    def put_it(self, goal: PutGoal, feedback: Feedback = lambda s: None,
               cancelled: Cancelled = lambda: False) -> Result:
        return place.put_it(self, goal, feedback, cancelled)

    def point_at(self, goal: PointGoal, feedback: Feedback = lambda s: None,
                 cancelled: Cancelled = lambda: False) -> Result:
        return point.point_at(self, goal, feedback, cancelled)

    # ---- steps the actions share (called through the executor, so that tests can replace them) ------------------
    def perceive(self, goal: PickGoal) -> ObjectEstimate:
        return perception.perceive(self, goal)

    def robot_segments(self) -> List[tuple]:
        return perception.robot_segments(self)

    def plan_pick(self, est: ObjectEstimate, cfg: Optional[Dict[str, Any]] = None) -> Tuple[Grasp, Plan, Plan]:
        return pick.plan_pick(self, est, cfg)

    def holding(self, g: Grasp) -> bool:
        return pick.holding(self, g)

    def clear_view(self, feedback: Feedback, cancelled: Cancelled) -> str:
        return motion.clear_view(self, feedback, cancelled)
