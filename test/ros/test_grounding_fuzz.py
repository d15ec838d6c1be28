#!/usr/bin/python3
"""rostest: fuzzed /ingress/ground requests against the real node: no crash, no internal error, every hostile
request refused with a message, every good one answered as when alone; every kind of attack is tried."""
import json
import unittest
from pathlib import Path

import rospy
import rostest

from ingress_ros1.evaluation import reliability as R
from ingress_ros1.evaluation import reliability_report as RR
from ingress_ros1.ros.fuzz_client import FuzzClient, rss_or_none

ROOT = Path(__file__).resolve().parents[2]


class GroundingFuzz(unittest.TestCase):
    def test_fuzzed_requests(self):
        rospy.init_node("test_grounding_fuzz")
        n, share, seed = rospy.get_param("~requests", 300), rospy.get_param("~good_share",
                                                                            0.15), rospy.get_param("~seed", 1)
        templates = R.scene_templates()
        cases = R.schedule(templates, n, seed, share, ros=True)
        figures = RR.run(cases, templates, FuzzClient().run, rss_or_none, warmup=0)
        out = ROOT / "build" / "test_figures"
        out.mkdir(parents=True, exist_ok=True)
        (out / "grounding_fuzz.json").write_text(json.dumps(figures, indent=1) + "\n")
        print(RR.summary(figures))
        self.assertEqual(figures["crashes"], 0, figures)
        self.assertEqual(figures["internal_errors"], 0, figures)
        self.assertEqual(figures["wrong"], 0, figures["wrong_examples"])
        self.assertGreater(figures["good"], 10)
        self.assertGreaterEqual(figures["kinds"], 30)


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "grounding_fuzz", GroundingFuzz)
