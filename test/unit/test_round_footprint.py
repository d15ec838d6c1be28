"""Round-footprint completion: a ball seen from one side gets its hidden half back; a box keeps its estimate."""
import numpy as np

from ingress_ros1 import config
from ingress_ros1.robot.estimate import estimate
from ingress_ros1.robot.round_footprint import complete_round, fit_round

CAM = np.array([-0.4, 0.3, 0.6])  # camera above and to one side, as in the scenes


def _visible(points, normals):
    """The points whose surface faces the camera, and that are above the table."""
    keep = ((CAM - points) * normals).sum(1) > 0
    return points[keep & (points[:, 2] > 0.006)]


def _ball(centre, r, n=6000, seed=0):
    v = np.random.default_rng(seed).normal(size=(n, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    return _visible(centre + r * v, v)


def _box(centre, size, n=3000, seed=0):
    rng = np.random.default_rng(seed)
    pts, nrm = [], []
    for axis in range(3):
        for sign in (-1, 1):
            p = rng.uniform(-0.5, 0.5, size=(n, 3)) * size
            p[:, axis] = sign * size[axis] / 2
            normal = np.zeros(3)
            normal[axis] = sign
            pts.append(centre + p)
            nrm.append(np.tile(normal, (n, 1)))
    return _visible(np.concatenate(pts), np.concatenate(nrm))


def test_fit_circle_recovers_an_arc():
    t = np.linspace(-1.2, 1.2, 30)
    c, r, rms = fit_round(np.c_[0.3 + 0.04 * np.cos(t), -0.1 + 0.04 * np.sin(t)])
    assert np.allclose(c, [0.3, -0.1], atol=1e-9) and abs(r - 0.04) < 1e-9 and rms < 1e-9


def test_a_ball_seen_from_one_side_gets_its_true_centre_and_width():
    cfg = config.load("mico")
    centre = np.array([0.35, -0.05, 0.035])
    pts = _ball(centre, 0.035)
    est = estimate(pts)
    assert np.linalg.norm(est.centroid[:2] - centre[:2]) > 0.004  # the spread of the near half is off-centre
    done = complete_round(pts, est, CAM[:2], cfg)
    assert done is not None
    assert np.linalg.norm(done.centroid[:2] - centre[:2]) < 0.001
    assert np.allclose(done.extents[:2], 0.07, atol=0.002)


def test_a_box_is_not_taken_for_round():
    cfg = config.load("mico")
    pts = _box(np.array([0.35, 0.1, 0.04]), np.array([0.09, 0.06, 0.08]))
    assert complete_round(pts, estimate(pts), CAM[:2], cfg) is None


def test_a_ball_whose_lower_half_is_hidden_is_found_by_its_sphere():
    cfg = config.load("mico")
    centre = np.array([0.4, 0.02, 0.035])
    pts = _ball(centre, 0.035)
    pts = pts[pts[:, 2] > 0.035]  # a nearer jar hides everything below the equator
    done = complete_round(pts, estimate(pts), CAM[:2], cfg)
    assert done is not None and np.linalg.norm(done.centroid[:2] - centre[:2]) < 0.001
    assert np.allclose(done.extents[:2], 0.07, atol=0.002)


def test_a_block_seen_only_from_above_is_not_a_huge_sphere():
    cfg = config.load("mico")
    rng = np.random.default_rng(1)
    # bench scene 187: only the top face of a block in view (a flat patch fits a 7 m sphere "resting" on the table)
    xy = np.c_[rng.uniform(0.243, 0.266, 200), rng.uniform(-0.022, 0.024, 200)]
    top = np.c_[xy, 0.047 + ((xy - [0.254, 0.001]) ** 2).sum(1) / (2 * 7.0)]  # depth quantisation bows it slightly
    assert complete_round(top, estimate(top), CAM[:2], cfg) is None
