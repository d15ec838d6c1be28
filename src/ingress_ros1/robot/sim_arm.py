"""The executor's arm in-process: plays trajectories on a MicoSim by stepping its world (offline CLI, tests, bench)."""
from __future__ import annotations

from typing import Any, Dict, Optional

import numpy as np

from .arm import ArmInterface, Cancelled
from .mico_sim import MicoSim
from .trajectory import Trajectory
from .failures import CANCELLED, Failure, Stop
from .safety import TrajectoryRejected


class SimArm(ArmInterface):
    """Steps `world` itself: one MicoSim.tick() before each physics step, checking the cancel hook every step."""

    def __init__(self, sim: MicoSim, world: Any, cfg: Dict[str, Any]):
        self.sim, self.world, self.cfg = sim, world, cfg

    def arm_positions(self) -> np.ndarray:
        return self.sim.arm_q()

    def finger_positions(self) -> np.ndarray:
        return self.sim.positions()[6:8]

    def tip_positions(self) -> np.ndarray:
        return self.sim.positions()[8:10]

    def step(self, seconds: float, cancelled: Cancelled = lambda: False) -> bool:
        """Runs the physics for `seconds` of sim time; False if cancelled on the way (the arm is then stopped)."""
        for _ in range(int(round(seconds / self.sim.dt))):
            if cancelled():
                self.sim.stop()
                return False
            self.sim.tick()
            self.world.step()
        return True

    def execute(self, traj: Trajectory, cancelled: Cancelled) -> Optional[Stop]:
        try:
            self.sim.follow(traj)
        except TrajectoryRejected as e:
            return Stop(Failure.REFUSED, f"trajectory refused: {e}")
        while self.sim.busy:
            if cancelled():
                self.sim.stop()
                self.step(float(self.cfg["stop_time"]))
                return CANCELLED
            self.sim.tick()
            self.world.step()
        if not self.step(float(self.cfg["settle_time"]), cancelled):
            self.step(float(self.cfg["stop_time"]))
            return CANCELLED
        err = goal_error(self.sim, traj, float(self.cfg["goal_tolerance"]))
        return Stop(Failure.BLOCKED, err) if err else None


def goal_error(sim: MicoSim, traj: Trajectory, tol: float) -> str:
    """"" if the arm joints of `traj` ended within `tol` of its last point (fingers may stall on an object)."""
    q = sim.positions()
    for k, name in enumerate(traj.names):
        if name.startswith("mico_joint_finger"):
            continue
        err = abs(q[sim.names.index(name)] - traj.q[-1, k])
        if err > tol:
            return f"{name} stopped {err:.3f} rad short of the goal: the arm is blocked"
    return ""
