"""Grasp geometry: the finger gap read from the joint angles, upright pads, and the fingertip floor."""
import math

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.robot import estimate as E, grasp as G, hand as H
from ingress_ros1.robot import urdf_gen as U


def test_finger_gap_open_closed_and_one_sided():
    assert H.finger_gap(1.45, 1.45) < 0  # closed on nothing: the fingers cross
    assert H.finger_gap(0.0, 0.0) > 0.04  # open hand
    # a 1.5 cm marker pushed off-centre: one finger nearly closed, the other stalled early -> still a gap
    assert H.finger_gap(1.40, 1.0) > 0.005
    # symmetric pads on a 6 cm object
    q, tip = H.pad_shape(0.03)
    assert H.finger_gap(q, q, tip, tip) == pytest.approx(0.06, abs=2e-3)


@pytest.mark.parametrize("hw", [0.025, 0.035, 0.05, 0.06])
def test_pad_shape_stands_the_tips_upright_at_the_width(hw):
    q, tip = H.pad_shape(hw)
    face = H.finger_face(q, tip)
    distal = face[len(face) // 2:]  # the tip segment's inner face
    assert np.allclose(distal[:, 0], hw, atol=1e-6)  # upright, hw from the centre line
    q_open = H.pad_open_angle(hw + 0.015, tip)
    # knuckles, hand fully open
    widest = U.FINGER_PIVOT[1] + U.PROX_LEN * math.sin(U.FINGER_OPEN_ANGLE) - U.FINGER_T / 2
    clear = H.finger_face(q_open, tip)[len(face) // 2:, 0].min() - hw
    assert q_open < q and clear >= min(0.015, widest - hw) - 1e-6


def test_pad_shape_rejects_what_pads_cannot_span():
    assert H.pad_shape(0.01) is None  # thinner than the knuckles can meet
    assert H.pad_shape(0.09) is None  # wider than the proximal links reach


def test_pad_grasp_keeps_the_fingertips_off_the_table():
    cfg = config.load("mico")
    est = E.ObjectEstimate(np.array([0.35, 0.0, 0.0125]), np.array([0.15, 0.11, 0.025]), 0.0, 0.025, 500)
    cands = G.candidates(est, cfg)
    assert cands and cands[0].kind == "pad"
    g = cands[0]
    low = g.position[2] - H.pad_below_tcp(g.open_angle, g.tip_angle)
    assert low >= cfg["finger_table_clearance"] - 1e-6  # preshaped hand at the grasp pose
    assert g.position[2] >= g.tcp_floor - 1e-6
    assert abs(g.closing @ np.array([0.0, 1.0, 0.0])) > 0.99  # across the book's narrow side


def test_wide_object_gets_a_tip_pinch_that_opens_round_it():
    cfg = config.load("mico")
    est = E.ObjectEstimate(np.array([0.32, 0.05, 0.025]), np.array([0.14, 0.138, 0.05]), 0.3, 0.05, 5000, wide_z=0.048)
    g = G.candidates(est, cfg)[0]
    assert g.kind == "tip pinch" and g.close_tip > g.tip_angle
    face = H.finger_face(g.open_angle, g.tip_angle)
    n = len(face) // 2
    assert face[n + 3 * n // 4, 0] >= 0.07 + cfg["tip_pinch_margin"] - 1e-6  # the opened tips pass outside the rim
    knuckle_height = g.position[2] + (U.TCP_Z - face[n, 1])
    assert knuckle_height > est.top  # the knuckles stay above the bowl; only the tip links reach down beside it
    assert g.position[2] - H.pad_below_tcp(g.open_angle, g.tip_angle) >= cfg["finger_table_clearance"] - 1e-6


def test_plate_is_too_flat_for_a_tip_pinch():
    cfg = config.load("mico")
    est = E.ObjectEstimate(np.array([0.32, 0.05, 0.01]), np.array([0.155, 0.154, 0.02]), 0.3, 0.02, 5000)
    assert all(g.kind != "tip pinch" for g in G.candidates(est, cfg))


def test_far_round_object_also_gets_pads_closing_across_the_radial_direction():
    """Seen from behind the robot, a far apple looks short along the view (its far half is hidden): besides the
    grasps across that narrow side, it gets pads closing across the radial direction, which can lean outwards."""
    cfg = config.load("mico")
    c = np.array([0.52, 0.12, 0.027])
    radial = c[:2] / np.linalg.norm(c[:2])
    est = E.ObjectEstimate(c, np.array([0.051, 0.035, 0.053]), math.atan2(radial[1], radial[0]) + math.pi / 2, 0.053,
                           700)
    across = [g for g in G.candidates(est, cfg) if g.kind == "pad" and abs(g.closing[:2] @ radial) < 1e-6]
    assert across and any(g.approach[:2] @ radial > 0.3 for g in across)  # leaning away from the robot
    near = E.ObjectEstimate(c * 0.6, est.extents, est.yaw, est.top, 700)
    assert not [g for g in G.candidates(near, cfg) if g.kind == "pad"]  # near: only the usual fingertip grasps


def test_palm_low_is_the_palm_end_over_the_object():
    z = 0.2
    assert H.palm_low(np.array([0.3, 0.0, z]), np.array([0.0, 0.0, -1.0]), np.array([0.3, 0.0]), 0.03) \
        == pytest.approx(z + H.PALM_BEHIND_TCP)
    # leaning: the palm end's lowest edge over the object is lower than its centre
    a = np.array([math.sin(0.35), 0.0, -math.cos(0.35)])
    assert H.palm_low(np.array([0.3, 0.0, z]), a, np.array([0.3, 0.0]), 0.04) < z + H.PALM_BEHIND_TCP * math.cos(0.35)
    # the palm 10 cm beside a 3 cm object does not come over it
    assert H.palm_low(np.array([0.3, 0.0, z]), np.array([0.0, 0.0, -1.0]), np.array([0.4, 0.0]), 0.03) is None


def test_pads_on_a_tall_bottle_keep_the_palm_above_its_neck():
    """A 25 cm bottle is widest low down: pads there would put the palm into its neck (the arm then stalls against
    it). The pads go up until the palm's end clears the top; a can's pads stay where it is widest."""
    cfg = config.load("mico")
    c = np.array([0.3, 0.1, 0.126])
    bottle = E.ObjectEstimate(c, np.array([0.075, 0.074, 0.252]), 0.0, 0.252, 3000, wide_z=0.1625)
    pads = [g for g in G.candidates(bottle, cfg) if g.kind == "pad"]
    assert pads
    for g in pads:
        low = H.palm_low(g.position, g.approach, c[:2], 0.0375)
        assert low is None or low >= bottle.top + cfg["palm_clearance"] - 1e-6
    below = H.PALM_BEHIND_TCP - cfg["palm_clearance"]  # vertical pads: TCP this far under the top at most
    assert max(g.position[2] for g in pads if g.approach[2] < -0.999) >= bottle.top - below - 1e-6
    can = E.ObjectEstimate(np.array([0.3, 0.1, 0.06]), np.array([0.066, 0.065, 0.12]), 0.0, 0.12, 3000, wide_z=0.1)
    as_before = G.candidates(can, dict(cfg, palm_clearance=-1.0))  # the palm can never be in the way
    assert [g.position.tolist() for g in G.candidates(can, cfg)] == [g.position.tolist() for g in as_before]


def test_long_wide_round_object_gets_pads_across_its_short_side():
    """A large teddy bear (14 x 11.4 cm seen) is too wide for the pads along its long side and has no rim for a tip
    pinch to hold: pads close across its short side. A bowl seen 14 x 13.8 cm still gets the tip pinch."""
    cfg = config.load("mico")
    yaw = 0.4
    bear = E.ObjectEstimate(np.array([0.27, -0.28, 0.053]), np.array([0.139, 0.114, 0.105]), yaw, 0.105, 3000,
                            wide_z=0.04)
    g = G.candidates(bear, cfg)[0]
    assert g.kind == "pad"
    assert abs(g.closing[:2] @ np.array([-math.sin(yaw), math.cos(yaw)])) > 0.999  # along the short side
    assert H.pad_shape(0.114 / 2) is not None and H.pad_shape(0.139 / 2) is None
