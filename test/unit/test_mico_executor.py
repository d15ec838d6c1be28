"""The MICO executor in the simulated world: a pick really lifts the object, PutIt places it, cancel stops the arm,
and unreachable or malformed goals are refused with a message before the arm moves."""
import math

import numpy as np
import pytest

from ingress_ros1.robot.failures import CANCELLED, Failure, Stop
from ingress_ros1.robot.goals import ImageTarget, PickGoal, PointGoal, PutGoal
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
    assert not res.success and res.failure is Failure.CANCELLED and res.message == "cancelled"
    assert sc.sim.time - seen["t"] <= 0.2 + 1e-6
    assert np.max(np.abs(sc.sim.velocities()[:6])) < 0.01
    q = sc.sim.arm_q()
    sc.arm.step(0.5)
    assert np.max(np.abs(sc.sim.arm_q() - q)) < 0.01  # and it stays put


def test_unreachable_goal_is_refused_before_moving(scene):
    sc = scene
    q = sc.sim.arm_q()
    res = sc.executor.pick_up(PickGoal(point=[1.2, 0.0, 0.05], extents=[0.05, 0.05, 0.1]))
    assert not res.success and res.failure in (Failure.BAD_GOAL, Failure.UNREACHABLE) and "reach" in res.message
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
    assert not res.success and res.failure is Failure.BAD_GOAL and words in res.message


def test_nan_point_rejected(scene):
    res = scene.executor.pick_up(PickGoal(point=[0.3, math.nan, 0.05], extents=[0.05, 0.05, 0.1]))
    assert not res.success and "NaN" in res.message
    res = scene.executor.point_at(PointGoal(point=[math.inf, 0, 0]))
    assert not res.success and "NaN or infinite" in res.message


def test_put_without_object_rejected(scene):
    res = scene.executor.put_it(PutGoal(point=[0.3, 0.0, 0.0]))
    assert not res.success and res.failure is Failure.BAD_GOAL and "holds nothing" in res.message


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
    assert not res.success and res.failure is Failure.BAD_GOAL and "unknown relation" in res.message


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


def test_a_plate_hanging_from_its_rim_is_seen_off_target_and_pushed_onto_it(sc):
    """Bench scene 11: a plate picked by its rim hangs from the fingers and lands ~10 cm short of where it is put.
    PutIt's placement check finds it in a fresh depth frame and pushes it along the table onto the target."""
    sc.load_seed(11)
    i = 11 % len(sc.truth)
    body = sc.truth[i].body_id
    start = sc.T_base_world @ np.r_[sc.position(body), 1]
    out = sc.pick(i)
    assert out.held and out.result.grasp.kind == "rim", out.result.message
    res = sc.executor.put_it(PutGoal(point=[start[0], start[1], 0.0]))
    assert res.success, res.message
    sc.arm.step(1.0)
    end = sc.T_base_world @ np.r_[sc.position(body), 1]
    assert res.place_errors[0] > 0.05 and res.pushes >= 1  # it did land well off the target, and was pushed
    assert res.place_errors[-1] <= sc.cfg["place_tolerance"]
    assert np.hypot(*(end[:2] - start[:2])) < 0.01  # the simulator's own pose agrees with what the camera saw
    assert not sc.sim.touching(body)


def test_a_missed_grasp_is_tried_again_after_a_fresh_look(scene, monkeypatch):
    """When the fingers close on nothing (here: the first hold check is made to say so), PickUp opens, moves clear
    of the view, segments the same box in a new depth frame and picks again with the wider pre-shape."""
    ex = scene.executor
    real, checks, looks = ex.holding, [], []
    monkeypatch.setattr(ex, "holding", lambda g: (checks.append(g) or len(checks) > 1) and real(g))
    monkeypatch.setattr(ex, "view", lambda: looks.append(1) or scene.view())
    out = scene.pick(CAN)
    assert out.held and out.result.message.endswith("at the second try"), out.result.message
    assert len(checks) == 2 and len(looks) == 1


def test_a_missed_grasp_without_a_view_is_reported(scene, monkeypatch):
    ex = scene.executor
    monkeypatch.setattr(ex, "holding", lambda g: False)
    monkeypatch.setattr(ex, "view", None)
    res = scene.pick(CAN).result
    assert not res.success and res.failure is Failure.MISSED and res.message.startswith("the fingers closed on nothing")


