"""dialogue_manager node: /ingress/utterance in, /ingress/say and /ingress/dialogue_state out; the DialogueManager's
ground/point/pick/put calls go to /ingress/ground and the /mico/* actions on a camera snapshot taken per command."""
from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass
from typing import Callable, Optional

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String

from ..dialogue import phrases
from ..dialogue.manager import DialogueManager
from ..dialogue.types import ArmTarget, DialogueIO, GroundAnswer, GroundQuery, Outcome, Settings
from ..errors import InputError
from .node_util import Latest, node_config, publish, route_log, run_node


@dataclass
class Scene:
    """The camera frames of one moment: every box of a task refers to `image`, every arm goal carries `depth`."""
    image: Image
    depth: Optional[Image]
    info: Optional[CameraInfo]


class DialogueNode:
    def __init__(self):
        self.cfg = node_config("dialogue")
        t, m = self.cfg["topics"], self.cfg["manager"]
        self.wait_s, self.max_age = float(m["server_wait_s"]), float(m["max_frame_age_s"])
        self.retry_wait_s = float(m["ground_retry_wait_s"])
        self.point_timeout_s = float(m["point_timeout_s"])
        self.fresh_wait_s = float(m["fresh_frame_wait_s"])
        self.arm_done = 0.0  # when the last arm action ended (ROS time, s): frames from before may show it moving
        self.method = str(m.get("method") or "")
        self.latest = Latest()
        for key, topic, typ in (("image", t["image"], Image), ("depth", t["depth"], Image),
                                ("info", t["camera_info"], CameraInfo)):
            self.latest.subscribe(key, topic, typ, buff_size=2 ** 24)
        self.pub_say = rospy.Publisher(t["say"], String, queue_size=20)
        self.pub_state = rospy.Publisher(t["state"], String, queue_size=5, latch=True)
        from ingress_ros1.msg import PickUpAction, PointAtAction, PutItAction
        from ingress_ros1.srv import Ground
        self.ground_srv = rospy.ServiceProxy("ingress/ground", Ground)  # relative names: remappable, namespaceable
        self.clients = {"point": actionlib.SimpleActionClient("mico/point_at", PointAtAction),
                        "pick": actionlib.SimpleActionClient("mico/pick_up", PickUpAction),
                        "put": actionlib.SimpleActionClient("mico/put_it", PutItAction)}
        io = DialogueIO(say=self._say, publish_state=lambda s: publish(self.pub_state, String(s)),
                        snapshot=self._snapshot, ground=self._ground, point=self._arm("point"),
                        pick=self._arm("pick"), put=self._arm("put"), cancel_arm=self._cancel,
                        now=lambda: rospy.get_time())
        self.manager = DialogueManager(io, Settings.from_config(m))
        self.pub_state.publish(String("idle"))
        rospy.Subscriber(t["utterance"], String, lambda msg: self.manager.post_utterance(msg.data), queue_size=20)
        self.tick_s = float(m["tick_s"])
        rospy.loginfo("dialogue_manager: listening on %s", t["utterance"])

    def _say(self, text: str) -> None:
        rospy.loginfo("robot says: %s", text)
        publish(self.pub_say, String(text))

    def _snapshot(self) -> Scene:
        end = time.monotonic() + self.fresh_wait_s
        while True:  # a frame taken after the arm last stopped: one from before may show it moving over the table
            img, depth, info = self.latest.get("image", "depth", "info")
            if (img is not None and img.header.stamp.to_sec() >= self.arm_done) or time.monotonic() >= end \
                    or rospy.is_shutdown():
                break
            time.sleep(0.05)
        if img is None:
            raise InputError(phrases.no_camera_image(self.cfg['topics']['image']))
        if img.header.stamp.to_sec() > 0 and (rospy.Time.now() - img.header.stamp).to_sec() > self.max_age:
            raise InputError(phrases.IMAGE_TOO_OLD)
        return Scene(img, depth, info)

    # ---- grounding: a blocking service call in its own thread, the answer posted back ---------------------
    def _ground(self, q: GroundQuery, done: Callable[[GroundAnswer], None]) -> None:
        threading.Thread(target=self._ground_call, args=(q, done), daemon=True).start()

    def _ground_call(self, q: GroundQuery, done) -> None:
        from ingress_ros1.srv import GroundRequest
        s: Scene = q.scene
        req = GroundRequest(image=s.image, expression=q.expression, method=self.method,
                            boxes=[float(v) for b in (q.boxes or []) for v in b],
                            candidate_idxs=list(q.candidate_idxs), excluded_idxs=list(q.excluded_idxs))
        if s.depth is not None:
            req.depth = s.depth
        if s.info is not None:
            req.camera_info = s.info
        try:
            self.ground_srv.wait_for_service(self.wait_s)
            r = self.ground_srv(req)
        except (rospy.ROSException, rospy.ServiceException):
            # the grounding node died (it respawns): say so, wait for it to come back, ask once more
            self._say(phrases.RETRYING)
            try:
                self.ground_srv.wait_for_service(self.retry_wait_s)
                r = self.ground_srv(req)
            except (rospy.ROSException, rospy.ServiceException) as e:
                return done(GroundAnswer(False, phrases.grounding_down(e)))
        flat = list(r.boxes)
        boxes = [flat[i:i + 4] for i in range(0, len(flat) - 3, 4)]
        done(GroundAnswer(r.success, r.message, r.referred_idx, r.is_ambiguous, list(r.candidate_idxs), r.question,
                          r.question_idx, boxes, r.question_words))

    # ---- arm: actionlib goals, results posted back from actionlib's done callback ---------------------------------
    def _arm(self, kind: str):
        def start(target: ArmTarget, done: Callable[[Outcome], None]) -> None:
            from ingress_ros1.msg import PickUpGoal, PointAtGoal, PutItGoal
            client = self.clients[kind]
            if not client.wait_for_server(rospy.Duration(self.wait_s)):
                return done(Outcome(False, phrases.arm_action_down(kind)))
            s: Scene = target.scene
            box = [int(round(v)) for v in target.box]
            extra = {"depth": s.depth} if s.depth is not None else {}
            if s.info is not None:
                extra["camera_info"] = s.info
            if kind != "point":
                self._finish_pointing()
            goal = {"point": lambda: PointAtGoal(box=box, **extra), "pick": lambda: PickUpGoal(box=box, **extra),
                    "put": lambda: PutItGoal(box=box, relation=target.relation, **extra)}[kind]()

            def finished(status, result):
                self.arm_done = rospy.get_time()
                ok = status == GoalStatus.SUCCEEDED and result is not None and result.success
                msg = (result.message if result is not None else "") or GoalStatus.to_string(status).lower()
                done(Outcome(ok, msg))
            client.send_goal(goal, done_cb=finished)
        return start

    def _finish_pointing(self) -> None:
        """The executor runs one action at a time: a pointing gesture still going is let finish (it is short)
        before a pick or put, and stopped only if it outlasts point_timeout_s."""
        client = self.clients["point"]
        if client.gh is not None and client.simple_state != actionlib.SimpleGoalState.DONE:  # also while cancelling
            if not client.wait_for_result(rospy.Duration(self.point_timeout_s)):
                client.cancel_goal()
                client.wait_for_result(rospy.Duration(5.0))
            rospy.sleep(0.5)  # the executor frees the arm just after it sends the result

    def _cancel(self) -> None:
        for kind, client in self.clients.items():
            if client.gh is not None and client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE):
                rospy.loginfo("dialogue_manager: cancelling the %s goal", kind)
                client.cancel_goal()

    def spin(self) -> None:
        self.manager.run(rospy.is_shutdown, self.tick_s)


def _build() -> "DialogueNode":
    route_log("ingress.dialogue", level=logging.INFO)
    return DialogueNode()


def main() -> None:
    run_node("dialogue_manager", _build, spin=DialogueNode.spin)
