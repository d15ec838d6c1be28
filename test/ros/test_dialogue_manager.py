#!/usr/bin/python3
"""rostest: dialogue_manager with scripted fakes of /ingress/ground and the /mico/* actions, over the real topics."""
import http.client
import json
import os
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Header, String

from ingress_ros1.dialogue import phrases
from ingress_ros1.srv import Ground, GroundResponse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_fakes import FakeArm  # noqa: E402

BOXES = [[10, 10, 50, 60], [100, 10, 150, 60], [200, 10, 250, 60]]
FLAT = [float(v) for b in BOXES for v in b]


def _duration(name, box):
    """The bottle's pick is long, to be stopped; every other goal takes 0.3 s."""
    return 30.0 if name == "/mico/pick_up" and box == BOXES[2] else 0.3


class Fakes(FakeArm):
    """The grounding service and the arm action servers, recording what the dialogue manager asked for."""

    def __init__(self):
        super().__init__(duration=_duration)
        self.ground_reqs = []
        rospy.Service("/ingress/ground", Ground, self.ground)

    def ground(self, req):
        self.ground_reqs.append(req)
        cands = [c for c in (list(req.candidate_idxs) or [0, 1]) if c not in req.excluded_idxs]
        if "plate" in req.expression:
            return GroundResponse(success=True, referred_idx=0, candidate_idxs=[0], question_idx=-1, boxes=FLAT)
        if "bottle" in req.expression:
            return GroundResponse(success=True, referred_idx=2, candidate_idxs=[2], question_idx=-1, boxes=FLAT)
        if "left" in req.expression and cands:
            return GroundResponse(success=True, referred_idx=cands[-1], candidate_idxs=cands[-1:], question_idx=-1,
                                  boxes=FLAT)
        return GroundResponse(success=True, referred_idx=0, is_ambiguous=True, candidate_idxs=[0, 1],
                              question="Do you mean the red cup on the right?", question_idx=0, boxes=FLAT)


