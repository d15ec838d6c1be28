"""mico_executor's driver_joint_names: the executor's 10 joint names mapped to a real driver's (8 or 10 names, '-' for
one the driver does not have); a wrong list is a one-line error naming the parameter."""
import pytest

pytest.importorskip("rospy")
from ingress_ros1.errors import InputError  # noqa: E402
from ingress_ros1.robot import kinematics as K  # noqa: E402
from ingress_ros1.ros.mico_executor_node import driver_names  # noqa: E402

KINOVA = " ".join([f"m1n6s200_joint_{i}" for i in range(1, 7)] + ["m1n6s200_joint_finger_1", "m1n6s200_joint_finger_2"])


def test_empty_keeps_our_names():
    assert driver_names([]) == {} and driver_names("") == {}


def test_eight_kinova_names_map_arm_and_fingers_and_drop_the_tips():
    m = driver_names(KINOVA)
    assert [m[n] for n in K.ARM] == [f"m1n6s200_joint_{i}" for i in range(1, 7)]
    assert [m[n] for n in K.FINGERS] == ["m1n6s200_joint_finger_1", "m1n6s200_joint_finger_2"]
    assert [m[n] for n in K.TIPS] == ["", ""]


def test_a_dash_leaves_a_joint_out():
    names = [f"j{i}" for i in range(10)]
    names[9] = "-"
    m = driver_names(names)
    assert m[K.TIPS[0]] == "j8" and m[K.TIPS[1]] == ""


@pytest.mark.parametrize("bad", ["a b c", [f"j{i}" for i in range(9)], ["a"] * 7 + [""], 42])
def test_wrong_lists_are_refused_in_one_line(bad):
    with pytest.raises(InputError) as e:
        driver_names(bad)
    assert "driver_joint_names" in str(e.value) and "\n" not in str(e.value)
