#!/usr/bin/python3
"""rostest: launch/robot.launch (no simulator) against a stand-in Kinova driver: a pick goal ends in trajectories
sent to its control_msgs/FollowJointTrajectory server under the driver's joint names, starting from its readings."""
import unittest

import actionlib
import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PointStamped, Vector3

from ingress_ros1 import config
from ingress_ros1.msg import PickUpAction, PickUpGoal
from standin_arm import StandInArm

ROBOT = "m1n6s200"
ARM = [f"{ROBOT}_joint_{i}" for i in range(1, 7)]
FINGERS = [f"{ROBOT}_joint_finger_1", f"{ROBOT}_joint_finger_2"]


class RobotLaunch(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_robot_launch")
        cls.home = config.load("mico")["home_q"]
        cls.arm = StandInArm(f"/{ROBOT}/follow_joint_trajectory", f"/{ROBOT}_driver/out/joint_state", ARM + FINGERS,
                             cls.home + [0.0, 0.0], stall={f: 0.9 for f in FINGERS})
        cls.client = actionlib.SimpleActionClient("/mico/pick_up", PickUpAction)
        assert cls.client.wait_for_server(rospy.Duration(90)), "no /mico/pick_up server"

    def test_camera_tf_is_published(self):
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        tf = buf.lookup_transform("mico_base", "kinect2_rgb_optical_frame", rospy.Time(0), rospy.Duration(10))
        p = tf.transform.translation
        np.testing.assert_allclose([p.x, p.y, p.z], [-0.24, 0.0, 0.595], atol=1e-6)

    def test_pick_goal_ends_in_trajectories_at_the_driver(self):
        goal = PickUpGoal(point=PointStamped(), extents=Vector3(0.06, 0.06, 0.10), yaw=0.0)
        goal.point.header.frame_id = "mico_base"
        goal.point.point.x, goal.point.point.y, goal.point.point.z = 0.38, 0.0, 0.05
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(120)), "no result")
        res = self.client.get_result()
        goals = list(self.arm.goals)
        self.assertTrue(goals, f"no trajectory reached the driver ({res.message})")
        arm_goals = [g for g in goals if set(g.joint_names) == set(ARM)]
        finger_goals = [g for g in goals if set(g.joint_names) == set(FINGERS)]
        self.assertTrue(arm_goals, [g.joint_names for g in goals])
        self.assertTrue(finger_goals, [g.joint_names for g in goals])
        self.assertEqual(len(goals), len(arm_goals) + len(finger_goals), "a trajectory mixed arm and finger joints")
        # the first arm motion starts where the driver said the arm is
        first = arm_goals[0]
        q0 = dict(zip(first.joint_names, first.points[0].positions))
        np.testing.assert_allclose([q0[n] for n in ARM], self.home, atol=1e-3)
        self.assertTrue(res.success, res.message)


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "robot_launch", RobotLaunch)