class DialogueRos(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_dialogue_manager")
        cls.fakes = Fakes()
        cls.said, cls.states, cls.cv = [], [], threading.Condition()
        rospy.Subscriber("/ingress/say", String, cls._on("said"))
        rospy.Subscriber("/ingress/dialogue_state", String, cls._on("states"))
        cls.pub = rospy.Publisher("/ingress/utterance", String, queue_size=5)
        cams = [rospy.Publisher(t, m, queue_size=1) for t, m in (("/kinect2/qhd/image_color_rect", Image),
                                                                 ("/kinect2/qhd/image_depth_rect", Image),
                                                                 ("/kinect2/qhd/camera_info", CameraInfo))]

        def frames(_):
            if rospy.is_shutdown():
                return
            h = Header(stamp=rospy.Time.now(), frame_id="kinect2_rgb_optical_frame")
            cams[0].publish(Image(header=h, width=4, height=2, encoding="rgb8", step=12, data=bytes(24)))
            cams[1].publish(Image(header=h, width=4, height=2, encoding="32FC1", step=16, data=bytes(32)))
            cams[2].publish(CameraInfo(header=h, width=4, height=2))
        cls.timer = rospy.Timer(rospy.Duration(0.2), frames)
        end = time.monotonic() + 30
        while (cls.pub.get_num_connections() == 0 or not cls.states) and time.monotonic() < end:
            time.sleep(0.1)
        assert cls.pub.get_num_connections() > 0, "dialogue_manager does not listen on /ingress/utterance"
        time.sleep(0.5)  # a camera frame reaches it

    @classmethod
    def tearDownClass(cls):
        cls.timer.shutdown()

    @classmethod
    def _on(cls, attr):
        def cb(msg):
            with cls.cv:
                getattr(cls, attr).append(msg.data)
                cls.cv.notify_all()
        return cb

    def wait(self, pred, timeout=10.0, what=""):
        end = time.monotonic() + timeout
        with self.cv:
            while not pred() and time.monotonic() < end:
                self.cv.wait(0.1)
        self.assertTrue(pred(), f"timed out waiting for {what}; said={self.said} states={self.states}")

    def test_1_stop_preempts_the_pick(self):
        n = len(self.said)
        self.pub.publish(String("pick up the bottle"))
        self.wait(lambda: self.states and self.states[-1] == "picking", what="picking")
        self.wait(lambda: ("/mico/pick_up", BOXES[2]) in self.fakes.goals, what="the pick goal")
        t0 = time.monotonic()
        self.pub.publish(String("stop"))
        self.wait(lambda: "/mico/pick_up" in self.fakes.preempted, timeout=5, what="the pick preempted")
        self.assertLess(time.monotonic() - t0, 5.0)
        self.wait(lambda: self.states[-1] == "idle" and phrases.STOPPED in self.said[n:], what="idle")

    def test_2_ambiguous_command_solved_with_one_correction(self):
        g0 = len(self.fakes.ground_reqs)
        self.pub.publish(String("pick up the red cup"))
        self.wait(lambda: "Do you mean the red cup on the right?" in self.said, what="the question")
        self.wait(lambda: ("/mico/point_at", BOXES[0]) in self.fakes.goals, what="pointing at candidate 0")
        self.wait(lambda: self.states[-1] == "waiting_for_answer", what="waiting_for_answer")
        self.pub.publish(String("no, the one on the left"))
        self.wait(lambda: ("/mico/pick_up", BOXES[1]) in self.fakes.goals, what="the pick of candidate 1")
        first, second = self.fakes.ground_reqs[g0:g0 + 2]
        self.assertEqual(first.expression, "the red cup")
        self.assertEqual((second.expression, list(second.excluded_idxs), list(second.candidate_idxs)),
                         ("the cup on the left", [0], []))  # every object not rejected
        self.assertEqual(list(second.boxes), FLAT)  # the same boxes, on the same snapshot
        self.assertEqual(second.image.header.stamp, first.image.header.stamp)
        self.assertEqual(first.depth.encoding, "32FC1")
        self.wait(lambda: self.states[-1] == "done", what="done")
        self.assertIn(phrases.picking("the cup on the left"), self.said)
        self.assertEqual(len(self.fakes.ground_reqs), g0 + 2)
        self.wait(lambda: phrases.have_where("the cup on the left") in self.said, what="the pick report")

    def test_3_alexa_request_through_the_bridge(self):
        def post(text):
            body = json.dumps({"version": "1.0", "request": {
                "type": "IntentRequest", "timestamp": "2024-01-01T00:00:00Z",
                "intent": {"name": "CommandIntent", "slots": {"utterance": {"name": "utterance", "value": text}}}}})
            end = time.monotonic() + 20
            while True:
                try:
                    c = http.client.HTTPConnection("127.0.0.1", 18443, timeout=15)
                    c.request("POST", "/alexa", body=body, headers={"Content-Type": "application/json"})
                    r = c.getresponse()
                    return r.status, json.loads(r.read())
                except ConnectionRefusedError:
                    if time.monotonic() > end:
                        raise
                    time.sleep(0.2)
        time.sleep(0.5)  # the typed dialogue's last line has reached the bridge (it must not be replayed)
        status, reply = post("put it on the plate")  # holding the cup from test 2: a put through the fakes
        self.assertEqual(status, 200, reply)
        text = reply["response"]["outputSpeech"]["text"]
        self.assertTrue(text.startswith(phrases.putting("the cup on the left", "on", "the plate")), text)  # not typed
        self.wait(lambda: ("/mico/put_it", BOXES[0]) in self.fakes.goals, what="the put goal")

    def test_4_cli_say_and_chat_use_the_topics(self):
        root = __import__("pathlib").Path(__file__).resolve().parents[2]
        cli = [sys.executable, "-m", "ingress_ros1.cli"]
        out = subprocess.run(cli + ["say", "start", "over"], cwd=root, capture_output=True, text=True, timeout=40)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn(f"robot: {phrases.START_OVER}", out.stdout)
        out = subprocess.run(cli + ["chat", "--states", "--linger", "1.5"], cwd=root, input="blah blah\n",
                             capture_output=True, text=True, timeout=40)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn(f"robot: {phrases.not_understood('blah blah')}", out.stdout)


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "test_dialogue_manager", DialogueRos)
