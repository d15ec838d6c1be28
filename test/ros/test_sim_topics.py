#!/usr/bin/python3
"""rostest: the simulated Kinect publishes the iai_kinect2 topics with the right encodings/sizes, and every tf frame."""
import json
import unittest

import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import CameraInfo, Image

from ingress_ros1.srv import GetObjects, ResetScene

NS = "/kinect2/qhd"


class SimTopics(unittest.TestCase):
    def test_camera_topics(self):
        rgb = rospy.wait_for_message(f"{NS}/image_color_rect", Image, timeout=30)
        depth = rospy.wait_for_message(f"{NS}/image_depth_rect", Image, timeout=30)
        info = rospy.wait_for_message(f"{NS}/camera_info", CameraInfo, timeout=30)
        self.assertEqual((rgb.width, rgb.height, rgb.encoding), (960, 540, "bgr8"))
        self.assertEqual((depth.width, depth.height, depth.encoding), (960, 540, "32FC1"))
        self.assertEqual(len(depth.data), 960 * 540 * 4)
        self.assertEqual((info.width, info.height), (960, 540))
        self.assertGreater(info.K[0], 0)
        for m in (rgb, depth, info):
            self.assertEqual(m.header.frame_id, "kinect2_rgb_optical_frame")

    def test_tf_frames(self):
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        for child in ("table", "kinect2_rgb_optical_frame", "mico_base", "user_view", "robot_view"):
            t = buf.lookup_transform("world", child, rospy.Time(0), rospy.Duration(20))
            self.assertEqual(t.child_frame_id, child)
        cam = buf.lookup_transform("world", "kinect2_rgb_optical_frame", rospy.Time(0))
        self.assertGreater(cam.transform.translation.z, 1.0)  # above the table

    def test_reset_and_ground_truth(self):
        rospy.wait_for_service("/sim/reset_scene", 30)
        reset = rospy.ServiceProxy("/sim/reset_scene", ResetScene)
        get = rospy.ServiceProxy("/sim/get_objects", GetObjects)
        r = reset(seed=11, num_objects=3, scene_spec_json="")
        self.assertTrue(r.success, r.message)
        objs = json.loads(get().objects_json)
        self.assertEqual(len(objs), 3)
        self.assertTrue(all(o["visible_pixels"] > 0 for o in objs))
        bad = reset(seed=1, num_objects=500, scene_spec_json="")
        self.assertFalse(bad.success)
        self.assertIn("between", bad.message)
        bad = reset(seed=0, num_objects=0, scene_spec_json='{"objects": [{"category": "spoon"}]}')
        self.assertFalse(bad.success)
        again = reset(seed=11, num_objects=3, scene_spec_json="")  # still answering after bad requests
        self.assertEqual(again.scene_spec_json, r.scene_spec_json)


if __name__ == "__main__":
    rospy.init_node("test_sim_topics")
    rostest.rosrun("ingress_ros1", "sim_topics", SimTopics)
