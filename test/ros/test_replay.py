#!/usr/bin/python3
"""rostest: the committed input bag through `rosbag play` into the real grounding and dialogue nodes; the first play is
recorded with `./ingress record`, a second play must reproduce the recorded grounding results and dialogue lines
exactly, and the offline Grounder must agree with the first answer."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

import rosbag
import rosgraph

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_fakes import BAG, FakeArm, Listener, bag_messages  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]

from ingress_ros1 import config  # noqa: E402
from ingress_ros1.grounding import perspective  # noqa: E402
from ingress_ros1.grounding.pipeline import Grounder  # noqa: E402
from ingress_ros1.grounding.types import GroundingRequest  # noqa: E402
from ingress_ros1.ros.image_msgs import depth_from_msg, intrinsics_from_msg, rgb_from_msg  # noqa: E402


class Replay(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_replay")
        cls.arm, cls.ears = FakeArm(), Listener()
        cls.msgs = bag_messages()
        cls.t0 = cls.msgs[0][2]
        cls.utter_times = [t - cls.t0 for topic, _, t in cls.msgs if topic == "/ingress/utterance"]
        rospy.wait_for_service("/ingress/ground", 240)
        cls.ears.wait_connected()

    def play(self, start, duration):
        """One `rosbag play` of [start, start+duration] s of the bag; it is stopped once the dialogue has settled."""
        n = len(self.ears.stamps)
        proc = subprocess.Popen(["rosbag", "play", "-q", "-k", "-d", "2", "-s", f"{start:.3f}", "-u",
                                 f"{duration:.3f}", str(BAG)], stdout=subprocess.DEVNULL)
        try:
            self.ears.wait(lambda: len(self.ears.stamps) > n, 60, "the dialogue to react to the utterance")
            self.ears.wait_quiet(2.0, 240)
        finally:
            proc.send_signal(signal.SIGINT)
            proc.wait(10)

    def restart_dialogue(self):
        """Kills dialogue_manager (replay.test respawns it): the second play starts from a fresh dialogue."""
        kill = subprocess.run(["rosnode", "kill", "/dialogue_manager"], capture_output=True, text=True, timeout=30)
        self.assertEqual(kill.returncode, 0, kill.stdout + kill.stderr)
        end = time.monotonic() + 20
        while self.ears.utter.get_num_connections() > 0 and time.monotonic() < end:
            time.sleep(0.05)
        self.ears.wait_connected(60)
        time.sleep(1.0)  # its subscriptions to the camera topics are up as well

    def replay_once(self):
        """Plays the bag one utterance at a time; returns (grounding results, lines said, arm goals) of this play."""
        r0, s0, g0 = len(self.ears.results), len(self.ears.said), len(self.arm.goals)
        start = 0.0
        for t in self.utter_times:
            self.play(start, t + 0.5 - start)
            start = t + 0.5
        results = [json.loads(r) for r in self.ears.results[r0:]]
        return results, list(self.ears.said[s0:]), list(self.arm.goals[g0:])

    def record(self, out):
        """`./ingress record out` (config/record.yaml's topics), returned once it listens to the dialogue's output."""
        proc = subprocess.Popen([str(ROOT / "ingress"), "record", str(out)], stdout=subprocess.DEVNULL)
        master, end = rosgraph.Master("/test_replay"), time.monotonic() + 60
        while time.monotonic() < end:
            subs = dict(master.getSystemState()[1])
            if all(any(n.startswith("/record") for n in subs.get(t, [])) for t in ("/ingress/say",
                                                                                    "/ingress/grounding_result")):
                return proc
            time.sleep(0.2)
        proc.kill()
        self.fail("./ingress record did not subscribe to /ingress/say and /ingress/grounding_result")

    def test_replay_reproduces_results_and_dialogue(self):
        out = Path(tempfile.mkdtemp()) / "first_play.bag"
        recorder = self.record(out)
        first = self.replay_once()
        time.sleep(1.0)
        recorder.send_signal(signal.SIGINT)
        self.assertEqual(recorder.wait(30), 0)
        with rosbag.Bag(str(out)) as bag:
            rec = {t: [m.data for _, m, _ in bag.read_messages([t])] for t in ("/ingress/grounding_result",
                                                                                "/ingress/say")}
        # the recorded bag holds the first play's outputs: the second play is checked against the recording
        self.assertEqual([json.loads(r) for r in rec["/ingress/grounding_result"]], first[0])
        self.assertEqual(rec["/ingress/say"], first[1])
        self.restart_dialogue()
        second = self.replay_once()
        results, said, goals = first
        print("replay transcript:", said, "arm goals:", goals)
        self.assertGreaterEqual(len(results), len(self.utter_times) - 1, said)  # a grounding per command at least
        self.assertGreaterEqual(len(said), len(self.utter_times), said)
        self.assertEqual([json.loads(r) for r in rec["/ingress/grounding_result"]], second[0],
                         "the second play's grounding results differ from the recorded ones")
        self.assertEqual(rec["/ingress/say"], second[1], "the second play's dialogue differs from the recorded one")
        self.assertEqual(first[2], second[2], "arm goals differ between the two plays")
        self.check_offline(results[0])

    def check_offline(self, served):
        """The first command's grounding (automatic proposals on the bag's frame) equals Grounder's answer offline."""
        first_utter = self.t0 + self.utter_times[0]
        frame = {}
        for topic, msg, t in self.msgs:
            if t <= first_utter and topic.startswith("/kinect2/"):
                frame[topic.rsplit("/", 1)[1]] = msg
        cfg = config.load("grounding")
        expr = served["expression"]
        self.assertEqual(perspective.detect(expr, cfg["perspective"])[0], "camera", expr)
        req = GroundingRequest(rgb_from_msg(frame["image_color_rect"]), expr,
                               depth_from_msg(frame["image_depth_rect"]), intrinsics_from_msg(frame["camera_info"]))
        t = time.time()
        d = Grounder(cfg).ground(req, config.load("dialogue")["manager"]["method"] or "ingress").to_dict()
        print(f"offline grounding of {expr!r} in {time.time() - t:.1f} s")
        d.pop("timings")
        d["expression"] = expr
        self.assertEqual(json.loads(json.dumps(d)), served)


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "replay", Replay)
