"""The side grasp's clearance check: link axes and open fingers against the depth points seen round the target."""
import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.robot.chain import CHAIN
from ingress_ros1.robot.clearance import check_clear
from ingress_ros1.robot.failures import BlockedByObject
from ingress_ros1.robot.hand import finger_face
from ingress_ros1.robot.kinematics import ARM
from ingress_ros1.robot.trajectory import Trajectory

CFG = config.load("mico")
Q = np.asarray(CFG["ik_seeds"][0], float)  # a pose over the table, hand pointing down


def still(q: np.ndarray) -> Trajectory:
    return Trajectory(list(ARM), np.array([0.0, 0.5]), np.stack([q, q]))


def check(points) -> None:
    check_clear([still(Q)], np.asarray(points, float), 0.045, 0.02, 0.0, 0.0, float(CFG["table_band"]))


def test_a_point_on_a_link_axis_blocks_and_a_far_one_does_not():
    F = CHAIN.frames(Q)[0]
    mid = (F[2, :3, 3] + F[3, :3, 3]) / 2
    with pytest.raises(BlockedByObject, match="cm from an object"):
        check([mid + [0.0, 0.0, 0.03]])
    check([mid + [0.0, 0.0, 0.30]])


def test_an_open_fingertip_is_checked_with_its_own_radius():
    F = CHAIN.frames(Q)[0]
    off, depth = finger_face(0.0, 0.0)[-1]
    tip = (F[6] @ np.array([0.0, off, depth, 1.0]))[:3]
    side = F[6, :3, 1]  # the closing axis: finger 1 lies towards +y
    with pytest.raises(BlockedByObject):
        check([tip + side * 0.012])
    check([tip + side * 0.03])


def test_points_no_higher_than_the_table_band_are_left_out():
    F = CHAIN.frames(Q)[0]
    p = (F[2, :3, 3] + F[3, :3, 3]) / 2
    check_clear([still(Q)], p[None], 0.045, 0.02, 0.0, 0.0, float(p[2]) + 0.01)  # counted as table: passes
    with pytest.raises(BlockedByObject):
        check_clear([still(Q)], p[None], 0.045, 0.02, 0.0, 0.0, float(p[2]) - 0.01)
