"""What an executor needs from an arm (the in-process sim arm, or the ROS joint-trajectory action client): joint
readings and blocking trajectory execution with a cancel hook."""
from __future__ import annotations

from typing import Callable, Optional

import numpy as np

from .failures import Stop
from .trajectory import Trajectory

Feedback = Callable[[str], None]  # told each phase's name as it starts
Cancelled = Callable[[], bool]  # True once the action was asked to stop


class ArmInterface:
    """What the executor needs from an arm: joint readings and blocking trajectory execution with a cancel hook."""

    def arm_positions(self) -> np.ndarray:  # 6 arm joints (rad)
        raise NotImplementedError

    def finger_positions(self) -> np.ndarray:  # 2 proximal finger joints (rad)
        raise NotImplementedError

    def tip_positions(self) -> Optional[np.ndarray]:  # 2 finger-tip joints (rad), None if the arm does not report them
        return None

    def execute(self, traj: Trajectory, cancelled: Cancelled) -> Optional[Stop]:
        """Plays `traj` to the end: None when done, else why not (failures.CANCELLED after a cancel stopped the
        arm, a REFUSED, BLOCKED or ARM_FAILED Stop with its message)."""
        raise NotImplementedError
