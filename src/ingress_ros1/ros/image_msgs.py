"""numpy <-> sensor_msgs conversions (Image, CameraInfo) without cv_bridge, for the encodings the Kinect2
driver uses."""
from __future__ import annotations

import numpy as np
from sensor_msgs.msg import CameraInfo, Image

from ..errors import InputError
from ..geometry import Intrinsics

_DTYPES = {"rgb8": (np.uint8, 3), "bgr8": (np.uint8, 3), "mono8": (np.uint8, 1), "16UC1": (np.uint16, 1),
           "32FC1": (np.float32, 1)}


def to_image_msg(arr: np.ndarray, encoding: str, header) -> Image:
    dtype, ch = _DTYPES[encoding]
    a = np.ascontiguousarray(arr, dtype=dtype)
    msg = Image(header=header, height=a.shape[0], width=a.shape[1], encoding=encoding, is_bigendian=0)
    msg.step = a.shape[1] * ch * a.dtype.itemsize
    msg.data = a.tobytes()
    return msg


def rgb_from_msg(msg: Image) -> np.ndarray:
    """An RGB uint8 array from an rgb8/bgr8/mono8 Image; other encodings are bad input."""
    if msg.encoding not in ("rgb8", "bgr8", "mono8"):
        raise InputError(f"unsupported image encoding '{msg.encoding}' (use rgb8, bgr8 or mono8)")
    a = _array(msg)
    if msg.encoding == "mono8":
        return np.repeat(a[:, :, None], 3, axis=2)
    return a[:, :, ::-1].copy() if msg.encoding == "bgr8" else a


def depth_from_msg(msg: Image) -> np.ndarray:
    """Depth in metres (float32) from a 32FC1 (metres) or 16UC1 (millimetres) Image; 0 means no reading."""
    if msg.encoding not in ("32FC1", "16UC1"):
        raise InputError(f"unsupported depth encoding '{msg.encoding}' (use 32FC1 metres or 16UC1 millimetres)")
    a = _array(msg)
    return a.astype(np.float32) / 1000.0 if msg.encoding == "16UC1" else a.astype(np.float32)


def _array(msg: Image) -> np.ndarray:
    dtype, ch = _DTYPES[msg.encoding]
    item = np.dtype(dtype).itemsize
    if msg.height == 0 or msg.width == 0 or msg.step < msg.width * ch * item or len(msg.data) < msg.step * msg.height:
        raise InputError(f"image of {msg.width}x{msg.height} with step {msg.step} has {len(msg.data)} bytes: "
                         "size mismatch")
    rows = np.frombuffer(bytes(msg.data), np.uint8)[: msg.step * msg.height].reshape(msg.height, msg.step)
    a = rows[:, : msg.width * ch * item].copy().view(dtype)
    if msg.is_bigendian:
        a = a.byteswap()
    return a.reshape(msg.height, msg.width, ch) if ch > 1 else a.reshape(msg.height, msg.width)


def camera_info_msg(K: Intrinsics, header) -> CameraInfo:
    info = CameraInfo(header=header, width=K.width, height=K.height, distortion_model="plumb_bob")
    info.D = [0.0] * 5
    info.K = [K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1]
    info.R = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    info.P = [K.fx, 0, K.cx, 0, 0, K.fy, K.cy, 0, 0, 0, 1, 0]
    return info


def intrinsics_from_msg(info: CameraInfo) -> Intrinsics:
    if info.width == 0 or info.height == 0 or info.K[0] <= 0 or info.K[4] <= 0:
        raise InputError("camera_info has no valid intrinsics (K and image size)")
    return Intrinsics(info.width, info.height, info.K[0], info.K[4], info.K[2], info.K[5])
