#!/usr/bin/python3
"""rostest: concurrent /ingress/ground calls with images in different frames each get their own frame back (rospy
serves calls on several threads; nothing of one call may live on the node between calls)."""
import io
import threading
import unittest

import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image

from ingress_ros1.srv import Ground

FRAMES = [f"camera_{i}_optical_frame" for i in range(8)]


class GroundingConcurrent(unittest.TestCase):
    def test_each_call_answers_in_its_own_frame(self):
        rospy.init_node("test_grounding_concurrent")
        rospy.wait_for_service("/ingress/ground", 180)
        rgb = rospy.wait_for_message("/kinect2/qhd/image_color_rect", Image, 30)
        depth = rospy.wait_for_message("/kinect2/qhd/image_depth_rect", Image, 30)
        info = rospy.wait_for_message("/kinect2/qhd/camera_info", CameraInfo, 30)
        answers, start = {}, threading.Barrier(len(FRAMES))

        def call(frame):
            img, dep = Image(), Image()
            img.deserialize(rgb_bytes)  # a copy per call: the frame id is the only difference
            dep.deserialize(depth_bytes)
            img.header.frame_id = dep.header.frame_id = frame
            ground = rospy.ServiceProxy("/ingress/ground", Ground)
            start.wait()
            answers[frame] = ground(expression="the cup", image=img, depth=dep, camera_info=info)

        buf = io.BytesIO()
        rgb.serialize(buf)
        rgb_bytes = buf.getvalue()
        buf = io.BytesIO()
        depth.serialize(buf)
        depth_bytes = buf.getvalue()
        for _ in range(2):
            threads = [threading.Thread(target=call, args=(f,)) for f in FRAMES]
            for t in threads:
                t.start()
            for t in threads:
                t.join(120)
            self.assertEqual(sorted(answers), sorted(FRAMES))
            for frame, r in answers.items():
                self.assertTrue(r.success, r.message)
                self.assertTrue(r.has_point)
                self.assertEqual(r.point.header.frame_id, frame)
            answers.clear()


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "grounding_concurrent", GroundingConcurrent)
