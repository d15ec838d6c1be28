"""The simulated MICO driver hosted by the world node: /mico/follow_joint_trajectory (control_msgs/
FollowJointTrajectory, as a real driver serves it), /joint_states, shared physics.

It plays the part a real Kinova driver plays: the executor only sees the trajectory action and the joint states.
Physics runs in one thread at physics_hz (wall clock) under the world node's lock, one MicoSim.tick() per step.
"""
from __future__ import annotations

import threading
import time
from typing import Any, Dict

import actionlib
import numpy as np
import rospy
from sensor_msgs.msg import JointState

from .. import config
from ..robot.mico_sim import MicoSim
from ..robot.trajectory import Trajectory
from ..robot.safety import TrajectoryRejected, check_joint_names, check_points
from ..robot.sim_arm import goal_error
from .node_util import publish


class MicoSimDriver:
    """Loads the arm into `world` (a SimWorld) and steps it; every pybullet call happens under `lock`."""

    def __init__(self, world: Any, lock: threading.RLock, world_cfg: Dict[str, Any]):
        from control_msgs.msg import FollowJointTrajectoryAction
        self.cfg = config.load("mico")
        self.world, self.lock = world, lock
        with lock:
            self.sim = MicoSim(world, self.cfg, world_cfg)
            self._cache = (self.sim.positions(), self.sim.velocities(), self.sim.efforts())
        self.pub = rospy.Publisher("joint_states", JointState, queue_size=10)
        self.server = actionlib.SimpleActionServer("mico/follow_joint_trajectory", FollowJointTrajectoryAction,
                                                   execute_cb=self.on_goal, auto_start=False)
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._physics, name="mico_physics", daemon=True)
        self.thread.start()
        self.timer = rospy.Timer(rospy.Duration(1.0 / float(self.cfg["joint_state_hz"])), self._publish_joints)
        self.server.start()
        rospy.on_shutdown(self._stop.set)

    def reset_arm(self) -> None:
        """Brings the arm back to its home pose with finite joint states (called by /sim/reset_scene); a running
        goal ends (aborted: short of its goal). The body id may change."""
        with self.lock:
            self.sim.restore()
            self._cache = (self.sim.positions(), self.sim.velocities(), self.sim.efforts())

    def _physics(self) -> None:
        dt = self.sim.dt
        nxt = time.monotonic()
        while not self._stop.is_set() and not rospy.is_shutdown():
            with self.lock:
                self.sim.tick()
                self.world.step()
                self._cache = (self.sim.positions(), self.sim.velocities(), self.sim.efforts())
            nxt += dt
            delay = nxt - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                time.sleep(0.0002)  # behind: still let the camera thread take the lock between steps
                if delay < -0.5:  # fell behind (e.g. during a render): do not try to catch up
                    nxt = time.monotonic()

    def _publish_joints(self, _event=None) -> None:
        q, qd, eff = self._cache
        publish(self.pub, JointState(header=rospy.Header(stamp=rospy.Time.now()), name=list(self.sim.names),
                                    position=q.tolist(), velocity=qd.tolist(), effort=eff.tolist()))

    @staticmethod
    def to_trajectory(msg) -> Trajectory:
        pts = msg.points
        t = np.array([p.time_from_start.to_sec() for p in pts])
        q = np.array([list(p.positions) for p in pts], float)
        full = pts and all(len(p.velocities) == len(msg.joint_names) for p in pts)
        qd = np.array([list(p.velocities) for p in pts], float) if full else None
        if t[0] > 0:  # start from where the joints are now is the caller's job; hold the first point from t=0
            t = np.r_[0.0, t]
            q = np.vstack([q[:1], q])
            qd = None if qd is None else np.vstack([np.zeros((1, q.shape[1])), qd])
        return Trajectory(list(msg.joint_names), t, q, qd)

    def on_goal(self, goal) -> None:
        from control_msgs.msg import FollowJointTrajectoryResult as R
        jt = goal.trajectory
        res = R()
        try:  # refused before anything moves (robot/safety.py): bad joints, non-finite or out-of-limit points
            check_joint_names(jt.joint_names, self.sim.names)
            check_points(jt.joint_names, [p.time_from_start.to_sec() for p in jt.points],
                         [p.positions for p in jt.points], [p.velocities for p in jt.points],
                         [p.accelerations for p in jt.points])
            traj = self.to_trajectory(jt)
            with self.lock:
                self.sim.follow(traj)
        except TrajectoryRejected as e:
            res.error_code = R.INVALID_JOINTS if e.invalid_joints else R.INVALID_GOAL
            res.error_string = f"trajectory refused: {e}"
            self.server.set_aborted(res, res.error_string)
            return
        settle_until = None
        while not rospy.is_shutdown():
            if self.server.is_preempt_requested():
                with self.lock:
                    self.sim.stop()
                res.error_string = "cancelled: the arm holds its position"
                self.server.set_preempted(res, res.error_string)
                return
            with self.lock:
                busy, now = self.sim.busy, self.sim.time
            if not busy:
                settle_until = settle_until or now + float(self.cfg["settle_time"])
                if now >= settle_until:
                    break
            time.sleep(0.005)
        with self.lock:
            err = goal_error(self.sim, traj, float(self.cfg["goal_tolerance"]))
        if err:
            res.error_code, res.error_string = R.GOAL_TOLERANCE_VIOLATED, err
            self.server.set_aborted(res, err)
        else:
            res.error_code = R.SUCCESSFUL
            self.server.set_succeeded(res)