def test_a_blocked_move_out_of_the_view_leaves_the_placement_standing(sc, monkeypatch):
    """The object is down when the placement check starts: an arm stopped on its way out of the view ends the check
    (noted in the message), it does not turn the PutIt into a failure; a cancel still does."""
    sc.load_seed(11)
    i = 11 % len(sc.truth)
    start = sc.T_base_world @ np.r_[sc.position(sc.truth[i].body_id), 1]
    assert sc.pick(i).held
    blocked = Stop(Failure.BLOCKED, "mico_joint_2 stopped 0.1 rad short of the goal: the arm is blocked")
    monkeypatch.setattr(sc.executor, "clear_view", lambda f, c: blocked)
    res = sc.executor.put_it(PutGoal(point=[start[0], start[1], 0.0]))
    assert res.success and "moving out of the view was stopped" in res.message and not res.place_errors
    sc.load_seed(11)
    assert sc.pick(i).held
    monkeypatch.setattr(sc.executor, "clear_view", lambda f, c: CANCELLED)
    res = sc.executor.put_it(PutGoal(point=[start[0], start[1], 0.0]))
    assert not res.success and res.failure is Failure.CANCELLED and res.message == "cancelled"


def test_an_object_that_slipped_out_on_the_way_is_reported_not_placed(scene, monkeypatch):
    """PutIt checks the hold over the target, before lowering: an object lost during the move there fails the
    action with a message (instead of "placed"), the arm does not go down, and the hand counts as empty."""
    assert scene.pick(CAN).held
    monkeypatch.setattr(scene.executor, "holding", lambda g: False)
    phases = []
    res = scene.executor.put_it(PutGoal(point=[0.40, -0.05, 0.0]), phases.append)
    assert not res.success and res.failure is Failure.SLIPPED and "slipped out of the hand" in res.message
    assert "moving above the target" in phases and "lowering" not in phases and "opening" not in phases
    assert scene.executor.held is None


def test_an_object_that_leaves_the_fingers_as_it_is_set_down_is_placed(scene, monkeypatch):
    """The hold is checked once the arm is over the target: an object still held there and out of the fingers only
    on the way down onto it is on the table at the target. PutIt opens, backs away and reports it placed, saying
    so."""
    assert scene.pick(CAN).held
    checks = []
    monkeypatch.setattr(scene.executor, "holding", lambda g: checks.append(g) or len(checks) == 1)
    phases = []
    res = scene.executor.put_it(PutGoal(point=[0.40, -0.05, 0.0]), phases.append)
    assert res.success and "left the fingers as it was set down" in res.message, res.message
    assert "where it lies is not checked" in res.message  # a can held by the pads is not looked at again
    assert len(checks) == 2 and phases.index("lowering") < phases.index("opening") < phases.index("retreating")
    assert scene.executor.held is None


def test_a_plate_that_slipped_out_on_the_way_is_found_and_pushed_onto_the_target(sc):
    """Bench scene 74: the large plate slips out of the rim pinch while the arm carries it and lands ~16 cm short.
    PutIt does not open over nothing: it says so, and the placement check finds the plate and pushes it there."""
    sc.load_seed(74)
    i = 74 % len(sc.truth)
    body = sc.truth[i].body_id
    start = sc.T_base_world @ np.r_[sc.position(body), 1]
    assert sc.pick(i).held
    res = sc.executor.put_it(PutGoal(point=[start[0], start[1], 0.0]))
    assert res.success and res.message.startswith("placed after it slipped out of the hand"), res.message
    assert res.place_errors[0] > 0.10 and res.pushes >= 1
    sc.arm.step(1.0)
    end = sc.T_base_world @ np.r_[sc.position(body), 1]
    assert np.hypot(*(end[:2] - start[:2])) < 0.01


def test_a_plate_sharing_a_depth_blob_with_a_box_is_found_by_its_disc():
    """Placement check: a plate lying against a box makes one wider blob; the plate is the filled disc of its own
    width with an empty edge round most of it. A flat object larger than the plate is not taken for it."""
    from ingress_ros1 import config
    from ingress_ros1.robot.place_check import _disc_in
    cfg = config.load("mico")
    g = np.mgrid[-0.15:0.15:0.002, -0.15:0.15:0.002].reshape(2, -1).T + [0.3, 0.0]
    plate = g[np.hypot(*(g - [0.36, -0.01]).T) <= 0.097]
    box = g[(np.abs(g[:, 0] - 0.25) < 0.05) & (np.abs(g[:, 1] + 0.09) < 0.05)]
    box = np.repeat(box, 3, axis=0)  # nearer the camera: denser points
    pts = np.c_[np.r_[plate, box], np.full(len(plate) + len(box), 0.02)]
    est = _disc_in(pts, 0.195, cfg)
    assert est is not None and np.hypot(*(est.centroid[:2] - [0.36, -0.01])) < 0.006
    big = g[(np.abs(g[:, 0] - 0.3) < 0.14) & (np.abs(g[:, 1]) < 0.14)]
    assert _disc_in(np.c_[big, np.full(len(big), 0.02)], 0.195, cfg) is None
