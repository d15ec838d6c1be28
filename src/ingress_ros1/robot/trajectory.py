"""The arm-independent trajectory type: joint positions (and velocities) at times, as FollowJointTrajectory carries.

Its own module so that executors, drivers and the safety checks share it without importing a simulator or toppra.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

import numpy as np


@dataclass
class Trajectory:
    """Joint positions (and velocities) at times from the start; what FollowJointTrajectory carries."""
    names: List[str]
    t: np.ndarray    # (N,) seconds from start, increasing, t[0] = 0
    q: np.ndarray    # (N, J)
    qd: Optional[np.ndarray] = None  # (N, J)

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def at(self, time: float) -> "tuple[np.ndarray, np.ndarray]":
        """Linearly interpolated position and velocity at `time` (clamped to the ends; velocity 0 after the end)."""
        if time >= self.t[-1]:
            return self.q[-1], np.zeros(self.q.shape[1])
        i = int(np.searchsorted(self.t, time, side="right")) - 1
        i = max(0, min(i, len(self.t) - 2))
        a = (time - self.t[i]) / max(self.t[i + 1] - self.t[i], 1e-9)
        q = self.q[i] + a * (self.q[i + 1] - self.q[i])
        if self.qd is not None:
            qd = self.qd[i] + a * (self.qd[i + 1] - self.qd[i])
        else:
            qd = (self.q[i + 1] - self.q[i]) / max(self.t[i + 1] - self.t[i], 1e-9)
        return q, qd
