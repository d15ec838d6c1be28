"""camera_tf's static transform: the optical frame looks at the target; bad launch arguments are one-line errors."""
import numpy as np
import pytest

pytest.importorskip("rospy")
from ingress_ros1.errors import InputError  # noqa: E402
from ingress_ros1.ros.camera_tf import camera_transform  # noqa: E402
from ingress_ros1.ros.tf_frames import matrix_from_transform  # noqa: E402


def test_optical_axis_points_at_the_target_and_image_up_is_up():
    import rospy
    tf = camera_transform("mico_base", "kinect2_rgb_optical_frame", "-0.24 0 0.595", [0.40, 0, 0], rospy.Time(0))
    T = matrix_from_transform(tf)
    np.testing.assert_allclose(T[:3, 3], [-0.24, 0, 0.595])
    z = T[:3, 2]
    np.testing.assert_allclose(z, np.array([0.64, 0, -0.595]) / np.hypot(0.64, 0.595), atol=1e-9)
    assert T[2, 1] < 0  # image y (down) points down in the parent
    assert (tf.header.frame_id, tf.child_frame_id) == ("mico_base", "kinect2_rgb_optical_frame")


@pytest.mark.parametrize("xyz,target", [("1 2", "0 0 0"), ("a b c", "0 0 0"), ("0 0 1", "0 0 nan"),
                                        ("0 0 1", "0 0 0"), ("0 0 1", "0 0 1")])
def test_bad_arguments_are_refused(xyz, target):
    with pytest.raises(InputError) as e:
        camera_transform("a", "b", xyz, target)
    assert "\n" not in str(e.value)
