"""The grounding self-filter removes exactly the depth pixels on the robot's links."""
import numpy as np

from ingress_ros1.grounding.self_filter import remove_robot, robot_pixels
from ingress_ros1.geometry import Intrinsics

K = Intrinsics(160, 120, 150.0, 150.0, 80.0, 60.0)


def _scene():
    """A table plane 1 m away with a box-shaped object on the left and a 'link' bar across the right."""
    v, u = np.mgrid[0:120, 0:160]
    depth = np.full((120, 160), 1.0, np.float32)
    depth[50:70, 20:40] = 0.9   # the object
    depth[40:80, 100:150] = 0.85  # the robot's link, seen as a bar
    return depth


def test_only_pixels_near_the_segment_are_removed():
    depth = _scene()
    z = 0.85
    a = np.array([(100 - K.cx) * z / K.fx, (60 - K.cy) * z / K.fy, z])
    b = np.array([(150 - K.cx) * z / K.fx, (60 - K.cy) * z / K.fy, z])
    mask = robot_pixels(depth, K, [(a, b)], radius=0.13)
    assert mask[40:80, 102:148].mean() > 0.99  # the bar
    assert not mask[50:70, 20:40].any()        # the object stays
    assert mask.sum() < 1.3 * 40 * 50 + 0.1 * depth.size  # and most of the table stays
    out = remove_robot(depth, K, [(a, b)], 0.13)
    assert (out[mask] == 0).all() and (out[~mask] == depth[~mask]).all()
    assert remove_robot(depth, K, [], 0.13) is not depth  # a copy, never the caller's array


def test_no_segments_leaves_depth_unchanged_and_nan_is_ignored():
    depth = _scene()
    depth[0, 0] = np.nan
    assert not robot_pixels(depth, K, [], 0.1).any()
    far = (np.array([5.0, 5.0, 5.0]), np.array([5.0, 5.0, 6.0]))
    assert not robot_pixels(depth, K, [far], 0.1).any()
