"""Arm safety: poisoned trajectories are refused before anything moves, goals at forbidden places are refused with
the rule they break, PointAt never raises from the solver, and a poisoned arm can be reset to finite joints."""
import math

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.robot import kinematics as K
from ingress_ros1.robot.failures import Failure
from ingress_ros1.robot.goals import PickGoal, PointGoal, PutGoal
from ingress_ros1.robot.trajectory import Trajectory
from ingress_ros1.robot.safety import TrajectoryRejected, WorkspaceError, check_goal_point, check_points, \
    check_joint_names
from ingress_ros1.robot.scenario import Scenario
from ingress_ros1.world.bullet import pb

WS = config.load("mico")["workspace"]
NAMES = K.ARM + K.FINGERS + K.TIPS
HOME = config.load("mico")["home_q"]


@pytest.fixture(scope="module")
def sc():
    s = Scenario()
    s.load_seed(3, 3)
    yield s
    s.close()


def _rows(n, v):
    return [[v] * 6 for _ in range(n)]


@pytest.mark.parametrize("names, code", [
    (["mico_joint_1"] * 2 + K.ARM[1:], True),          # duplicated
    (K.ARM[:5], True),                                  # an arm joint missing
    (K.ARM + ["elbow"], True),                          # unknown
    ([], True),                                         # none
])
def test_bad_joint_lists_are_invalid_joints(names, code):
    with pytest.raises(TrajectoryRejected) as e:
        check_joint_names(names, NAMES)
    assert e.value.invalid_joints is code


@pytest.mark.parametrize("t, q, qd, qdd, words", [
    ([0.5, 1.0], [HOME, HOME], _rows(2, math.nan), None, "non-finite velocity"),
    ([0.5, 1.0], [HOME, HOME], None, _rows(2, math.inf), "non-finite acceleration"),
    ([0.5, 1.0], [HOME, [math.nan] * 6], None, None, "non-finite position"),
    ([0.5, math.nan], [HOME, HOME], None, None, "time_from_start"),
    ([1.0, 0.5], [HOME, HOME], None, None, "increase"),
    ([0.5, 0.5], [HOME, HOME], None, None, "increase"),
    ([0.5, 1.0], [HOME, [HOME[0], 6.0] + HOME[2:]], None, None, "outside its limits"),
    ([0.5, 1.0], [HOME, [1e9] + HOME[1:]], None, None, "outside its limits"),
    ([0.5, 1.0], [HOME, HOME[:5]], None, None, "5 positions for 6 joints"),
    ([0.5, 1.0], [HOME, HOME], [[0.0] * 6, [0.0] * 3], None, "3 velocities"),
    ([], [], None, None, "no points"),
    ([0.5, 0.6], [HOME, [HOME[0] + 1.0] + HOME[1:]], None, None, "10.00 rad/s"),  # 1 rad in 0.1 s
    ([0.5, 1.0], [HOME, HOME], _rows(2, 5.0), None, "5.00 rad/s"),
])
def test_poisoned_points_are_invalid_goals(t, q, qd, qdd, words):
    with pytest.raises(TrajectoryRejected) as e:
        check_points(K.ARM, t, q, qd, qdd)
    assert not e.value.invalid_joints and words in str(e.value)


def test_a_good_trajectory_passes():
    check_points(K.ARM, [0.5, 1.0], [HOME, HOME], [[0.0] * 6, []], [[], []])


@pytest.mark.parametrize("p, zone", [
    ((0.0, 0.0, 0.0), "keep-out"), ((0.0, 0.0, 0.6), "keep-out"), ((0.05, -0.05, 0.1), "keep-out"),
    ((0.35, 0.0, -0.10), "table"), ((0.9, 0.0, 0.05), "reach"), ((0.3, 0.0, 1.2), "reach"),
    ((math.nan, 0.3, 0.0), "point"),
])
def test_forbidden_goal_points_name_their_rule(p, zone):
    with pytest.raises(WorkspaceError) as e:
        check_goal_point(p, WS)
    assert e.value.zone == zone


