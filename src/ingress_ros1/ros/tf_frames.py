"""Rotation/translation <-> geometry_msgs TransformStamped: the static frames the simulator publishes, and 4x4
matrices of the transforms nodes look up in tf2."""
from __future__ import annotations

import numpy as np
import rospy
from geometry_msgs.msg import TransformStamped


def quaternion_from_matrix(R: np.ndarray):
    """(x, y, z, w) of a proper rotation matrix."""
    m = np.asarray(R, float)
    w = np.sqrt(max(0.0, 1 + m[0, 0] + m[1, 1] + m[2, 2])) / 2
    x = np.sqrt(max(0.0, 1 + m[0, 0] - m[1, 1] - m[2, 2])) / 2
    y = np.sqrt(max(0.0, 1 - m[0, 0] + m[1, 1] - m[2, 2])) / 2
    z = np.sqrt(max(0.0, 1 - m[0, 0] - m[1, 1] + m[2, 2])) / 2
    x = np.copysign(x, m[2, 1] - m[1, 2])
    y = np.copysign(y, m[0, 2] - m[2, 0])
    z = np.copysign(z, m[1, 0] - m[0, 1])
    return x, y, z, w


def transform(parent: str, child: str, R: np.ndarray, t, stamp=None) -> TransformStamped:
    msg = TransformStamped()
    msg.header.stamp = stamp if stamp is not None else rospy.Time.now()  # Time(0) is falsy but valid
    msg.header.frame_id, msg.child_frame_id = parent, child
    msg.transform.translation.x, msg.transform.translation.y, msg.transform.translation.z = map(float, t)
    q = quaternion_from_matrix(R)
    msg.transform.rotation.x, msg.transform.rotation.y, msg.transform.rotation.z, msg.transform.rotation.w = q
    return msg


def yaw_matrix(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def matrix_from_transform(tf: TransformStamped) -> np.ndarray:
    """4x4 homogeneous matrix of a looked-up transform (child frame -> parent frame)."""
    q, p = tf.transform.rotation, tf.transform.translation
    x, y, z, w = q.x, q.y, q.z, q.w
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    T[:3, 3] = [p.x, p.y, p.z]
    return T
