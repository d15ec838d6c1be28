"""The goals of the three arm actions (PickUp, PutIt, PointAt) and their result, as plain data."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional, Sequence

import numpy as np

from ..geometry import Intrinsics
from .estimate import ObjectEstimate
from .failures import Failure, GoalError
from .grasp import Grasp

RELATIONS = ("on", "left", "right", "front", "behind")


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
    """Outcome of an action: success, a message saying why not (and its kind), the grasp used, timing figures."""
    success: bool
    message: str
    grasp: Optional[Grasp] = None
    estimate: Optional[ObjectEstimate] = None
    planning_time: float = 0.0     # wall seconds spent planning
    trajectory_time: float = 0.0   # total timed duration of the arm trajectories (s)
    baseline_time: float = 0.0     # the same paths at the untimed constant baseline speed (s)
    target: Optional[np.ndarray] = None  # PutIt / PointAt: the resolved target (base frame)
    # PutIt's placement check: seen distance to the target per look (m)
    place_errors: List[float] = field(default_factory=list)
    pushes: int = 0  # PutIt's placement check: pushes made to bring the object onto the target
    refused: bool = False  # PickUp: too large for the hand (TooLarge) or out of reach (OutOfReach): nothing was tried
    planning_cpu_time: float = 0.0  # PickUp: CPU seconds of this thread spent planning (wall time less other load)
    failure: Optional[Failure] = None  # what kind of failure ended it (None on success); `message` says it in words


def finite(v: Optional[Sequence[float]], n: int, what: str) -> np.ndarray:
    """`v` as an array of `n` finite numbers, or GoalError naming `what`."""
    if v is None or len(v) != n:
        raise GoalError(f"{what} must have {n} numbers")
    a = np.asarray(v, float)
    if not np.all(np.isfinite(a)):
        raise GoalError(f"{what} has a NaN or infinite value: {list(map(float, a))}")
    return a
