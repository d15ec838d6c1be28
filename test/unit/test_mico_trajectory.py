"""toppra timing: every trajectory, sampled at 1 kHz, keeps its velocity, acceleration and joint limits; checks bite."""
import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.robot import kinematics as K
from ingress_ros1.robot import timing as TR
from ingress_ros1.robot.failures import BlockedByTable, LimitExceeded, PlanningError
from ingress_ros1.robot.trajectory import Trajectory


@pytest.fixture(scope="module")
def cfg():
    return config.load("mico")


def test_timed_trajectories_stay_within_limits_at_1khz(cfg):
    lim = TR.Limits.from_cfg(cfg)
    rng = np.random.default_rng(0)
    for n in (2, 3, 6, 10):
        for _ in range(5):
            wp = np.array([3.0, 3.0, 2.5, 0, 0, 0]) + np.cumsum(rng.normal(0, 0.25, (n, 6)), axis=0)
            traj = TR.plan(wp, lim, cfg)
            ts = np.arange(0, traj.duration, 1e-3)
            qd, qdd = np.asarray(traj.spline(ts, 1)), np.asarray(traj.spline(ts, 2))
            assert np.all(np.abs(qd) <= lim.vel + 1e-9)
            assert np.all(np.abs(qdd) <= lim.acc + 1e-9)
            assert np.allclose(traj.q[0], wp[0], atol=1e-6) and np.allclose(traj.q[-1], wp[-1], atol=1e-6)
            assert np.allclose(traj.qd[0], 0, atol=1e-6) and np.allclose(traj.qd[-1], 0, atol=1e-6)
            assert traj.duration <= TR.constant_speed_duration(wp, 0.2)


def test_check_rejects_too_fast(cfg):
    lim = TR.Limits.from_cfg(cfg)
    ts = np.linspace(0, 0.1, 11)
    q = np.array([3.0, 3.0, 2.5, 0, 0, 0]) + np.outer(ts, [1.0, 0, 0, 0, 0, 0]) * 10  # 10 rad/s
    with pytest.raises(LimitExceeded, match="velocity"):
        TR.check(Trajectory(list(K.ARM), ts, q), lim, cfg)


def test_check_rejects_joint_limits_and_table(cfg):
    lim = TR.Limits.from_cfg(cfg)
    ts = np.linspace(0, 5, 51)
    q = np.array([3.0, 3.0, 2.5, 0, 0, 0]) + np.outer(ts / 5, [0, 0, -2.2, 0, 0, 0])  # joint 3 to 0.3 < 0.611
    with pytest.raises(PlanningError, match="joint 2 or 3"):
        TR.check(Trajectory(list(K.ARM), ts, q), lim, cfg)
    kin = K.Kinematics()
    try:
        with pytest.raises(BlockedByTable, match="table"):  # joint 2 at its limit lays the arm flat
            TR.check_table([np.array([3.14, 0.9, 3.14, 0, 0, 0])], kin, cfg)
    finally:
        kin.close()
