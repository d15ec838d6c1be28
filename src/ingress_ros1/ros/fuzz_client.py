"""Runs evaluation.reliability cases against the real /ingress/ground service (image, depth and intrinsics in the
request), and reads grounding_server's resident memory; used by the grounding_fuzz rostest and `ingress soak`."""
from __future__ import annotations

import time
import xmlrpc.client
from pathlib import Path
from typing import Dict, Optional

import numpy as np
import rosgraph
import rospy
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Header

from ..evaluation.reliability import Case, Outcome
from .image_msgs import camera_info_msg, to_image_msg

FRAME = "kinect2_rgb_optical_frame"


def node_rss_mb(node: str = "/grounding_server", caller: str = "/ingress_fuzz") -> float:
    """The node's resident set size (MB): its pid from the node's XML-RPC getPid, VmRSS from /proc."""
    uri = rosgraph.Master(caller).lookupNode(node)
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(caller)
    if code != 1:
        raise RuntimeError(f"{node} does not answer getPid")
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    raise RuntimeError(f"no VmRSS for {node} (pid {pid})")


class FuzzClient:
    """One persistent /ingress/ground proxy; messages of an image are built once and reused."""

    def __init__(self, timeout: float = 240.0):
        from ingress_ros1.srv import Ground
        rospy.wait_for_service("/ingress/ground", timeout)
        self.srv = rospy.ServiceProxy("/ingress/ground", Ground, persistent=True)
        self._msgs: Dict[tuple, object] = {}

    def _image(self, a: np.ndarray, enc: str) -> Image:
        key = (id(a), enc)
        if key not in self._msgs:
            self._msgs[key] = (a, to_image_msg(a, enc, Header(frame_id=FRAME)))
        return self._msgs[key][1]

    def request(self, c: Case) -> dict:
        h = Header(frame_id=FRAME)
        rgb = c.rgb
        img = self._image(rgb, "rgb8") if rgb.ndim == 3 else self._image(rgb, "mono8")
        kw = dict(image=img, expression=c.expression, method=c.method,
                  candidate_idxs=[int(i) for i in c.candidate_idxs if -2 ** 31 <= int(i) < 2 ** 31],
                  excluded_idxs=[int(i) for i in c.excluded_idxs if -2 ** 31 <= int(i) < 2 ** 31])
        if c.boxes is not None:
            kw["boxes"] = np.asarray(c.boxes, np.float32).reshape(-1).tolist()
        if c.depth is not None:
            kw["depth"] = self._image(c.depth, "32FC1")
        if c.camera is not None:
            info = camera_info_msg(c.camera, h)
            kw["camera_info"] = info
        if c.ros:
            _mutate(c.ros, kw, h)
        return kw

    def run(self, c: Case) -> Outcome:
        kw = self.request(c)
        t0 = time.perf_counter()
        try:
            r = self.srv(**kw)
        except (rospy.ServiceException, OSError) as e:  # no answer: the node died or dropped the call
            return Outcome(False, f"{type(e).__name__}: {e}", crashed=True, ms=1000 * (time.perf_counter() - t0))
        return Outcome(bool(r.success), r.message, int(r.referred_idx), bool(r.is_ambiguous), list(r.candidate_idxs),
                       ms=1000 * (time.perf_counter() - t0))


def _mutate(kind: str, kw: dict, h: Header) -> None:
    """The message-level mutations of reliability._ROS_ONLY."""
    img = kw["image"]
    if kind == "ros_image_truncated":
        kw["image"] = Image(header=img.header, width=img.width, height=img.height, encoding=img.encoding,
                            step=img.step, data=bytes(img.data[:100]))
    elif kind == "ros_image_encoding":
        kw["image"] = Image(header=img.header, width=img.width, height=img.height, encoding="yuv422_weird",
                            step=img.step, data=img.data)
    elif kind == "ros_depth_encoding" and "depth" in kw:
        d = kw["depth"]
        kw["depth"] = Image(header=d.header, width=d.width, height=d.height, encoding="64FC1", step=d.step, data=d.data)
    elif kind == "ros_info_k_nan" and "camera_info" in kw:
        kw["camera_info"].K = [float("nan")] * 9
    elif kind == "ros_info_zero" and "camera_info" in kw:
        kw["camera_info"] = CameraInfo(header=h, width=0, height=0)
    elif kind == "ros_depth_16u_far" and "depth" in kw:
        d = kw["depth"]
        kw["depth"] = to_image_msg(np.full((d.height, d.width), 65535, np.uint16), "16UC1", d.header)
    elif kind == "ros_boxes_not_multiple_of_4":
        kw["boxes"] = list(kw.get("boxes") or [1.0, 2.0, 30.0])[:-1] or [1.0]
    else:
        kw["expression"] = ""  # the mutation does not apply to this request: still a bad one


def rss_or_none() -> Optional[float]:
    try:
        return node_rss_mb()
    except (RuntimeError, OSError, rosgraph.MasterError):
        return None
