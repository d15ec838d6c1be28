#!/usr/bin/python3
"""rostest: `rosnode kill /grounding_server` right before a command; the respawned server grounds it after the
dialogue's "Let me try again.", and the task completes with a pick."""
import os
import subprocess
import sys
import time
import unittest

import rosgraph
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_fakes import BagCamera, FakeArm, Listener  # noqa: E402

from ingress_ros1.dialogue import phrases  # noqa: E402


def service_up(name):
    try:
        rosgraph.Master("/test").lookupService(name)
        return True
    except (rosgraph.MasterError, OSError):
        return False


class GroundingKilled(unittest.TestCase):
    def test_dialogue_retries_after_respawn(self):
        rospy.init_node("test_fault_grounding_killed")
        arm, ears, cam = FakeArm(), Listener(), BagCamera()
        cam.start()
        rospy.wait_for_service("/ingress/ground", 240)
        ears.wait_connected()
        kill = subprocess.run(["rosnode", "kill", "/grounding_server"], capture_output=True, text=True, timeout=30)
        self.assertEqual(kill.returncode, 0, kill.stdout + kill.stderr)
        end = time.monotonic() + 20
        while service_up("/ingress/ground") and time.monotonic() < end:
            time.sleep(0.05)
        self.assertFalse(service_up("/ingress/ground"), "the killed server still offers /ingress/ground")
        t0 = time.monotonic()
        ears.say("pick up the cup")
        ears.wait(lambda: phrases.RETRYING in ears.said, 30, phrases.RETRYING)
        ears.wait(lambda: ears.results, 240, "a grounding result from the respawned server")
        print(f"respawned server answered {time.monotonic() - t0:.1f} s after the command")
        ears.wait_quiet(1.0, 60)
        if ears.states[-1] == "waiting_for_answer":  # the robot asked which cup: take its offer
            ears.say("yes")
        ears.wait(lambda: any(g[0] == "/mico/pick_up" for g in arm.goals), 120, "the pick goal")
        ears.wait(lambda: ears.states[-1] == "done", 60, "done")
        self.assertEqual(ears.said.count(phrases.RETRYING), 1, ears.said)
        cam.stop()


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "fault_grounding_killed", GroundingKilled)
