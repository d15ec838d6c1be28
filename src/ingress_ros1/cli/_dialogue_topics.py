"""Shared by `./ingress say` and `./ingress chat`: a small ROS client of the dialogue topics."""
from __future__ import annotations

import queue
import time

from ..errors import InputError


class DialogueClient:
    """Publishes the user's lines on the utterance topic and queues the robot's lines and states."""

    def __init__(self, name: str, connect_timeout: float = 10.0):
        import rosgraph
        if not rosgraph.is_master_online():
            raise InputError("no ROS master is running (start roscore or a launch file first)")
        import rospy
        from std_msgs.msg import String

        from .. import config
        t = config.load("dialogue")["topics"]
        rospy.init_node(name, anonymous=True, disable_signals=True)
        self.lines: "queue.Queue[tuple]" = queue.Queue()
        self._String = String
        rospy.Subscriber(t["say"], String, lambda m: self.lines.put(("say", m.data)), queue_size=20)
        rospy.Subscriber(t["state"], String, lambda m: self.lines.put(("state", m.data)), queue_size=20)
        self.pub = rospy.Publisher(t["utterance"], String, queue_size=5)
        end = time.monotonic() + connect_timeout
        while self.pub.get_num_connections() == 0 and time.monotonic() < end:
            time.sleep(0.05)
        if self.pub.get_num_connections() == 0:
            raise InputError(f"nobody listens on {t['utterance']} (is dialogue.launch running?)")
        time.sleep(0.2)  # let the subscriptions connect too

    def send(self, text: str) -> None:
        self.pub.publish(self._String(text))

    def replies(self, timeout: float, settle: float):
        """(kind, text) pairs: waits up to `timeout` for the first robot line, then `settle` for more."""
        end, got = time.monotonic() + timeout, False
        while True:
            left = end - time.monotonic()
            if left <= 0:
                return
            try:
                kind, text = self.lines.get(timeout=left)
            except queue.Empty:
                return
            yield kind, text
            if kind == "say" and not got:
                got, end = True, time.monotonic() + settle
            elif kind == "say":
                end = time.monotonic() + settle
