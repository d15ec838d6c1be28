#!/usr/bin/python3
"""rostest: /ingress/ground on the latest frame works while the camera publishes, answers "no recent image" once
the frames are older than ros/max_image_age_s (1 s here), and works again when the camera comes back."""
import os
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_fakes import BagCamera  # noqa: E402

from ingress_ros1.srv import Ground  # noqa: E402


class CameraStops(unittest.TestCase):
    def test_stale_frame_is_refused(self):
        rospy.init_node("test_fault_camera_stops")
        cam = BagCamera(period=0.2)
        rospy.wait_for_service("/ingress/ground", 240)
        ground = rospy.ServiceProxy("/ingress/ground", Ground)
        cam.start()
        time.sleep(1.0)
        live = ground(expression="the red cup")
        self.assertTrue(live.success, live.message)
        cam.stop()
        time.sleep(2.0)
        stale = ground(expression="the red cup")
        self.assertFalse(stale.success)
        self.assertIn("no recent image", stale.message)
        self.assertEqual(stale.referred_idx, -1)
        cam.start()
        time.sleep(1.0)
        back = ground(expression="the red cup")
        self.assertTrue(back.success, back.message)
        self.assertEqual(back.referred_idx, live.referred_idx)  # the same frame again: the same answer
        cam.stop()


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "fault_camera_stops", CameraStops)
