"""The MICO executor in the simulated world: a pick really lifts the object, PutIt places it, cancel stops the arm,
and unreachable or malformed goals are refused with a message before the arm moves."""
import math

import numpy as np
import pytest

from ingress_ros1.robot.executor import ImageTarget, PickGoal, PointGoal, PutGoal
from ingress_ros1.robot.scenario import Scenario

CAN = 2  # seed 3 with 3 objects: a medium green can, in reach


@pytest.fixture(scope="module")
def sc():
    s = Scenario()
    yield s
    s.close()


@pytest.fixture
def scene(sc):
    sc.load_seed(3, 3)
    return sc


def test_pick_lifts_and_holds_then_put_places(scene):
    sc = scene
    out = sc.pick(CAN)
    assert out.result.success, out.result.message
    assert out.lifted > 0.05 and out.held
    assert out.result.trajectory_time < out.result.baseline_time
    body = sc.truth[CAN].body_id
    target = np.array([0.40, -0.05, 0.0])  # base frame: a free spot on the table, >= 14 cm from the other objects
    res = sc.executor.put_it(PutGoal(point=target.tolist()))
    assert res.success, res.message
    sc.arm.step(1.0)
    p = sc.T_base_world @ np.r_[sc.position(body), 1]
    assert np.hypot(*(p[:2] - target[:2])) < 0.02
    assert not sc.sim.touching(body)


def test_point_at(scene):
    sc = scene
    o = sc.truth[0]
    res = sc.executor.point_at(PointGoal(image=sc.image_target(o.box)))
    assert res.success, res.message
    T = sc.executor.kin.fk(sc.sim.arm_q())
    to_target = res.target - T[:3, 3]
    assert np.dot(T[:3, 2], to_target / np.linalg.norm(to_target)) > 0.99  # the approach axis aims at the target


def test_cancel_stops_the_arm_within_0_2_s(scene):
    sc = scene
    start = sc.sim.time
    seen = {}

    def cancelled():
        if sc.sim.time - start > 1.5 and "t" not in seen:
            seen["t"] = sc.sim.time
        return "t" in seen

    res = sc.executor.pick_up(PickGoal(image=sc.image_target(sc.truth[CAN].box)), cancelled=cancelled)
    assert not res.success and res.message == "cancelled"
    assert sc.sim.time - seen["t"] <= 0.2 + 1e-6
    assert np.max(np.abs(sc.sim.velocities()[:6])) < 0.01
    q = sc.sim.arm_q()
    sc.arm.step(0.5)
    assert np.max(np.abs(sc.sim.arm_q() - q)) < 0.01  # and it stays put


def test_unreachable_goal_is_refused_before_moving(scene):
    sc = scene
    q = sc.sim.arm_q()
    res = sc.executor.pick_up(PickGoal(point=[1.2, 0.0, 0.05], extents=[0.05, 0.05, 0.1]))
    assert not res.success and "reach" in res.message
    assert np.allclose(sc.sim.arm_q(), q, atol=1e-3)


@pytest.mark.parametrize("make, words", [
    (lambda t: ImageTarget([100, 100, 100, 140], t.depth, t.K, t.T_base_cam), "empty"),
    (lambda t: ImageTarget([900, 500, 1000, 600], t.depth, t.K, t.T_base_cam), "outside"),
    (lambda t: ImageTarget([100, 100, 200, 200], np.zeros_like(t.depth), t.K, t.T_base_cam), "no valid depth"),
    (lambda t: ImageTarget([100, 100, 200, 200], None, t.K, t.T_base_cam), "no depth"),
    (lambda t: ImageTarget([10, 10, 30, 30], t.depth, t.K, t.T_base_cam), "object"),
])
def test_bad_image_goals_rejected(scene, make, words):
    t = scene.image_target(scene.truth[0].box)
    res = scene.executor.pick_up(PickGoal(image=make(t)))
    assert not res.success and words in res.message


def test_nan_point_rejected(scene):
    res = scene.executor.pick_up(PickGoal(point=[0.3, math.nan, 0.05], extents=[0.05, 0.05, 0.1]))
    assert not res.success and "NaN" in res.message
    res = scene.executor.point_at(PointGoal(point=[math.inf, 0, 0]))
    assert not res.success and "NaN or infinite" in res.message


def test_put_without_object_rejected(scene):
    res = scene.executor.put_it(PutGoal(point=[0.3, 0.0, 0.0]))
    assert not res.success and "holds nothing" in res.message


def test_put_left_of_an_object_seen_in_the_image(scene):
    sc = scene
    assert sc.pick(CAN).result.success
    ref = sc.truth[0]  # the small orange
    res = sc.executor.put_it(PutGoal(image=sc.image_target(ref.box), relation="left"))
    assert res.success, res.message
    sc.arm.step(1.0)
    can = sc.T_base_world @ np.r_[sc.position(sc.truth[CAN].body_id), 1]
    orange = sc.T_base_world @ np.r_[sc.position(ref.body_id), 1]
    assert can[1] - orange[1] > 0.04 and abs(can[0] - orange[0]) < 0.03  # left = +y in the base frame


def test_unknown_relation_rejected(scene):
    res = scene.executor.put_it(PutGoal(image=scene.image_target(scene.truth[0].box), relation="under"))
    assert not res.success and "unknown relation" in res.message


def test_a_far_marker_keeps_its_top_grasp_where_the_straight_lines_would_flip_the_wrist(sc):
    """Bench scene 100: a marker 0.54 m out. Walking IK down from the leaning pre-grasp lands on the other wrist
    branch, and lifting back towards the robot flips it too; solving at the grasp first and lifting straight up keep
    the top grasp across the marker (before, the pads closed along its length and missed)."""
    sc.load_seed(100)
    o = sc.truth[100 % len(sc.truth)]
    est = sc.executor.perceive(PickGoal(image=sc.image_target(o.box)))
    g, approach, lift = sc.executor.plan_pick(est)
    assert g.kind == "top"
    assert np.allclose(g.lift[:2], g.position[:2])  # the straight-up lift
    q = np.concatenate([t.q for _, t in approach.steps + lift.steps])
    assert np.max(np.abs(np.diff(q, axis=0))) < 0.6  # no jump anywhere on the timed path
