"""mico_executor node: actionlib servers /mico/pick_up, /mico/put_it, /mico/point_at over the core Executor.

The arm is reached only through /mico/follow_joint_trajectory (control_msgs/FollowJointTrajectory) and /joint_states
(hardware-agnostic); camera poses come from tf2 (frame mico_base <- the depth image's frame). PutIt's placement
check looks at the live depth stream (view_depth_topic, view_info_topic in config/mico.yaml).
"""
from __future__ import annotations

import threading
import time
from typing import Optional

import actionlib
import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PointStamped, PoseStamped
from sensor_msgs.msg import CameraInfo, Image, JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from ..errors import InputError
from ..robot import kinematics as K
from ..robot.arm import ArmInterface
from ..robot.executor import Executor
from ..robot.goals import ImageTarget, PickGoal, PointGoal, PutGoal, Result
from ..robot.failures import CANCELLED, SHUTTING_DOWN, Failure, GoalError, Stop
from ..robot.trajectory import Trajectory
from ..robot.safety import TrajectoryRejected, check_trajectory
from .image_msgs import depth_from_msg, intrinsics_from_msg
from .node_util import Latest, node_config, run_node
from .tf_frames import matrix_from_transform

BASE = "mico_base"


class RosArm(ArmInterface):
    """The arm behind a control_msgs/FollowJointTrajectory action, with joint readings from /joint_states.

    `names` maps the executor's joint names (K.ARM, K.FINGERS, K.TIPS) to the driver's ("" = the driver has no such
    joint: left out of trajectories); finger trajectories go to `gripper_action` when it is given."""

    def __init__(self, action: str, gripper_action: str = "", names: Optional[dict] = None):
        from control_msgs.msg import FollowJointTrajectoryAction
        self._q: dict = {}
        self._lock = threading.Lock()
        self.names = {n: n for n in K.ARM + K.FINGERS + K.TIPS}
        self.names.update(names or {})
        self._ours = {d: n for n, d in self.names.items() if d}
        self.joint_states = rospy.resolve_name("joint_states")
        rospy.Subscriber("joint_states", JointState, self._on_joints, queue_size=5)
        self.action = rospy.resolve_name(action)
        self.client = actionlib.SimpleActionClient(action, FollowJointTrajectoryAction)
        self.gripper_action = rospy.resolve_name(gripper_action) if gripper_action else ""
        self.gripper = (actionlib.SimpleActionClient(gripper_action, FollowJointTrajectoryAction) if gripper_action
                        else self.client)

    def missing(self, timeout: float) -> str:
        """Waits up to `timeout` for the action server(s) and a joint reading of every arm and finger joint; what is
        still missing then, as a phrase ("" once everything is there)."""
        end = time.monotonic() + timeout
        for name, c in ((self.action, self.client), (self.gripper_action, self.gripper)):
            if name and not c.wait_for_server(rospy.Duration(max(0.01, end - time.monotonic()))):
                return f"no control_msgs/FollowJointTrajectory action server at {name}"
        while not rospy.is_shutdown():
            with self._lock:
                absent = [self.names[n] for n in K.ARM + K.FINGERS if n not in self._q]
            if not absent:
                return ""
            if time.monotonic() > end:
                return f"no reading of {', '.join(absent)} on {self.joint_states}"
            time.sleep(0.05)
        return "shutting down"

    def _on_joints(self, msg: JointState) -> None:
        with self._lock:
            self._q.update((self._ours[n], q) for n, q in zip(msg.name, msg.position) if n in self._ours)

    def _read(self, names) -> np.ndarray:
        with self._lock:
            return np.array([self._q[n] for n in names])

    def arm_positions(self) -> np.ndarray:
        return self._read(K.ARM)

    def finger_positions(self) -> np.ndarray:
        return self._read(K.FINGERS)

    def tip_positions(self):
        with self._lock:
            return np.array([self._q[n] for n in K.TIPS]) if all(n in self._q for n in K.TIPS) else None

    def execute(self, traj: Trajectory, cancelled) -> Optional[Stop]:
        from control_msgs.msg import FollowJointTrajectoryGoal, FollowJointTrajectoryResult as R
        try:  # the same refusals as the simulated driver's, before the real driver sees it
            check_trajectory(traj, K.ARM + K.FINGERS + K.TIPS)
        except TrajectoryRejected as e:
            return Stop(Failure.REFUSED, f"trajectory refused: {e}")
        keep = [i for i, n in enumerate(traj.names) if self.names.get(n, n)]
        jt = JointTrajectory(joint_names=[self.names.get(traj.names[i], traj.names[i]) for i in keep])
        for i, t in enumerate(traj.t):
            p = JointTrajectoryPoint(positions=traj.q[i, keep].tolist(), time_from_start=rospy.Duration(float(t)))
            if traj.qd is not None:
                p.velocities = traj.qd[i, keep].tolist()
            jt.points.append(p)
        client = self.client if any(n in K.ARM for n in traj.names) else self.gripper
        client.send_goal(FollowJointTrajectoryGoal(trajectory=jt))
        while not client.wait_for_result(rospy.Duration(0.01)):
            if rospy.is_shutdown():
                return SHUTTING_DOWN
            if cancelled():
                client.cancel_goal()
                client.wait_for_result(rospy.Duration(2.0))
                return CANCELLED
        res = client.get_result()
        if client.get_state() != actionlib.GoalStatus.SUCCEEDED:
            stopped = res is not None and res.error_code in (R.GOAL_TOLERANCE_VIOLATED, R.PATH_TOLERANCE_VIOLATED)
            return Stop(Failure.BLOCKED if stopped else Failure.ARM_FAILED,
                        res.error_string if res and res.error_string else "the trajectory action failed")
        return None