def test_sim_refuses_a_nan_velocity_trajectory_and_does_not_move(sc):
    q0 = sc.sim.positions()
    ts = np.array([0.0, 0.5, 1.0])
    q = np.stack([q0[:6], q0[:6] + 0.5, q0[:6] + 0.5])
    bad = Trajectory(list(K.ARM), ts, q, np.full((3, 6), math.nan))
    assert sc.arm.execute(bad, lambda: False).kind is Failure.REFUSED
    dup = Trajectory(["mico_joint_1"] + list(K.ARM), ts, np.c_[q[:, :1], q])
    assert sc.arm.execute(dup, lambda: False).kind is Failure.REFUSED
    sc.arm.step(0.5)
    assert np.all(np.isfinite(sc.sim.positions()))
    assert np.max(np.abs(sc.sim.positions()[:6] - q0[:6])) < 1e-3


def test_sim_refuses_a_first_point_far_from_where_the_arm_is(sc):
    q0 = sc.sim.positions()
    jump = Trajectory(list(K.ARM), np.array([0.01]), (q0[:6] + 1.0)[None])  # 1 rad in 10 ms: a swing, not a plan
    out = sc.arm.execute(jump, lambda: False)
    assert out.kind is Failure.REFUSED and "rad/s" in out.message, out
    sc.arm.step(0.3)
    assert np.max(np.abs(sc.sim.positions()[:6] - q0[:6])) < 1e-3
    near = Trajectory(list(K.ARM), np.array([0.0, 1.0]), np.stack([q0[:6] + 0.01, q0[:6] + 0.5]))
    assert sc.arm.execute(near, lambda: False) is None  # a start within START_SLACK of the arm is fine


def _moved(sc, q0):
    return float(np.max(np.abs(sc.sim.arm_q() - q0)))


@pytest.mark.parametrize("goal, words", [
    (PickGoal(point=[0.0, 0.0, 0.05], extents=[0.05, 0.05, 0.1]), "keep-out"),
    (PickGoal(point=[0.35, 0.0, -0.2], extents=[0.05, 0.05, 0.1]), "below the table"),
    (PutGoal(point=[0.02, 0.0, 0.0]), "keep-out"),
    (PointGoal(point=[0.0, 0.0, 0.0]), "keep-out"),
    (PointGoal(point=[0.0, 0.0, 0.4]), "keep-out"),
    (PointGoal(point=[0.3, 0.0, -0.5]), "below the table"),
    (PointGoal(point=[2.0, 0.0, 0.0]), "out of reach"),
    (PointGoal(point=[]), "3 numbers"),
    (PointGoal(), "neither"),
])
def test_forbidden_goals_are_refused_before_any_motion(sc, goal, words):
    q0 = sc.sim.arm_q()
    run = {PickGoal: sc.executor.pick_up, PutGoal: sc.executor.put_it, PointGoal: sc.executor.point_at}[type(goal)]
    if isinstance(goal, PutGoal):
        sc.executor.held = None
    res = run(goal)
    assert not res.success and words in res.message, res.message
    sc.arm.step(0.3)
    assert _moved(sc, q0) < 1e-3


def test_a_poisoned_arm_is_reset_to_finite_joint_states(sc):
    for j in sc.sim.all:  # what a NaN trajectory did before it was refused
        pb.resetJointState(sc.sim.body, j, math.nan, math.nan, physicsClientId=sc.sim.client)
    assert not np.all(np.isfinite(sc.sim.positions()))
    sc.sim.restore()
    sc.arm.step(0.2)
    assert np.all(np.isfinite(sc.sim.positions())) and np.all(np.isfinite(sc.sim.velocities()))
    assert np.allclose(sc.sim.arm_q(), HOME, atol=0.02)
    res = sc.executor.point_at(PointGoal(point=[0.35, 0.05, 0.05]))
    assert res.success, res.message
