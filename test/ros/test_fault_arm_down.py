#!/usr/bin/python3
"""rostest: with the /mico/* action servers down the dialogue reports the missing pick action and answers the
next command normally; once (fake) servers start, the same command is picked."""
import os
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_fakes import BagCamera, FakeArm, Listener  # noqa: E402

from ingress_ros1.dialogue import phrases  # noqa: E402
from ingress_ros1.srv import Ground, GroundResponse  # noqa: E402

BOXES = [100.0, 100.0, 200.0, 220.0, 300.0, 100.0, 400.0, 220.0]


class ArmDown(unittest.TestCase):
    def test_missing_arm_is_reported_and_dialogue_stays_usable(self):
        rospy.init_node("test_fault_arm_down")
        asked = []

        def ground(req):  # an unambiguous answer: the plate is box 1, anything else box 0
            asked.append(req.expression)
            return GroundResponse(success=True, referred_idx=int("plate" in req.expression), candidate_idxs=[0],
                                  question_idx=-1, boxes=BOXES)
        rospy.Service("/ingress/ground", Ground, ground)
        ears, cam = Listener(), BagCamera()
        cam.start()
        ears.wait_connected()
        time.sleep(1.0)  # a frame has reached the dialogue
        sorry = phrases.pick_failed("the cup", phrases.arm_action_down("pick"))
        ears.say("pick up the cup")
        ears.wait(lambda: sorry in ears.said, 30, "the missing-arm report")
        ears.wait(lambda: ears.states[-1] in ("idle", "done", "error"), 10, "a resting state")
        n = len(ears.said)
        ears.say("pick up the plate")  # the next command is grounded and answered as usual
        ears.wait(lambda: len(ears.said) > n and ears.states[-1] in ("idle", "done", "error") and
                  phrases.pick_failed("the plate", phrases.arm_action_down("pick")) in ears.said,
                  30, "the second command answered")
        self.assertEqual(asked, ["the cup", "the plate"])
        self.assertIn(phrases.picking("the plate"), ears.said[n:])
        arm = FakeArm()  # the arm comes back
        time.sleep(1.0)
        ears.say("pick up the plate")
        ears.wait(lambda: ("/mico/pick_up", [300, 100, 400, 220]) in arm.goals, 30, "the pick goal")
        ears.wait(lambda: phrases.have_where("the plate") in ears.said, 30, "the pick report")
        cam.stop()


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "fault_arm_down", ArmDown)
