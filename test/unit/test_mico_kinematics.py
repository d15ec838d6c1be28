"""MICO kinematics: the URDF's forward kinematics against Kinova's DH model, and IK round trips."""
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from ingress_ros1.robot import kinematics as K
from ingress_ros1.robot.chain import dh_fk
from ingress_ros1.robot import urdf_gen


@pytest.fixture(scope="module")
def kin():
    k = K.Kinematics()
    yield k
    k.close()


def test_committed_urdf_matches_generator():
    assert K.URDF.read_text() == urdf_gen.build()


def test_urdf_fk_matches_dh_within_1mm(kin):
    rng = np.random.default_rng(0)
    R0 = None
    for _ in range(200):
        q = rng.uniform(np.clip(K.LOWER, -math.pi, None), np.clip(K.UPPER, None, math.pi + 3))
        A, B = dh_fk(q), kin.fk(q, "mico_end_effector")
        assert np.linalg.norm(A[:3, 3] - B[:3, 3]) < 1e-3
        R = A[:3, :3].T @ B[:3, :3]  # the two end-effector frames differ by one constant rotation at most
        R0 = R if R0 is None else R0
        assert np.allclose(R, R0, atol=1e-3)


def test_candle_pose_height():
    assert dh_fk([math.pi, math.pi, math.pi, 0, 0, 0])[2, 3] == pytest.approx(0.977, abs=1e-3)


def test_ik_round_trips_within_1mm(kin):
    """Random configurations whose TCP is in front of the robot above the table; IK from the usual seeds."""
    rng = np.random.default_rng(1)
    home = np.array([1.11, 3.742, 1.053, 6.15, 0.524, -2.165])
    seeds = [home, np.array([math.pi, 3.6, 1.2, math.pi, 1.4, 0.0])]
    tried = solved = 0
    while tried < 40:
        q = rng.uniform([0, 2.0, 0.8, -math.pi, -math.pi, -math.pi], [2 * math.pi, 4.5, 2.5, math.pi, math.pi, math.pi])
        T = kin.fk(q)
        if not (0.05 < T[2, 3] < 0.45 and 0.2 < np.hypot(T[0, 3], T[1, 3]) < 0.5):
            continue
        tried += 1
        r = kin.ik(T[:3, 3], Rotation.from_matrix(T[:3, :3]).as_quat(), seeds + [q + rng.normal(0, 0.3, 6)])
        if r.q is None:
            continue
        solved += 1
        T2 = kin.fk(r.q)
        assert np.linalg.norm(T2[:3, 3] - T[:3, 3]) < 1e-3
        assert K.within_limits(r.q)
    assert solved >= 0.9 * tried, f"IK solved {solved} of {tried} reachable poses"


def test_ik_rejects_out_of_reach(kin):
    r = kin.ik([1.2, 0, 0.1], [0, 1, 0, 0], [np.array([math.pi, 3.6, 1.2, math.pi, 1.4, 0.0])])
    assert r.q is None and "reach" in r.reason


def test_numpy_chain_matches_pybullet_fk(kin):
    """The planner's numpy FK (single and batched) gives pybullet's link frames of the URDF."""
    rng = np.random.default_rng(2)
    qs = rng.uniform(-3, 6, (50, 6))
    many = kin.fk_many(qs, "mico_link_4")
    for q, T4 in zip(qs, many):
        for link in (None, "mico_end_effector", "mico_link_3", "mico_link_6"):
            assert np.abs(kin.fk(q, link) - kin.fk_bullet(q, link)).max() < 1e-4
        assert np.abs(T4 - kin.fk_bullet(q, "mico_link_4")).max() < 1e-4


def test_ik_faces_far_side_from_a_seed_pointing_away(kin):
    """A seed whose arm points the other way is turned about joint 1 to face the target."""
    back = np.array([2.356, 1.15, 1.4, 6.141, 0.559, -0.676])  # the rest pose, raised behind the base
    q = np.array([3.006, 4.257, 2.333, 5.869, 1.442, 1.021]) + [1.2, 0, 0, 0, 0, 0]
    T = kin.fk(q)
    r = kin.ik(T[:3, 3], Rotation.from_matrix(T[:3, :3]).as_quat(), [back])
    assert r.q is not None, r.reason
    assert np.linalg.norm(kin.fk(r.q)[:3, 3] - T[:3, 3]) < 1e-3 and K.within_limits(r.q)


def test_ik_many_gives_what_ik_gives_one_by_one(kin):
    """Batched IK over targets (reached and out of reach, with a one-row seed group too) is bit for bit each
    target's own IK: the batch only shares the steps, and `first` stops at the first target's answer."""
    rng = np.random.default_rng(3)
    home = np.array([math.pi, 3.6, 1.2, math.pi, 1.4, 0.0])
    targets = [(rng.uniform([-0.7, -0.7, 0.0], [0.7, 0.7, 0.6]),
                Rotation.from_euler("xyz", rng.uniform(-3, 3, 3)).as_quat()) for _ in range(12)]
    T = kin.fk(home + 0.3)
    targets.insert(3, (T[:3, 3], Rotation.from_matrix(T[:3, :3]).as_quat()))
    for seeds in ([home, home + 0.2], [np.array([0.0, 3.0, 1.0, 0.0, 1.0, 0.0])]):
        one = [kin.ik(p, q, seeds) for p, q in targets]
        many = kin.ik_many(targets, seeds)
        assert any(r.q is None for r in one) and any(r.q is not None for r in one)
        for a, b in zip(one, many):
            assert (a.q is None) == (b.q is None) and a.error == b.error and a.reason == b.reason
            assert a.q is None or np.array_equal(a.q, b.q)
    reached = kin.ik_many(targets[3:], [home, home + 0.2], first=True)
    assert len(reached) == 1 and np.array_equal(reached[0].q, kin.ik(*targets[3], [home, home + 0.2]).q)