def driver_names(value) -> dict:
    """The driver's joint names (a list or one whitespace-separated string) for K.ARM + K.FINGERS + K.TIPS in that
    order, as {ours: the driver's}; "-" for a joint the driver does not have. Empty: the driver uses ours."""
    names = value.split() if isinstance(value, str) else list(value) if isinstance(value, (list, tuple)) else None
    ours = K.ARM + K.FINGERS + K.TIPS
    if names is None:
        raise InputError(f"driver_joint_names must be a list of joint names or one string of them, got {value!r}")
    if not names:
        return {}
    if len(names) not in (len(K.ARM + K.FINGERS), len(ours)) or not all(isinstance(n, str) and n for n in names):
        raise InputError(f"driver_joint_names must name {len(K.ARM + K.FINGERS)} or {len(ours)} joints "
                         f"({' '.join(ours)}), got {value!r}")
    return {n: ("" if d == "-" else d) for n, d in zip(ours, names + ["-"] * (len(ours) - len(names)))}


class MicoExecutorNode:
    """The three task actions; each goal is converted, handed to the Executor, and its phases sent as feedback."""

    def __init__(self):
        from ingress_ros1.msg import PickUpAction, PointAtAction, PutItAction
        self.cfg = node_config("mico")
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self.arm = RosArm(self.cfg["trajectory_action"], self.cfg["gripper_action"],
                          driver_names(self.cfg["driver_joint_names"]))
        # a missing driver (a wrong action name, the arm not started yet) is said and waited for, never fatal
        while not rospy.is_shutdown():
            missing = self.arm.missing(float(self.cfg["wait_for_driver"]))
            if not missing:
                break
            rospy.logerr("mico_executor: %s after %.0f s; still waiting (trajectory_action, joint_states)",
                         missing, float(self.cfg["wait_for_driver"]))
        self.frames = Latest()
        self.frames.subscribe("depth", self.cfg["view_depth_topic"], Image, buff_size=2 ** 24)
        self.frames.subscribe("info", self.cfg["view_info_topic"], CameraInfo)
        self.executor = Executor(self.arm, self.cfg, view=self.view)
        self.busy = threading.Lock()
        self.servers = [
            actionlib.SimpleActionServer("mico/pick_up", PickUpAction, execute_cb=self.on_pick, auto_start=False),
            actionlib.SimpleActionServer("mico/put_it", PutItAction, execute_cb=self.on_put, auto_start=False),
            actionlib.SimpleActionServer("mico/point_at", PointAtAction, execute_cb=self.on_point, auto_start=False)]
        for s in self.servers:
            s.start()
        rospy.loginfo("mico_executor: /mico/pick_up, /mico/put_it, /mico/point_at ready")

    def view(self) -> Optional[ImageTarget]:
        """The first depth frame stamped after this call (the arm has stopped), for PutIt's placement check; None
        if none comes within view_timeout or it cannot be used (logged)."""
        asked, end = rospy.Time.now(), time.monotonic() + float(self.cfg["view_timeout"])
        while time.monotonic() < end and not rospy.is_shutdown():
            d, info = self.frames.get("depth", "info")
            if d is not None and info is not None and d.header.stamp > asked:
                try:
                    return ImageTarget([0, 0, 1, 1], depth_from_msg(d), intrinsics_from_msg(info),
                                       self._transform(d.header.frame_id, d.header.stamp))
                except (InputError, GoalError) as e:
                    rospy.logwarn("mico_executor: placement check: unusable depth frame: %s", e)
                    return None
            time.sleep(0.05)
        rospy.logwarn("mico_executor: placement check: no depth frame on %s within %.1f s",
                      self.cfg["view_depth_topic"], float(self.cfg["view_timeout"]))
        return None

    # ---- goal conversion --------------------------------------------------------------
    def _transform(self, frame: str, stamp) -> np.ndarray:
        try:
            tf = self.tf.lookup_transform(BASE, frame, rospy.Time(0), rospy.Duration(2.0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as e:
            raise GoalError(f"no transform from '{frame}' to {BASE}: {e}") from None
        return matrix_from_transform(tf)

    def _image(self, box, depth_msg, info) -> Optional[ImageTarget]:
        if len(box) == 0:
            return None
        if depth_msg.width == 0 or depth_msg.height == 0:
            raise GoalError("no depth image came with the box")
        depth = depth_from_msg(depth_msg)
        K_ = intrinsics_from_msg(info)
        return ImageTarget(list(box), depth, K_, self._transform(depth_msg.header.frame_id, depth_msg.header.stamp))

    def _point(self, ps: PointStamped) -> np.ndarray:
        p = np.array([ps.point.x, ps.point.y, ps.point.z, 1.0])
        if not np.all(np.isfinite(p)):
            raise GoalError(f"the point has a NaN or infinite value: {p[:3].tolist()}")
        frame = ps.header.frame_id or BASE
        return (p if frame == BASE else self._transform(frame, ps.header.stamp) @ p)[:3]

    def _acquire(self, server) -> bool:
        """One action at a time: a goal that arrives while another is still stopping (a cancelled pointing
        gesture) waits up to busy_wait for the arm instead of failing at once."""
        end = time.monotonic() + float(self.cfg["busy_wait"])
        while not self.busy.acquire(timeout=0.05):
            if time.monotonic() > end or server.is_preempt_requested() or rospy.is_shutdown():
                return False
        return True

    def _run(self, server, fn, make_goal, fill, feedback_cls, result_cls):
        res = result_cls()
        if not self._acquire(server):
            res.success, res.message = False, "the arm is busy with another action"
            server.set_aborted(res, res.message)
            return
        try:
            try:
                goal = make_goal()
            except InputError as e:
                res.success, res.message = False, str(e)
                server.set_aborted(res, res.message)
                return
            out: Result = fn(goal, feedback=lambda s: server.publish_feedback(feedback_cls(phase=s)),
                             cancelled=server.is_preempt_requested)
            fill(res, out)
            res.success, res.message = out.success, out.message
            rospy.loginfo("mico_executor: %s %s: %s", server.action_server.ns, "succeeded" if out.success else "failed",
                          out.message)
            if out.failure is Failure.CANCELLED:
                server.set_preempted(res, out.message)
            elif out.success:
                server.set_succeeded(res, out.message)
            else:
                server.set_aborted(res, out.message)
        finally:
            self.busy.release()

    def on_pick(self, g) -> None:
        def make():
            im = self._image(g.box, g.depth, g.camera_info)
            if im is not None:
                return PickGoal(image=im)
            return PickGoal(point=self._point(g.point), extents=[g.extents.x, g.extents.y, g.extents.z], yaw=g.yaw)

        def fill(res, out: Result):
            res.planning_time = out.planning_time
            if out.grasp is not None:
                from scipy.spatial.transform import Rotation
                gr = out.grasp
                res.grasp_kind, res.grasp_width = gr.kind, gr.width
                ps = PoseStamped()
                ps.header.frame_id = BASE
                ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = gr.position.tolist()
                x, y, z, w = Rotation.from_matrix(gr.rotation()).as_quat()
                ps.pose.orientation.x, ps.pose.orientation.y, ps.pose.orientation.z, ps.pose.orientation.w = x, y, z, w
                res.grasp_pose = ps
        from ingress_ros1.msg import PickUpFeedback, PickUpResult
        self._run(self.servers[0], self.executor.pick_up, make, fill, PickUpFeedback, PickUpResult)

    def _target(self, res, out: Result) -> None:
        if out.target is not None:
            res.target.header.frame_id = BASE
            res.target.point.x, res.target.point.y, res.target.point.z = map(float, out.target)

    def on_put(self, g) -> None:
        def make():
            im = self._image(g.box, g.depth, g.camera_info)
            if im is None:
                return PutGoal(point=self._point(g.point))
            return PutGoal(image=im, relation=g.relation or "on")
        from ingress_ros1.msg import PutItFeedback, PutItResult
        self._run(self.servers[1], self.executor.put_it, make, self._target, PutItFeedback, PutItResult)

    def on_point(self, g) -> None:
        def make():
            im = self._image(g.box, g.depth, g.camera_info)
            return PointGoal(image=im) if im is not None else PointGoal(point=self._point(g.point))
        from ingress_ros1.msg import PointAtFeedback, PointAtResult
        self._run(self.servers[2], self.executor.point_at, make, self._target, PointAtFeedback, PointAtResult)


def main() -> None:
    run_node("mico_executor", MicoExecutorNode)
