#!/usr/bin/python3
"""rostest: robot.launch naming an action server that does not exist: mico_executor says which server it waited for,
again and again, and keeps running (no exit, no respawn loop)."""
import time
import unittest

import rosnode
import rospy
import rostest
from rosgraph_msgs.msg import Log

MISSING = "/nowhere/follow_joint_trajectory"


class NoDriver(unittest.TestCase):
    def test_executor_names_the_missing_server_and_keeps_running(self):
        rospy.init_node("test_robot_no_driver")
        said = []
        rospy.Subscriber("/rosout", Log, lambda m: said.append(m) if m.name == "/mico_executor" else None)
        end = time.monotonic() + 60
        while time.monotonic() < end and len([m for m in said if m.level == Log.ERROR]) < 2:
            time.sleep(0.2)
        errors = [m.msg for m in said if m.level == Log.ERROR]
        self.assertGreaterEqual(len(errors), 2, [m.msg for m in said])
        self.assertIn(MISSING, errors[0])
        self.assertEqual(len(errors[0].splitlines()), 1, errors[0])
        self.assertTrue(rosnode.rosnode_ping("/mico_executor", max_count=1), "mico_executor is gone")
        self.assertFalse([m for m in said if m.level == Log.FATAL])


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "robot_no_driver", NoDriver)
