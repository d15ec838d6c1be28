#!/usr/bin/python3
"""rostest: pick an object through /mico/pick_up (box + depth frame from the simulated Kinect) and check it is lifted;
a bad goal is rejected with a message; /joint_states comes at >= 50 Hz."""
import json
import unittest

import actionlib
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image, JointState

from ingress_ros1.msg import PickUpAction, PickUpGoal
from ingress_ros1.srv import GetObjects

NS = "/kinect2/qhd"


class MicoPick(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_mico_pick")
        cls.client = actionlib.SimpleActionClient("/mico/pick_up", PickUpAction)
        assert cls.client.wait_for_server(rospy.Duration(60)), "no /mico/pick_up server"
        rospy.wait_for_service("/sim/get_objects", 30)
        cls.objects = rospy.ServiceProxy("/sim/get_objects", GetObjects)

    def test_1_joint_states_rate(self):
        n = [0]
        sub = rospy.Subscriber("/joint_states", JointState, lambda m: n.__setitem__(0, n[0] + 1))
        rospy.sleep(2.0)
        sub.unregister()
        self.assertGreaterEqual(n[0] / 2.0, 50.0)

    def test_2_empty_box_rejected(self):
        depth = rospy.wait_for_message(f"{NS}/image_depth_rect", Image, timeout=30)
        info = rospy.wait_for_message(f"{NS}/camera_info", CameraInfo, timeout=30)
        self.client.send_goal_and_wait(PickUpGoal(box=[100, 100, 100, 150], depth=depth, camera_info=info),
                                       rospy.Duration(30))
        res = self.client.get_result()
        self.assertFalse(res.success)
        self.assertIn("empty", res.message)

    def test_3_pick_lifts_the_object(self):
        before = json.loads(self.objects().objects_json)
        target = before[2]  # seed 3, 3 objects: the medium green can
        depth = rospy.wait_for_message(f"{NS}/image_depth_rect", Image, timeout=30)
        info = rospy.wait_for_message(f"{NS}/camera_info", CameraInfo, timeout=30)
        phases = []
        self.client.send_goal(PickUpGoal(box=target["box"], depth=depth, camera_info=info),
                              feedback_cb=lambda f: phases.append(f.phase))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(120)))
        res = self.client.get_result()
        self.assertTrue(res.success, res.message)
        self.assertIn("closing", phases)
        self.assertIn("lifting", phases)
        rospy.sleep(1.0)
        after = json.loads(self.objects().objects_json)
        self.assertGreater(after[2]["position"][2] - target["position"][2], 0.05)


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "mico_pick", MicoPick)
