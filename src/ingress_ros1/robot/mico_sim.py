"""The MICO in a SimWorld's pybullet client: position control at physics rate, a 2-finger gripper with real contacts.

`tick()` is called once before every physics step by whoever steps the world (the offline executor or the ROS
driver), so trajectory playback is identical in both.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from ..world.bullet import pb
from . import kinematics as K
from .trajectory import Trajectory


@dataclass
class _Active:
    traj: Trajectory
    idx: List[int]
    elapsed: float = 0.0
    stopping: bool = False


class MicoSim:
    """The arm as a body in `world`'s client, at the configured base pose; holds motor targets between steps."""

    def __init__(self, world: Any, cfg: Dict[str, Any], world_cfg: Dict[str, Any]):
        self.world, self.cfg, self.client = world, cfg, world.client
        self.dt = 1.0 / float(world_cfg["physics_hz"])
        self.base_pose = (world_cfg["robot_base_xyz"],
                          pb.getQuaternionFromEuler([0, 0, float(world_cfg["robot_base_yaw"])]))
        self._load()
        self.target = np.zeros(len(self.names))
        self.target_vel = np.zeros(len(self.names))
        self.active: Optional[_Active] = None
        self.time = 0.0
        self.reset(cfg["home_q"], cfg["finger_open"])

    def _load(self) -> None:
        cfg = self.cfg
        self.body = pb.loadURDF(str(K.URDF), self.base_pose[0], self.base_pose[1], useFixedBase=True,
                                flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=self.client)
        self.joints, self.links = K.link_indices(self.client, self.body)
        self.arm = [self.joints[n] for n in K.ARM]
        self.fingers = [self.joints[n] for n in K.FINGERS]
        self.tips = [self.joints[n] for n in K.TIPS]
        self.names = K.ARM + K.FINGERS + K.TIPS
        self.all = [self.joints[n] for n in self.names]
        self.finger_links = {self.links[n] for n in ("mico_link_finger_1", "mico_link_finger_2",
                                                     "mico_link_finger_tip_1", "mico_link_finger_tip_2")}
        for j in self.finger_links:
            pb.changeDynamics(self.body, j, lateralFriction=float(cfg["finger_friction"]),
                              spinningFriction=float(cfg["finger_spinning_friction"]),
                              physicsClientId=self.client)

    def restore(self) -> None:
        """Brings the arm back whatever it went through: the body is loaded afresh (pybullet keeps hidden NaN motor
        state after a NaN joint state, and the arm then sags under its own weight) and reset to its home pose."""
        self.active = None
        pb.removeBody(self.body, physicsClientId=self.client)
        self._load()
        self.reset(self.cfg["home_q"], self.cfg["finger_open"])

    # ---- state -------------------------------------------------------------------------
    def reset(self, q_arm: Sequence[float], finger: float) -> None:
        """Teleports the joints (scene set-up, or bringing the arm back after a fault; never during a task) and holds
        them there: every joint, its velocity and the motor targets are finite again afterwards."""
        vals = list(q_arm) + [finger] * 2 + [float(self.cfg["tip_angle"])] * 2
        for j, v in zip(self.all, vals):
            pb.resetJointState(self.body, j, float(v), 0.0, physicsClientId=self.client)
        self.time = self.time if math.isfinite(self.time) else 0.0
        self.target = np.array(vals, float)
        self.target_vel[:] = 0
        self.active = None
        self._apply()

    def positions(self) -> np.ndarray:
        """All joint positions in `self.names` order."""
        return np.array([s[0] for s in pb.getJointStates(self.body, self.all, physicsClientId=self.client)])

    def velocities(self) -> np.ndarray:
        return np.array([s[1] for s in pb.getJointStates(self.body, self.all, physicsClientId=self.client)])

    def arm_q(self) -> np.ndarray:
        return self.positions()[:6]

    def efforts(self) -> np.ndarray:
        return np.array([s[3] for s in pb.getJointStates(self.body, self.all, physicsClientId=self.client)])

    def tcp_world(self) -> np.ndarray:
        s = pb.getLinkState(self.body, self.links[K.TCP_LINK], computeForwardKinematics=True,
                            physicsClientId=self.client)
        return np.array(s[4])

    def touching(self, body: int) -> set:
        """Which fingers (1, 2) touch `body`."""
        out = set()
        for c in pb.getContactPoints(self.body, body, physicsClientId=self.client):
            if c[3] in self.finger_links:
                out.add(1 if c[3] in (self.links["mico_link_finger_1"], self.links["mico_link_finger_tip_1"]) else 2)
        return out

    def in_collision_with(self, body: int, exclude_fingers: bool = False) -> bool:
        for c in pb.getContactPoints(self.body, body, physicsClientId=self.client):
            if not (exclude_fingers and c[3] in self.finger_links):
                return True
        return False

    # ---- commands ----------------------------------------------------------------------
    def follow(self, traj: Trajectory) -> None:
        """Starts playing `traj` (replacing any running one); joints it does not name keep their targets. Raises
        safety.TrajectoryRejected (nothing moves) for bad joint names, non-finite or out-of-limit points."""
        from .safety import check_trajectory
        now = self.positions()
        check_trajectory(traj, self.names, [now[self.names.index(n)] if n in self.names else 0.0 for n in traj.names])
        self.active = _Active(traj, [self.names.index(n) for n in traj.names])

    def stop(self) -> None:
        """Cancels the running trajectory: every joint holds where it is now."""
        self.active = None
        q = self.positions()
        self.target[:6] = q[:6]
        self.target_vel[:] = 0

    @property
    def busy(self) -> bool:
        return self.active is not None

    def tick(self) -> None:
        """Advances the running trajectory by one physics step and sets the motor targets; call before
        stepSimulation."""
        a = self.active
        if a is not None:
            a.elapsed += self.dt
            q, qd = a.traj.at(a.elapsed)
            self.target[a.idx] = q
            self.target_vel[a.idx] = qd
            if a.elapsed >= a.traj.duration:
                self.active = None
        self._apply()
        self.time += self.dt

    def _apply(self) -> None:
        c = self.cfg
        pb.setJointMotorControlArray(self.body, self.arm, pb.POSITION_CONTROL, targetPositions=self.target[:6].tolist(),
                                     targetVelocities=self.target_vel[:6].tolist(),
                                     forces=list(map(float, c["arm_force"])),
                                     positionGains=[float(c["position_gain"])] * 6,
                                     velocityGains=[float(c["velocity_gain"])] * 6, physicsClientId=self.client)
        for k, j in enumerate(self.fingers):  # the gripper: force-limited, so it stalls on the object it grips
            pb.setJointMotorControl2(self.body, j, pb.POSITION_CONTROL, targetPosition=float(self.target[6 + k]),
                                     force=float(c["finger_force"]), maxVelocity=float(c["finger_velocity"]),
                                     physicsClientId=self.client)
        pb.setJointMotorControlArray(self.body, self.tips, pb.POSITION_CONTROL,
                                     targetPositions=self.target[8:10].tolist(),
                                     forces=[float(c["finger_force"])] * 2, physicsClientId=self.client)
