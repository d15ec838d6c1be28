"""camera_tf node: the camera's pose on a real robot as a static tf (parent -> the camera's optical frame), given
as the camera position and a point its optical axis passes through, the way one measures it on a table."""
from __future__ import annotations

import numpy as np
import rospy
import tf2_ros

from ..errors import InputError
from ..geometry import look_at
from .node_util import run_node
from .tf_frames import transform


def vector3(value, name: str) -> np.ndarray:
    """Three finite numbers from a list or a whitespace-separated string (as a launch argument passes them)."""
    parts = value.split() if isinstance(value, str) else value
    try:
        v = np.array([float(x) for x in parts], float)
    except (TypeError, ValueError):
        raise InputError(f"parameter {name} must be three numbers 'x y z' (m), got {value!r}") from None
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise InputError(f"parameter {name} must be three finite numbers 'x y z' (m), got {value!r}")
    return v


def camera_transform(parent: str, child: str, xyz, target, stamp=None):
    """The static transform parent -> child of an optical frame (z forward, x right, y down) at `xyz` looking at
    `target` (both in the parent frame); z up in the parent is the image's up."""
    eye, tgt = vector3(xyz, "~xyz"), vector3(target, "~target")
    axis = tgt - eye
    if np.linalg.norm(axis) < 1e-6 or np.linalg.norm(np.cross(axis, [0, 0, 1])) < 1e-6 * np.linalg.norm(axis):
        raise InputError(f"~target {tgt.tolist()} must differ from ~xyz {eye.tolist()} and not be straight below"
                         " or above it (the image's up is the parent's z)")
    R, t = look_at(eye, tgt)
    return transform(parent, child, R, t, stamp)


def _publish() -> tf2_ros.StaticTransformBroadcaster:
    """The camera's static transform from the node's parameters, sent; a missing or bad one is an InputError."""
    try:
        xyz, target = rospy.get_param("~xyz"), rospy.get_param("~target")
    except KeyError as e:
        raise InputError(f"parameter {e} is not set") from None
    tf = camera_transform(rospy.get_param("~parent", "mico_base"),
                          rospy.get_param("~child", "kinect2_rgb_optical_frame"), xyz, target)
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    broadcaster.sendTransform(tf)
    rospy.loginfo("camera_tf: %s -> %s published", tf.header.frame_id, tf.child_frame_id)
    return broadcaster


def main() -> None:
    run_node("camera_tf", _publish)
