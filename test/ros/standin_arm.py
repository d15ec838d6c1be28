"""A stand-in for a real arm driver in rostests: a control_msgs/FollowJointTrajectory server that records every goal
and jumps its joints to the trajectory's last point, and the joint readings under the driver's own names."""
import threading

import actionlib
import rospy
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryResult
from sensor_msgs.msg import JointState


class StandInArm:
    """Serves `action` for the joints `names` (starting at `start`); a finger in `stall` stops at that angle, as
    fingers closing on an object do. `goals` holds every received trajectory_msgs/JointTrajectory."""

    def __init__(self, action, joint_topic, names, start, stall=None):
        self.names, self.stall = list(names), dict(stall or {})
        self.q = dict(zip(self.names, map(float, start)))
        self.goals, self.lock = [], threading.Lock()
        self.pub = rospy.Publisher(joint_topic, JointState, queue_size=10)
        self.server = actionlib.SimpleActionServer(action, FollowJointTrajectoryAction, execute_cb=self._run,
                                                   auto_start=False)
        self.server.start()
        self.timer = rospy.Timer(rospy.Duration(0.02), self._publish)

    def _publish(self, _event=None):
        with self.lock:
            names, q = list(self.q), list(self.q.values())
        self.pub.publish(JointState(header=rospy.Header(stamp=rospy.Time.now()), name=names, position=q,
                                    velocity=[0.0] * len(q), effort=[0.0] * len(q)))

    def _run(self, goal):
        jt = goal.trajectory
        with self.lock:
            self.goals.append(jt)
        res = FollowJointTrajectoryResult()
        unknown = [n for n in jt.joint_names if n not in self.q]
        if unknown or not jt.points:
            res.error_code = res.INVALID_JOINTS if unknown else res.INVALID_GOAL
            res.error_string = f"unknown joints {unknown}" if unknown else "no points"
            self.server.set_aborted(res, res.error_string)
            return
        with self.lock:
            for n, v in zip(jt.joint_names, jt.points[-1].positions):
                self.q[n] = min(v, self.stall[n]) if n in self.stall else v
        rospy.sleep(0.05)
        res.error_code = res.SUCCESSFUL
        self.server.set_succeeded(res)
