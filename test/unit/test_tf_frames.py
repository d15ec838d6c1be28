"""tf helpers: a rotation and translation survive the trip into a TransformStamped and back into a matrix."""
import numpy as np
import rospy
from scipy.spatial.transform import Rotation

from ingress_ros1.ros.tf_frames import matrix_from_transform, transform


def test_transform_round_trip():
    rng = np.random.default_rng(3)
    for R in Rotation.random(20, random_state=4).as_matrix():
        t = rng.normal(size=3)
        T = matrix_from_transform(transform("world", "cam", R, t, rospy.Time(0)))
        np.testing.assert_allclose(T[:3, :3], R, atol=1e-9)
        np.testing.assert_allclose(T[:3, 3], t, atol=1e-12)
        np.testing.assert_allclose(T[3], [0, 0, 0, 1])
