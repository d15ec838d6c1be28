#!/usr/bin/python3
"""rostest: poisoned trajectories sent straight to the simulated driver are refused with INVALID_GOAL /
INVALID_JOINTS and nothing moves; PickUp / PointAt goals at forbidden places are refused before any motion;
/sim/reset_scene brings the arm home with finite joint states."""
import math
import unittest

import actionlib
import numpy as np
import rospy
import rostest
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal, FollowJointTrajectoryResult
from geometry_msgs.msg import Point, PointStamped, Vector3
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from ingress_ros1.msg import PickUpAction, PickUpGoal, PointAtAction, PointAtGoal
from ingress_ros1.srv import ResetScene

ARM = [f"mico_joint_{i}" for i in range(1, 7)]


def joints():
    m = rospy.wait_for_message("/joint_states", JointState, timeout=10)
    return np.array([m.position[m.name.index(n)] for n in ARM])


class ArmSafety(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_arm_safety")
        cls.traj = actionlib.SimpleActionClient("/mico/follow_joint_trajectory", FollowJointTrajectoryAction)
        cls.pick = actionlib.SimpleActionClient("/mico/pick_up", PickUpAction)
        cls.point = actionlib.SimpleActionClient("/mico/point_at", PointAtAction)
        for c in (cls.traj, cls.pick, cls.point):
            assert c.wait_for_server(rospy.Duration(60)), "no arm action server"
        rospy.wait_for_service("/sim/reset_scene", 30)
        cls.reset = rospy.ServiceProxy("/sim/reset_scene", ResetScene)

    def _send(self, names, points):
        q0 = joints()
        self.traj.send_goal_and_wait(FollowJointTrajectoryGoal(trajectory=JointTrajectory(joint_names=names,
                                                                                          points=points)),
                                     rospy.Duration(20))
        rospy.sleep(0.3)
        q1 = joints()
        self.assertTrue(np.all(np.isfinite(q1)))
        self.assertLess(float(np.max(np.abs(q1 - q0))), 1e-3)  # nothing moved
        return self.traj.get_result()

    def _points(self, velocities=(), accelerations=(), dt=(0.5, 1.0), delta=0.3):
        q = joints()
        return [JointTrajectoryPoint(positions=(q + delta * k).tolist(), velocities=list(velocities),
                                     accelerations=list(accelerations), time_from_start=rospy.Duration(t))
                for k, t in enumerate(dt)]

    def test_1_nan_velocities_are_refused(self):
        res = self._send(ARM, self._points(velocities=[math.nan] * 6))
        self.assertEqual(res.error_code, FollowJointTrajectoryResult.INVALID_GOAL, res.error_string)
        self.assertIn("non-finite velocity", res.error_string)

    def test_2_infinite_accelerations_and_times_are_refused(self):
        res = self._send(ARM, self._points(accelerations=[math.inf] * 6))
        self.assertEqual(res.error_code, FollowJointTrajectoryResult.INVALID_GOAL, res.error_string)
        res = self._send(ARM, self._points(dt=(1.0, 0.5)))
        self.assertEqual(res.error_code, FollowJointTrajectoryResult.INVALID_GOAL, res.error_string)

    def test_3_duplicate_and_missing_joints_are_invalid_joints(self):
        q = joints()
        p = [JointTrajectoryPoint(positions=[q[0] + 0.5, q[0] + 0.5] + q[1:].tolist(),
                                  time_from_start=rospy.Duration(1.0))]
        res = self._send(["mico_joint_1"] + ARM, p)
        self.assertEqual(res.error_code, FollowJointTrajectoryResult.INVALID_JOINTS, res.error_string)
        p = [JointTrajectoryPoint(positions=(q[:5] + 0.3).tolist(), time_from_start=rospy.Duration(1.0))]
        res = self._send(ARM[:5], p)
        self.assertEqual(res.error_code, FollowJointTrajectoryResult.INVALID_JOINTS, res.error_string)

    def _refused(self, client, goal, words):
        q0 = joints()
        client.send_goal_and_wait(goal, rospy.Duration(30))
        res = client.get_result()
        self.assertFalse(res.success)
        self.assertIn(words, res.message)
        rospy.sleep(0.3)
        self.assertLess(float(np.max(np.abs(joints() - q0))), 1e-3)

    def test_4_forbidden_goals_are_refused_before_moving(self):
        base = lambda x, y, z: PointStamped(header=rospy.Header(frame_id="mico_base"), point=Point(x, y, z))
        self._refused(self.point, PointAtGoal(), "keep-out")
        self._refused(self.point, PointAtGoal(point=base(0.0, 0.0, 0.5)), "keep-out")
        self._refused(self.pick, PickUpGoal(point=base(0.0, 0.0, 0.05), extents=Vector3(0.05, 0.05, 0.1)), "keep-out")
        self._refused(self.pick, PickUpGoal(point=base(0.35, 0.0, -0.2), extents=Vector3(0.05, 0.05, 0.1)),
                      "below the table")

    def test_5_reset_scene_brings_the_arm_home(self):
        res = self.reset(3, 3, "")
        self.assertTrue(res.success, res.message)
        rospy.sleep(0.5)
        q = joints()
        self.assertTrue(np.all(np.isfinite(q)))
        home = rospy.get_param("/mico_executor/home_q", None)
        if home is not None:
            self.assertLess(float(np.max(np.abs(q - np.asarray(home)))), 0.05)


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "arm_safety", ArmSafety)
