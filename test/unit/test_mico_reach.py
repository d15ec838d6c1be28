"""Grasps near the edge of the arm's reach and beside other objects: far side-on objects picked with the whole
hand leaned out, side grasps come down to from above, and side and rim grasps dropped when their way in passes
another object."""
import math

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.robot import grasp as G, hand as H, urdf_gen as U
from ingress_ros1.robot.estimate import ObjectEstimate
from ingress_ros1.robot.failures import Failure
from ingress_ros1.robot.lean_out import lowest_below_tcp
from ingress_ros1.robot.scenario import Scenario

CFG = config.load("mico")
BANANA = 7054  # a medium banana 0.55 m out, lying across the line of reach: no top-down or tilted grasp reaches it
BOTTLE = 7267  # a small bottle with a mug beside it: a side grasp's open fingers come down on the mug
TALL = 7681  # a large bottle (25 cm) 0.49 m out: a level hand cannot reach the point 10 cm before it
PLATE = 7006  # a medium plate with a block at its rim's nearest point: a finger of that rim grasp lands on the block
FAR_BOOK = 158  # a medium book lying side-on 0.53 m out: no grasp that closes across it reaches its pre-grasp


def _pick(seed, cfg=None):
    """(the seed's target, the outcome of picking it) in a scenario of its own under `cfg` (default mico.yaml)."""
    sc = Scenario(cfg=cfg)
    try:
        sc.load_seed(seed, fresh=True)
        i = seed % len(sc.truth)
        return sc.truth[i], sc.pick(i)
    finally:
        sc.close()


def test_far_top_grasps_lean_out_with_their_closing_axis():
    c = np.array([0.50, 0.20, 0.02])
    est = ObjectEstimate(c, np.array([0.15, 0.03, 0.04]), math.atan2(c[1], c[0]) + math.pi / 2, 0.04)
    cands = G.candidates(est, CFG)
    radial = G.radial_of(c)
    leaned = [g for g in cands if g.kind == "top" and abs(g.closing[2]) > 1e-6]
    assert len(leaned) == 2 * len(CFG["lean_out_tilts"])
    for g in leaned:
        assert g.approach @ radial > 0.3 and abs(g.approach @ g.closing) < 1e-9  # away from the robot
        lean = math.acos(-g.approach[2])
        assert g.position[2] >= g.tcp_floor >= lowest_below_tcp(g.open_angle, lean)
    near = ObjectEstimate(c * 0.8, est.extents, est.yaw, 0.04)
    assert not [g for g in G.candidates(near, CFG) if abs(g.closing[2]) > 1e-6]  # only beyond far_reach



def test_a_leaned_grasp_whose_fingers_would_meet_over_a_flat_object_is_left_out():
    c = np.array([0.50, 0.20, 0.006])
    flat = ObjectEstimate(c, np.array([0.13, 0.008, 0.012]), math.atan2(c[1], c[0]) + math.pi / 2, 0.012)
    tall = ObjectEstimate(c, np.array([0.13, 0.03, 0.05]), flat.yaw, 0.05)
    n = {}
    for name, est in (("flat", flat), ("tall", tall)):
        leaned = [g for g in G.candidates(est, CFG) if abs(g.closing[2]) > 1e-6]
        for g in leaned:  # where the fingertips meet, along the leaned approach
            assert g.position[2] + g.approach[2] * H.tip_drop(g.width / 2) <= est.top + U.FINGER_T / 2 + 1e-9
        n[name] = len(leaned)
    assert n["flat"] < n["tall"] == 2 * len(CFG["lean_out_tilts"])


@pytest.mark.parametrize("leaned", [True, False])
def test_a_far_side_on_banana_is_reached_only_leaned_out(leaned):
    cfg = dict(CFG, lean_out_tilts=CFG["lean_out_tilts"] if leaned else [])
    o, out = _pick(BANANA, cfg)
    assert o.category == "banana"
    if leaned:
        assert out.result.success and out.held, out.result.message
        assert abs(out.result.grasp.closing[2]) > 0.2
    else:
        assert out.result.failure is Failure.UNREACHABLE


@pytest.mark.parametrize("checked", [True, False])
def test_a_side_grasp_that_would_hit_a_neighbour_is_not_tried(checked):
    cfg = dict(CFG) if checked else dict(CFG, clearance_grasps=[])
    o, out = _pick(BOTTLE, cfg)
    assert o.category == "bottle"
    if checked:
        assert out.result.success and out.held and out.result.grasp.kind != "side", out.result.message
    else:
        assert out.result.grasp.kind == "side" and out.result.failure is Failure.BLOCKED


@pytest.mark.parametrize("checked", [True, False])
def test_a_rim_grasp_whose_finger_would_land_on_a_neighbour_takes_another_part_of_the_rim(checked):
    cfg = dict(CFG) if checked else dict(CFG, clearance_grasps=[], pick_retry=False)
    o, out = _pick(PLATE, cfg)
    assert o.category == "plate" and out.result.grasp.kind == "rim"
    c = out.result.estimate.centroid[:2]
    nearest = c - c / np.linalg.norm(c) * np.linalg.norm(out.result.grasp.position[:2] - c)
    off = float(np.linalg.norm(out.result.grasp.position[:2] - nearest))
    if checked:
        assert out.result.success and out.held and off > 0.03, out.result.message
    else:
        assert off < 0.01 and out.result.failure is Failure.MISSED


def test_a_side_grasp_is_come_down_to_from_above_the_objects_top_or_else_straight_in():
    c = np.array([0.45, -0.15, 0.12])
    est = ObjectEstimate(c, np.array([0.07, 0.07, 0.24]), 0.0, 0.24)
    side = [g for g in G.candidates(est, CFG) if g.kind == "side"]
    assert len(side) == 2 and np.allclose(side[0].position, side[1].position)
    down, back = side
    assert np.allclose(down.pregrasp[:2], down.position[:2])
    assert down.pregrasp[2] == pytest.approx(est.top + float(CFG["side_drop_height"]))
    assert back.pregrasp[2] == pytest.approx(back.position[2])  # straight in, level


def test_a_tall_bottle_out_of_a_level_approachs_reach_is_held_from_the_side():
    o, out = _pick(TALL)
    assert (o.size, o.category) == ("large", "bottle")
    g = out.result.grasp
    assert out.result.success and out.held, out.result.message
    assert g.kind == "side" and g.pregrasp[2] > out.result.estimate.top  # came down from above it


def test_a_book_out_of_every_grasps_reach_is_refused_before_the_arm_moves():
    sc = Scenario()
    try:
        sc.load_seed(FAR_BOOK, fresh=True)
        o = sc.truth[FAR_BOOK % len(sc.truth)]
        before = np.array(sc.arm.arm_positions())
        out = sc.pick(FAR_BOOK % len(sc.truth))
        after = np.array(sc.arm.arm_positions())
    finally:
        sc.close()
    assert o.category == "book"
    r = out.result
    assert r.refused and r.failure is Failure.UNREACHABLE and not out.held and r.trajectory_time == 0.0
    assert isinstance(r.message, str) and r.message.startswith("out of reach: the object is 0.5"), r.message
    assert np.allclose(before, after, atol=1e-3)  # refused untried: the arm never moved
