#!/usr/bin/python3
"""rostest: 1,000 random good and bad /ingress/ground requests; good ones all succeed, bad ones fail with a
message, and the server's resident memory (from /proc via its XML-RPC getPid) stays within a bound."""
import json
import os
import sys
import time
import unittest
import xmlrpc.client
from pathlib import Path

import numpy as np
import rosgraph
import rospy
import rostest
from sensor_msgs.msg import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_fakes import CAMERA_TOPICS, bag_messages  # noqa: E402

from ingress_ros1.srv import Ground  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
GOOD_WORDS = ["the red cup", "the blue cup", "the plate", "the cup on the left", "the green bowl", "the apple",
              "the red cup right of the plate", "the object in the middle"]
NON_LATIN = ["\u7ea2\u8272\u7684\u676f\u5b50", "\u03c4\u03bf \u03ba\u03cc\u03ba\u03ba\u03b9\u03bd\u03bf",
             "\u043a\u0440\u0430\u0441\u043d\u0430\u044f \u0447\u0430\u0448\u043a\u0430"]


def server_rss_kb(settle_s=0.5):
    """grounding_server's resident set size (kB): its pid from the node's XML-RPC getPid, VmRSS from /proc. Read
    after settle_s so that the node's heap hand-back (malloc_trim every ros.trim_every requests) has run."""
    time.sleep(settle_s)
    uri = rosgraph.Master("/test_fault_grounding_soak").lookupNode("/grounding_server")
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/test_fault_grounding_soak")
    assert code == 1, "grounding_server does not answer getPid"
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise AssertionError(f"no VmRSS for pid {pid}")


class Requests:
    """Random requests on the bag's frame: (kwargs, good?, what)."""

    def __init__(self, seed):
        frames = {t: m for t, m, _ in bag_messages() if t in CAMERA_TOPICS}
        self.image, self.depth, self.info = (frames[t] for t in CAMERA_TOPICS)
        self.W, self.H = self.image.width, self.image.height
        self.rng = np.random.default_rng(seed)

    def boxes(self, n):
        out = []
        for _ in range(n):
            w, h = self.rng.integers(20, 200, 2)
            x, y = self.rng.integers(0, self.W - w), self.rng.integers(0, self.H - h)
            out += [float(x), float(y), float(x + w), float(y + h)]
        return out

    def good(self):
        kw = dict(image=self.image, expression=str(self.rng.choice(GOOD_WORDS)),
                  boxes=self.boxes(self.rng.integers(1, 6)))
        if self.rng.random() < 0.5:
            kw.update(depth=self.depth, camera_info=self.info)
        return kw

    def bad(self):
        kind = int(self.rng.integers(0, 8))
        kw = dict(image=self.image, expression="the red cup", boxes=self.boxes(3))
        if kind == 0:
            kw["expression"] = str(self.rng.choice(["", "   ", "\t"]))
        elif kind == 1:
            kw["boxes"][2] = float(self.W + self.rng.integers(1, 500))
        elif kind == 2:
            kw["expression"] = str(self.rng.choice(NON_LATIN))
        elif kind == 3:
            kw["boxes"] = self.boxes(int(self.rng.integers(101, 300)))
        elif kind == 4:
            kw["boxes"] = kw["boxes"][:-1]  # not a multiple of four
        elif kind == 5:
            kw["candidate_idxs"] = [int(self.rng.integers(3, 50))]
        elif kind == 6:
            kw["image"] = Image(header=self.image.header, width=self.W, height=self.H, encoding="bgr8",
                                step=3 * self.W, data=bytes(10))  # truncated data
        else:
            kw["expression"] = "xyzzy plugh " * int(self.rng.integers(1, 4))
        return kw, kind

    def next(self):
        if self.rng.random() < 0.5:
            return self.good(), True, "good"
        kw, kind = self.bad()
        return kw, False, f"bad#{kind}"


class GroundingSoak(unittest.TestCase):
    def test_thousand_requests(self):
        rospy.init_node("test_fault_grounding_soak")
        n, warm = rospy.get_param("~requests", 1000), rospy.get_param("~warmup", 100)
        bound_mb, every = rospy.get_param("~max_rss_growth_mb", 60.0), rospy.get_param("~rss_every", 50)
        rospy.wait_for_service("/ingress/ground", 240)
        ground = rospy.ServiceProxy("/ingress/ground", Ground, persistent=True)
        gen = Requests(rospy.get_param("~seed", 0))
        failures, counts = [], {"good": 0, "bad": 0}
        for _ in range(warm):
            kw, _, _ = gen.next()
            ground(**kw)
        t0 = time.monotonic()
        series = []  # RSS (MB) every `every` requests: a leak climbs, heap churn wobbles around a level
        for i in range(n):
            if i % every == 0:
                series.append(server_rss_kb() / 1024.0)
            kw, good, what = gen.next()
            r = ground(**kw)
            counts["good" if good else "bad"] += 1
            if good != r.success or (not good and not r.message) or (not good and r.referred_idx != -1):
                failures.append((i, what, kw["expression"][:30], r.success, r.message[:80]))
        seconds = time.monotonic() - t0 - 0.5 * len(series)
        series.append(server_rss_kb() / 1024.0)
        # one reading swings by +-20 MB with the heap's churn: compare the median level of the first and last fifth
        k = max(1, len(series) // 5)
        start, end = float(np.median(series[:k])), float(np.median(series[-k:]))
        growth_mb = end - start
        figures = {"requests": n, "warmup": warm, **counts, "seconds": round(seconds, 1),
                   "ms_per_request": round(1000 * seconds / n, 1), "rss_start_mb": round(start, 1),
                   "rss_end_mb": round(end, 1), "rss_growth_mb": round(growth_mb, 2),
                   "max_rss_growth_mb": bound_mb, "wrong_answers": len(failures),
                   f"rss_every_{every}_mb": [round(x, 1) for x in series]}
        out = ROOT / "build" / "test_figures"
        out.mkdir(parents=True, exist_ok=True)
        (out / "grounding_soak.json").write_text(json.dumps(figures, indent=1) + "\n")
        print("grounding soak:", json.dumps(figures))
        self.assertEqual(failures, [], f"{len(failures)} wrong answers, first: {failures[:5]}")
        self.assertLess(growth_mb, bound_mb, figures)


if __name__ == "__main__":
    rostest.rosrun("ingress_ros1", "fault_grounding_soak", GroundingSoak)
