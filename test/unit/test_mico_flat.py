"""Flat and wide objects: books pinched across their short side, large plates by a reachable part of their rim,
and objects wider than the open hand refused before the arm moves."""
import math

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.robot import estimate as E, failures as F, grasp as G, hand as H
from ingress_ros1.robot.goals import PickGoal
from ingress_ros1.robot.scenario import Scenario

# a medium book whose footprint reads 1.3 long (once taken for round); a large plate 26 cm from the base
BOOK, PLATE = 7286, 7316


@pytest.fixture(scope="module")
def sc():
    s = Scenario()
    yield s
    s.close()


def _pick(sc, seed):
    sc.load_seed(seed, fresh=True)
    i = seed % len(sc.truth)
    return sc.truth[i], sc.pick(i)


def test_a_book_is_pinched_across_its_short_side_and_held(sc):
    o, out = _pick(sc, BOOK)
    assert o.category == "book"
    r = out.result
    assert r.success and out.held and out.lifted > 0.05, r.message
    major = np.array([math.cos(r.estimate.yaw), math.sin(r.estimate.yaw), 0.0])
    assert r.grasp.kind == "pad" and abs(r.grasp.closing @ major) < 0.2  # across the short side
    assert r.estimate.extents[1] < 0.125  # ... which the upright pads span (the long side, 15 cm, they cannot)


def test_a_large_plate_near_the_base_is_held_by_a_reachable_part_of_its_rim(sc):
    o, out = _pick(sc, PLATE)
    assert (o.size, o.category) == ("large", "plate")
    r = out.result
    assert r.success and out.held and out.lifted > 0.05, r.message
    c = r.estimate.centroid[:2]
    nearest = c - c / np.linalg.norm(c) * np.linalg.norm(r.grasp.position[:2] - c)
    assert r.grasp.kind == "rim" and np.linalg.norm(r.grasp.position[:2] - nearest) > 0.05  # not the nearest point


def test_an_object_wider_than_the_hand_is_refused_before_the_arm_moves(sc):
    sc.load_seed(3, 3)
    q = sc.sim.arm_q()
    res = sc.executor.pick_up(PickGoal(point=[0.42, 0.0, 0.015], extents=[0.30, 0.22, 0.03]))  # a tray
    assert not res.success and res.refused and res.grasp is None
    assert np.allclose(sc.sim.arm_q(), q, atol=1e-3)
    ok = sc.executor.pick_up(PickGoal(point=[0.42, 0.0, 0.015], extents=[0.30, 0.12, 0.03]))
    assert not ok.refused  # 12 cm across fits the hand, whatever became of the try


def test_flat_boxes_are_not_round_and_the_size_check_knows_a_rim():
    cfg = config.load("mico")
    book = E.ObjectEstimate(np.array([0.4, 0.0, 0.0125]), np.array([0.145, 0.112, 0.025]), 0.2, 0.025, 3000, fill=0.95)
    plate = E.ObjectEstimate(np.array([0.4, 0.0, 0.011]), np.array([0.25, 0.24, 0.022]), 0.2, 0.022, 3000, fill=0.79)
    assert not E.is_round(book, cfg) and E.is_round(plate, cfg)
    G.check_size(plate, cfg)  # wider than the hand, but it has a rim
    wide_book = E.ObjectEstimate(book.centroid, np.array([0.22, 0.19, 0.025]), 0.2, 0.025, 3000, fill=0.95)
    with pytest.raises(F.TooLarge):
        G.check_size(wide_book, cfg)
    assert 0.15 < H.hand_span(cfg) < 0.18
