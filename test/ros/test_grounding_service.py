#!/usr/bin/python3
"""rostest: /ingress/ground answers good requests on the live camera and given images, refuses bad ones with a
message while staying up, and agrees with the offline `./ingress ground` on the same inputs."""
import json
import subprocess
import tempfile
import unittest
from pathlib import Path

import cv2
import numpy as np
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image

from ingress_ros1.ros.image_msgs import depth_from_msg, rgb_from_msg, to_image_msg
from ingress_ros1.srv import GetObjects, Ground

ROOT = Path(__file__).resolve().parents[2]


class GroundingService(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.wait_for_service("/ingress/ground", 180)
        cls.ground = rospy.ServiceProxy("/ingress/ground", Ground)
        cls.rgb_msg = rospy.wait_for_message("/kinect2/qhd/image_color_rect", Image, 30)
        cls.depth_msg = rospy.wait_for_message("/kinect2/qhd/image_depth_rect", Image, 30)
        cls.info = rospy.wait_for_message("/kinect2/qhd/camera_info", CameraInfo, 30)
        cls.objects = json.loads(rospy.ServiceProxy("/sim/get_objects", GetObjects)().objects_json)
        cls.boxes = [float(v) for o in cls.objects for v in o["box"]]

    def call(self, expression, **kw):
        return self.ground(expression=expression, **kw)

    def test_latest_frame_with_auto_proposals(self):
        r = self.call("the red cup")
        self.assertTrue(r.success, r.message)
        n = len(r.boxes) // 4
        self.assertGreater(n, 0)
        self.assertTrue(0 <= r.referred_idx < n)
        self.assertEqual(len(r.captions), n)
        self.assertTrue(r.has_point)  # depth came with the frame
        self.assertEqual(r.point.header.frame_id, "kinect2_rgb_optical_frame")

    def test_given_image_and_boxes(self):
        r = self.call("the " + self.objects[0]["category"], image=self.rgb_msg, depth=self.depth_msg,
                      camera_info=self.info, boxes=self.boxes)
        self.assertTrue(r.success, r.message)
        self.assertEqual(len(r.boxes), len(self.boxes))
        self.assertTrue(0 <= r.referred_idx < len(self.objects))

    def test_bad_requests_get_messages_and_the_node_stays_up(self):
        H, W = self.rgb_msg.height, self.rgb_msg.width
        img, dep = self.rgb_msg, self.depth_msg
        small_depth = to_image_msg(np.ones((10, 10), np.float32), "32FC1", dep.header)
        nan_depth = to_image_msg(np.full((H, W), np.nan, np.float32), "32FC1", dep.header)
        yuv = Image(header=img.header, height=H, width=W, encoding="yuv422", step=2 * W, data=bytes(2 * W * H))
        cases = [
            (dict(expression="   "), "empty"),
            (dict(expression="the cup " * 250), "characters"),
            (dict(expression="\u7ea2\u8272\u7684\u676f\u5b50"), "non-Latin"),
            (dict(expression="xyzzy plugh frobnicate"), "known"),
            (dict(expression="grab the saucerz", boxes=self.boxes), "'saucerz'"),  # never grounded as "the"
            (dict(expression="pick up", boxes=self.boxes), "names no object"),
            (dict(expression="the cup", image=yuv), "encoding"),
            (dict(expression="the cup", image=img, depth=small_depth, camera_info=self.info), "depth is"),
            (dict(expression="the cup", image=img, depth=nan_depth, camera_info=self.info), "no valid readings"),
            (dict(expression="the cup", boxes=[10, 10, 5, 50]), "negative"),
            (dict(expression="the cup", boxes=[10, 10, 5000, 50]), "outside"),
            (dict(expression="the cup", boxes=[1, 1, 20, 20] * 500), "at most"),
            (dict(expression="the cup", boxes=self.boxes, candidate_idxs=[99]), "out of range"),
            (dict(expression="the cup", boxes=self.boxes, excluded_idxs=[-1]), "out of range"),
            (dict(expression="the cup on my left", image=img, boxes=self.boxes), "needs depth"),
        ]
        for kw, words in cases:
            r = self.ground(**kw)
            self.assertFalse(r.success, f"{kw.get('expression')[:30]!r} should fail")
            self.assertIn(words, r.message)
            self.assertEqual(r.referred_idx, -1)
        ok = self.call("the cup", boxes=self.boxes, excluded_idxs=[0])
        self.assertTrue(ok.success, ok.message)
        self.assertNotEqual(ok.referred_idx, 0)

    def test_rosservice_tool_from_a_terminal(self):
        """What a user types: `rosservice call /ingress/ground "{expression: ...}"` on the live camera; the YAML it
        prints names the box of the object the expression describes (checked against the simulator's truth)."""
        import yaml
        o = next(o for o in self.objects if sum(p["category"] == o["category"] for p in self.objects) == 1)
        expr = f"the {o['colour']} {o['category']}"
        out = subprocess.run(["rosservice", "call", "/ingress/ground", "{expression: '%s'}" % expr],
                             capture_output=True, text=True, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        r = yaml.safe_load(out.stdout)
        self.assertTrue(r["success"], r["message"])
        boxes = np.array(r["boxes"]).reshape(-1, 4)
        a, b = boxes[r["referred_idx"]], np.array(o["box"], float)
        inter = max(0, min(a[2], b[2]) - max(a[0], b[0])) * max(0, min(a[3], b[3]) - max(a[1], b[1]))
        iou = inter / ((a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter)
        self.assertGreater(iou, 0.5, f"{expr!r} -> box {a.tolist()}, the object is at {b.tolist()}")

    def test_service_agrees_with_cli(self):
        tmp = Path(tempfile.mkdtemp())
        rgb, depth = rgb_from_msg(self.rgb_msg), depth_from_msg(self.depth_msg)
        cv2.imwrite(str(tmp / "rgb.png"), rgb[:, :, ::-1])
        np.save(tmp / "depth.npy", depth)
        K = self.info.K
        (tmp / "camera.json").write_text(json.dumps({"fx": K[0], "fy": K[4], "cx": K[2], "cy": K[5]}))
        (tmp / "boxes.json").write_text(json.dumps([o["box"] for o in self.objects]))
        for expr in ("the " + self.objects[1]["colour"] + " " + self.objects[1]["category"], "the object on the left",
                     # command and unknown words
                     "can you grab me the tiny " + self.objects[2]["category"] + " please"):
            srv = self.call(expr, image=self.rgb_msg, depth=self.depth_msg, camera_info=self.info, boxes=self.boxes)
            cli = subprocess.run([str(ROOT / "ingress"), "ground", "--image", str(tmp / "rgb.png"), "--depth",
                                  str(tmp / "depth.npy"), "--camera", str(tmp / "camera.json"), "--boxes",
                                  str(tmp / "boxes.json"), "--expression", expr, "--json", "-"],
                                 capture_output=True, text=True, timeout=120)
            self.assertEqual(cli.returncode, 0, cli.stderr)
            d = json.loads(cli.stdout)
            self.assertEqual(d["referred_idx"], srv.referred_idx, expr)
            self.assertEqual(d["candidate_idxs"], list(srv.candidate_idxs), expr)
            self.assertEqual(d["question"], srv.question, expr)
            self.assertEqual(d["captions"], list(srv.captions), expr)
            self.assertEqual(d["is_ambiguous"], srv.is_ambiguous, expr)
            self.assertEqual(d["expression_used"], srv.expression_used, expr)
            self.assertEqual([f"{k} -> {v}" for k, v in d["words_mapped"].items()], list(srv.words_mapped), expr)
            self.assertEqual(d["words_unknown"], list(srv.words_unknown), expr)


if __name__ == "__main__":
    rospy.init_node("test_grounding_service")
    rostest.rosrun("ingress_ros1", "grounding_service", GroundingService)
