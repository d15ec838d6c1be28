"""grounding_server node: /ingress/ground on the latest Kinect frame (or a given image), with annotated-image
and marker output. Models load once at start-up; bad requests get success=false and a message."""
from __future__ import annotations

import collections
import concurrent.futures
import ctypes
import ctypes.util
import itertools
import json
import threading
import time
from typing import Deque, Dict, Optional, Tuple

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PointStamped
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Header, String
from visualization_msgs.msg import Marker, MarkerArray

from ..errors import InputError
from ..grounding import perspective
from ..grounding.pipeline import Grounder
from ..grounding.self_filter import remove_robot
from ..grounding.types import GroundingRequest, GroundingResult
from ..grounding.visualise import annotate
from ..grounding.validation import clean_expression
from ..grounding.words import strip_commands
from .image_msgs import depth_from_msg, intrinsics_from_msg, rgb_from_msg, to_image_msg
from .node_util import Latest, node_config, publish, run_node
from .tf_frames import matrix_from_transform


class GroundingServer:
    def __init__(self):
        self.cfg = node_config("grounding")
        self.ros = self.cfg["ros"]
        t0 = time.time()
        # every torch call of the node runs on this one thread: torch's OpenMP pool belongs to the thread that made
        # it, and queries from rospy's callback threads beside it ran 2x slower (24 -> 50 ms at 20 objects)
        self.torch_thread = concurrent.futures.ThreadPoolExecutor(1, thread_name_prefix="grounding_torch")
        self.grounder = self.torch_thread.submit(Grounder, self.cfg).result()
        rospy.loginfo("grounding_server: models loaded in %.1f s", time.time() - t0)
        self.lock = threading.Lock()  # guards the depth frames
        self.latest = Latest()
        # the last few depth frames: the colour frame of a moment can arrive before its depth frame
        self.depths: Deque[Image] = collections.deque(maxlen=int(self.ros["depth_frames_kept"]))
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self._warned_self_filter = False
        self.latest.subscribe("image", self.ros["image_topic"], Image, buff_size=2 ** 24)
        rospy.Subscriber(self.ros["depth_topic"], Image, self._keep_depth, queue_size=1, buff_size=2 ** 24)
        self.latest.subscribe("info", self.ros["info_topic"], CameraInfo)
        self.pub_img = rospy.Publisher("ingress/grounding_image", Image, queue_size=1, latch=True)
        self.pub_markers = rospy.Publisher("ingress/grounding_markers", MarkerArray, queue_size=1, latch=True)
        self.pub_result = rospy.Publisher("ingress/grounding_result", String, queue_size=10)
        from ingress_ros1.srv import Ground, GroundResponse
        self._resp = GroundResponse
        self.picture, self.picture_cv = None, threading.Condition()
        threading.Thread(target=self._draw_pictures, name="grounding_pictures", daemon=True).start()
        self.trim_every, self.served, self.trim_due = int(self.ros["trim_every"]), itertools.count(1), threading.Event()
        if self.trim_every > 0:
            threading.Thread(target=self._trim_heap, name="grounding_trim", daemon=True).start()
        rospy.Service("ingress/ground", Ground, self.on_ground)
        rospy.loginfo("grounding_server: /ingress/ground ready")

    def _keep_depth(self, msg: Image) -> None:
        with self.lock:
            self.depths.append(msg)

    def _depth_for(self, img: Image) -> Optional[Image]:
        """The depth frame of the same moment as `img` (stamps within 0.5 s), waiting up to depth_wait_s for it to
        arrive; None if none comes (then grounding runs without depth)."""
        end = time.monotonic() + float(self.ros["depth_wait_s"])
        while True:
            with self.lock:
                near = [d for d in self.depths if abs((d.header.stamp - img.header.stamp).to_sec()) <= 0.5]
            if near:
                return min(near, key=lambda d: abs((d.header.stamp - img.header.stamp).to_sec()))
            if time.monotonic() > end or rospy.is_shutdown():
                return None
            time.sleep(0.02)

    def _request(self, req) -> Tuple[GroundingRequest, str]:
        """The core's request and the image's frame id. Everything of one call stays in its locals: rospy serves
        calls on several threads at once."""
        if req.image.width == 0:
            img, info = self.latest.get("image", "info")
            if img is None:
                topic = rospy.resolve_name(self.ros["image_topic"])
                raise InputError(f"no image was given and none has arrived on {topic}")
            age = (rospy.Time.now() - img.header.stamp).to_sec()
            if age > float(self.ros["max_image_age_s"]):
                raise InputError(f"no recent image: the latest camera frame is {age:.1f} s old "
                                 f"(max_image_age_s is {self.ros['max_image_age_s']})")
            depth = self._depth_for(img)  # depth from another moment than the colour frame is not used
        else:
            img, depth, info = req.image, (req.depth if req.depth.width else None), req.camera_info
        rgb = rgb_from_msg(img)
        d = depth_from_msg(depth) if depth is not None else None
        K = intrinsics_from_msg(info) if info is not None and info.width else None
        if d is not None and K is not None:  # the camera sees the robot: tf says where it was at the image's stamp
            d = remove_robot(d, K, self._robot_segments(img.header.frame_id, img.header.stamp),
                             float(self.ros["self_filter_radius"]))
        boxes = np.asarray(req.boxes, np.float64) if len(req.boxes) else None
        frame_id = img.header.frame_id or "kinect2_rgb_optical_frame"
        return GroundingRequest(rgb, req.expression, d, K, boxes, list(req.candidate_idxs), list(req.excluded_idxs),
                                self._viewpoints(frame_id, req.expression)), frame_id

    def _robot_segments(self, cam_frame: str, stamp):
        """The robot's link segments in the camera frame at the image's stamp (an unstamped image: the latest).
        No waiting: robot_state_publisher keeps the buffer current, and a robot-less setup must not slow down."""
        links = self.ros.get("self_filter_links") or []
        names = sorted({n for pair in links for n in pair})
        pos = {}
        for n in names:
            try:
                tf = self.tf.lookup_transform(cam_frame or "kinect2_rgb_optical_frame", n, stamp)
                pos[n] = matrix_from_transform(tf)[:3, 3]
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
                continue
        missing = [n for n in names if n not in pos]
        if missing and not self._warned_self_filter:
            rospy.logwarn("grounding_server: no tf for %s: the robot is not filtered out of the depth",
                          ", ".join(missing))
            self._warned_self_filter = True
        return [(pos[a], pos[b]) for a, b in links if a in pos and b in pos]

    def _viewpoints(self, cam_frame: str, expression: str) -> Dict[str, np.ndarray]:
        """tf transforms camera -> the viewpoint the expression names (looked up only then: tf waits cost time)."""
        text = clean_expression(expression, int(self.cfg["max_expression_chars"]))  # length cap before any parsing
        view, _ = perspective.detect(strip_commands(text, self.grounder.commands), self.cfg["perspective"])
        out = {}
        for name, frame in (("user_view", self.ros["user_frame"]), ("robot_view", self.ros["robot_frame"])):
            if name != view:
                continue
            try:
                tf = self.tf.lookup_transform(frame, cam_frame, rospy.Time(0), rospy.Duration(self.ros["tf_timeout_s"]))
                out[name] = matrix_from_transform(tf)
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
                pass
        return out

    def on_ground(self, req):
        if self.trim_every > 0 and next(self.served) % self.trim_every == 0:  # (next() on a count is atomic)
            self.trim_due.set()
        try:
            g, frame_id = self._request(req)
            t0 = time.perf_counter()
            res = self.torch_thread.submit(self.grounder.ground, g, req.method or "ingress").result()
            seconds = time.perf_counter() - t0
        except InputError as e:
            rospy.logwarn("ground(%r): %s", req.expression[:80], e)
            return self._resp(success=False, message=str(e), referred_idx=-1, question_idx=-1)
        except Exception as e:  # a bug must not take the service down; say what happened
            rospy.logerr("ground(%r) failed: %r", req.expression[:80], e)
            return self._resp(success=False, message=f"internal error: {e!r}", referred_idx=-1, question_idx=-1)
        header = Header(stamp=rospy.Time.now(), frame_id=frame_id)
        self._publish(g, res, header)
        with self.picture_cv:  # drawn by a worker: the ~20 ms picture never delays the answer
            self.picture = (g, res, header)
            self.picture_cv.notify()
        return self._to_response(res, seconds, frame_id)

    def _trim_heap(self) -> None:
        """Hands the heap pages freed by past requests back to the system (glibc's malloc_trim), off the answer's
        path: images in requests, decoded on rospy's threads, leave freed pages in many malloc arenas."""
        name = ctypes.util.find_library("c")
        trim = getattr(ctypes.CDLL(name), "malloc_trim", None) if name else None
        if trim is None:
            rospy.logwarn("grounding_server: no malloc_trim in this C library; freed memory stays with the node")
            return
        while not rospy.is_shutdown():
            self.trim_due.wait()
            self.trim_due.clear()
            trim(0)

    def _draw_pictures(self) -> None:
        """Publishes the annotated picture of the latest answer; one superseded before it was drawn is skipped
        (every answer is still on /ingress/grounding_result), so a burst of requests cannot pile up images."""
        while not rospy.is_shutdown():
            with self.picture_cv:
                if self.picture is None:
                    self.picture_cv.wait(0.5)
                    continue
                (g, res, header), self.picture = self.picture, None
            if not publish(self.pub_img, to_image_msg(annotate(g.rgb, res, g.expression), "rgb8", header)):
                return

    def _to_response(self, res: GroundingResult, seconds: float, frame_id: str):
        pt = PointStamped(header=Header(stamp=rospy.Time.now(), frame_id=frame_id))
        if res.point:
            pt.point.x, pt.point.y, pt.point.z = res.point
        return self._resp(success=True, message=res.message, referred_idx=res.referred_idx,
                          is_ambiguous=res.is_ambiguous, candidate_idxs=res.candidate_idxs, question=res.question,
                          question_words=res.question_words,
                          question_idx=res.question_idx, boxes=np.asarray(res.boxes, np.float32).reshape(-1).tolist(),
                          captions=res.captions, cel=res.cel, meteor=res.meteor, relevant_idxs=res.relevant_idxs,
                          viewpoint=res.viewpoint, expression_used=res.expression_used, has_point=res.point is not None,
                          point=pt, seconds=seconds, probabilities=res.probabilities,
                          words_mapped=[f"{k} -> {v}" for k, v in res.words_mapped.items()],
                          words_unknown=res.words_unknown)

    def _publish(self, g: GroundingRequest, res: GroundingResult, header: Header) -> None:
        """The result as JSON (for rosbag) and the RViz markers; the picture is drawn by _draw_pictures."""
        d = res.to_dict()
        d.pop("timings")
        d["expression"] = g.expression
        publish(self.pub_result, String(json.dumps(d)))
        markers = MarkerArray([Marker(header=header, action=Marker.DELETEALL)])
        if res.point:
            m = Marker(header=header, ns="ingress", id=1, type=Marker.SPHERE, action=Marker.ADD)
            m.pose.position.x, m.pose.position.y, m.pose.position.z = res.point
            m.pose.orientation.w = 1.0
            m.scale.x = m.scale.y = m.scale.z = 0.05
            m.color.r, m.color.a = 1.0, 0.8
            t = Marker(header=header, ns="ingress", id=2, type=Marker.TEXT_VIEW_FACING, action=Marker.ADD)
            t.pose = m.pose
            t.pose.position.y -= 0.08
            t.scale.z = 0.04
            t.color.r = t.color.g = t.color.b = t.color.a = 1.0
            t.text = res.question or res.captions[res.referred_idx]
            markers.markers += [m, t]
        publish(self.pub_markers, markers)


def main() -> None:
    run_node("grounding_server", GroundingServer)
