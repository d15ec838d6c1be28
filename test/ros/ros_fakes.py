"""Shared pieces of the bag and fault rostests: fake /mico/* action servers, the committed bag's camera frames
republished with fresh stamps, and a listener on the dialogue's and grounding server's output topics."""
import threading
import time
from pathlib import Path

import actionlib
import rosbag
import rospy
from std_msgs.msg import String

from ingress_ros1.msg import PickUpAction, PickUpResult, PointAtAction, PointAtResult, PutItAction, PutItResult

BAG = Path(__file__).resolve().parents[1] / "data" / "replay_inputs.bag"
CAMERA_TOPICS = ("/kinect2/qhd/image_color_rect", "/kinect2/qhd/image_depth_rect", "/kinect2/qhd/camera_info")


class FakeArm:
    """/mico/point_at, pick_up and put_it servers that succeed after `seconds` (or `duration(action, box)`),
    recording (action, box) per goal and the actions that were preempted."""

    def __init__(self, seconds=0.2, duration=None):
        self.goals, self.preempted = [], []
        self.duration = duration or (lambda name, box: seconds)
        self.servers = [actionlib.SimpleActionServer(name, typ, execute_cb=self._exec(name, res), auto_start=False)
                        for name, typ, res in (("/mico/point_at", PointAtAction, PointAtResult),
                                               ("/mico/pick_up", PickUpAction, PickUpResult),
                                               ("/mico/put_it", PutItAction, PutItResult))]
        for s in self.servers:
            s.start()

    def _exec(self, name, result_type):
        def run(goal):
            self.goals.append((name, list(goal.box)))
            server = next(s for s in self.servers if s.action_server.ns == name)
            end = time.monotonic() + self.duration(name, list(goal.box))
            while time.monotonic() < end and not rospy.is_shutdown():
                if server.is_preempt_requested():
                    self.preempted.append(name)
                    server.set_preempted(result_type(success=False, message="preempted"))
                    return
                time.sleep(0.02)
            server.set_succeeded(result_type(success=True, message=""))
        return run


def bag_messages(bag=BAG):
    """[(topic, msg, bag time in s)] of the committed bag, in time order."""
    with rosbag.Bag(str(bag)) as b:
        return [(topic, msg, t.to_sec()) for topic, msg, t in b.read_messages()]


class BagCamera:
    """Publishes the bag's first camera frame on the Kinect topics every `period` s with a fresh stamp, until stop()."""

    def __init__(self, period=0.2):
        first = {}
        for topic, msg, _ in bag_messages():
            if topic in CAMERA_TOPICS and topic not in first:
                first[topic] = msg
        self.msgs = [first[t] for t in CAMERA_TOPICS]
        self.pubs = [rospy.Publisher(t, type(m), queue_size=1) for t, m in zip(CAMERA_TOPICS, self.msgs)]
        self.period, self.timer = period, None

    def start(self):
        self.timer = rospy.Timer(rospy.Duration(self.period), self._publish)

    def stop(self):
        if self.timer is not None:
            self.timer.shutdown()
            self.timer = None

    def _publish(self, _event=None):
        stamp = rospy.Time.now()
        for pub, msg in zip(self.pubs, self.msgs):
            msg.header.stamp = stamp
            pub.publish(msg)


class Listener:
    """Records /ingress/say, /ingress/dialogue_state and /ingress/grounding_result; wait() blocks on a predicate."""

    def __init__(self):
        self.said, self.states, self.results, self.stamps = [], [], [], []
        self.cv = threading.Condition()
        for topic, attr in (("/ingress/say", "said"), ("/ingress/dialogue_state", "states"),
                            ("/ingress/grounding_result", "results")):
            rospy.Subscriber(topic, String, self._on(attr), queue_size=50)
        self.utter = rospy.Publisher("/ingress/utterance", String, queue_size=5)

    def _on(self, attr):
        def cb(msg):
            with self.cv:
                getattr(self, attr).append(msg.data)
                self.stamps.append(time.monotonic())
                self.cv.notify_all()
        return cb

    def say(self, words):
        self.utter.publish(String(words))

    def wait(self, pred, timeout, what=""):
        end = time.monotonic() + timeout
        with self.cv:
            while not pred() and time.monotonic() < end:
                self.cv.wait(0.1)
            ok = pred()
        assert ok, f"timed out ({timeout:.0f} s) waiting for {what}; said={self.said} states={self.states}"

    def wait_quiet(self, quiet_s, timeout, resting=("idle", "done", "error", "waiting_for_answer")):
        """Until the dialogue rests in one of `resting` and nothing was heard for quiet_s."""
        def settled():
            last = self.stamps[-1] if self.stamps else 0.0
            return bool(self.states) and self.states[-1] in resting and time.monotonic() - last > quiet_s
        self.wait(settled, timeout, "the dialogue to settle")

    def wait_connected(self, timeout=30.0):
        end = time.monotonic() + timeout
        while self.utter.get_num_connections() == 0 and time.monotonic() < end:
            time.sleep(0.1)
        assert self.utter.get_num_connections() > 0, "dialogue_manager does not listen on /ingress/utterance"
