"""The simulated tabletop: deterministic scenes, boxes that match the objects, metric depth that matches the
geometry."""
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from ingress_ros1 import geometry as C
from ingress_ros1.world.bullet import pb
from ingress_ros1.world.catalog import CATEGORIES, COLOURS
from ingress_ros1.world.scene import SceneError, SceneSpec, sample_scene
from ingress_ros1.world.sim_world import SimWorld

# Shapes whose convex collision hull lies visibly outside the rendered mesh (openings, thin or curved parts). Bowls
# and plates collide as a compound of convex pieces that follows the mesh, so their depth must match the ray hits.
HOLLOW = {"mug", "cup", "banana", "toy duck", "teddy bear", "marker"}
ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def world():
    from ingress_ros1 import config
    w = SimWorld(config.load("world"))
    yield w
    w.close()


def test_catalogue_is_big_enough():
    assert len(CATEGORIES) >= 16 and len(COLOURS) >= 10


def test_sampling_is_deterministic_and_within_reach(world_cfg):
    a, b = sample_scene(7, 10, world_cfg), sample_scene(7, 10, world_cfg)
    assert a.to_json() == b.to_json()
    assert sample_scene(8, 10, world_cfg).to_json() != a.to_json()
    bx, by = world_cfg["robot_base_xyz"][:2]
    for o in a.objects:
        assert world_cfg["reach_min"] <= np.hypot(o.x - bx, o.y - by) <= world_cfg["reach_max"]
    for i, o in enumerate(a.objects):  # uncluttered: footprints never overlap
        for q in a.objects[i + 1:]:
            assert np.hypot(o.x - q.x, o.y - q.y) >= o.radius + q.radius


@pytest.mark.parametrize("n", [0, 16, 500])
def test_bad_object_counts(world_cfg, n):
    with pytest.raises(SceneError, match="between"):
        sample_scene(1, n, world_cfg)


def test_bad_seed_and_category(world_cfg):
    with pytest.raises(SceneError, match="integer"):
        sample_scene("3", 3, world_cfg)
    with pytest.raises(SceneError, match="unknown category"):
        sample_scene(3, 3, world_cfg, categories=["spoon"])
    with pytest.raises(SceneError, match="unknown category"):
        SceneSpec.from_json('{"seed": 1, "objects": [{"category": "spoon", "colour": "red", "size": "small", '
                            '"x": 0, "y": 0, "yaw": 0}]}')


def test_render_is_deterministic_per_seed(world, world_cfg):
    spec = sample_scene(21, 6, world_cfg)
    world.load(spec)
    f1 = world.render()
    world.load(SceneSpec.from_json(spec.to_json()))
    f2 = world.render()
    assert np.array_equal(f1.rgb, f2.rgb) and np.allclose(f1.depth, f2.depth)


def test_boxes_match_projected_geometry(world, world_cfg):
    """Each box from the mask lies inside the projection of the body's 3-D bounding box, and covers most of it."""
    world.load(sample_scene(5, 8, world_cfg))
    frame = world.render()
    covered = []
    for o in world.ground_truth(frame):
        lo, hi = pb.getAABB(o.body_id, physicsClientId=world.client)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        uv = C.project(C.world_to_cam(corners, frame.R, frame.t), frame.K)
        x1, y1 = uv.min(0) - 2
        x2, y2 = uv.max(0) + 2
        bx1, by1, bx2, by2 = o.box
        assert x1 <= bx1 and y1 <= by1 and bx2 <= x2 and by2 <= y2, (o.category, o.box, (x1, y1, x2, y2))
        covered.append((bx2 - bx1) * (by2 - by1) > 0.3 * (x2 - x1) * (y2 - y1))
    assert np.mean(covered) >= 0.75  # only occluded objects may show much less than their 3-D extent


def test_depth_matches_ray_cast(world, world_cfg):
    """Depth at each box centre equals the optical-axis distance of a ray hit through that pixel (within 1 cm)."""
    world.load(sample_scene(9, 8, world_cfg))
    frame = world.render()
    for o in world.ground_truth(frame):
        mask = (frame.seg & 0xFFFFFF) == o.body_id
        ys, xs = np.nonzero(mask)
        k = np.argmin((xs - xs.mean()) ** 2 + (ys - ys.mean()) ** 2)  # the object pixel nearest its centre
        u, v = xs[k], ys[k]
        ray = frame.R @ np.array([(u + 0.5 - frame.K.cx) / frame.K.fx, (v + 0.5 - frame.K.cy) / frame.K.fy, 1.0])
        hit = pb.rayTest(frame.t.tolist(), (frame.t + 3 * ray).tolist(), physicsClientId=world.client)[0]
        assert hit[0] == o.body_id, o.category
        z_hit = (np.asarray(hit[3]) - frame.t) @ frame.R[:, 2]
        if o.category in HOLLOW:  # rays hit the convex collision hull; the camera sees into the opening
            assert frame.depth[v, u] > z_hit - 0.01, (o.category, frame.depth[v, u], z_hit)
        else:
            assert abs(frame.depth[v, u] - z_hit) < 0.01, (o.category, frame.depth[v, u], z_hit)


def test_bowls_and_plates_are_hollow(world, world_cfg):
    """A small ball dropped into a bowl or onto a plate comes to rest on its inner floor, not on a solid hull's top."""
    from ingress_ros1.world.catalog import SIZES
    from ingress_ros1.world.scene import ObjectSpec
    spec = SceneSpec(0,
                     [ObjectSpec("bowl", "red", "large", -0.15, 0.0, 0.0),
                      ObjectSpec("plate", "white", "medium", 0.15, 0.0, 0.0)])
    world.load(spec)
    cid, top = world.client, world_cfg["table_top_z"]
    sphere = pb.createCollisionShape(pb.GEOM_SPHERE, radius=0.005, physicsClientId=cid)
    balls = [pb.createMultiBody(0.01, sphere, -1, [x, 0.0, top + 0.12], physicsClientId=cid) for x in (-0.15, 0.15)]
    world.step(480)
    z = [pb.getBasePositionAndOrientation(b, physicsClientId=cid)[0][2] - top for b in balls]
    for b in balls:
        pb.removeBody(b, physicsClientId=cid)
    assert z[0] < 0.02 < 0.05 * SIZES["large"], z  # bowl: floor at ~7 mm, rim at 5.5 cm
    assert z[1] < 0.019, z                          # plate: centre at 1 cm, rim at 2 cm (+ the ball's 5 mm radius)


@pytest.mark.parametrize("category", ["teddy bear", "toy duck"])
def test_pybullet_data_models_stand_where_the_spec_puts_them(world, category):
    """The teddy's URDF origin lies 13-17 cm off its shape: the world centres the footprint on the spec's (x, y)."""
    from ingress_ros1.world.scene import ObjectSpec
    for size, yaw in (("large", 0.0), ("small", 2.0)):
        world.load(SceneSpec(0, [ObjectSpec(category, "white", size, 0.1, -0.05, yaw)]))
        lo, hi = pb.getAABB(world.bodies[0], -1, physicsClientId=world.client)
        assert np.hypot((lo[0] + hi[0]) / 2 - 0.1, (lo[1] + hi[1]) / 2 + 0.05) < 0.015, (category, size, lo, hi)


@pytest.mark.parametrize("category", ["teddy bear", "mug"])
def test_the_shape_centre_turns_with_the_object_and_stays_on_its_shape(world, category):
    """The teddy's body origin lies ~2 cm off its shape: a turn about the shape's centre moves the origin, not the
    centre (bench-pick measures placements there)."""
    from ingress_ros1.world.scene import ObjectSpec
    world.load(SceneSpec(0, [ObjectSpec(category, "white", "large", 0.1, -0.05, 0.3)]))
    b, cid = world.bodies[0], world.client
    lo, hi = (np.array(v) for v in pb.getAABB(b, -1, physicsClientId=cid))
    c0 = world.shape_centre(b)
    assert np.abs(c0 - (lo + hi) / 2).max() < 0.004, (c0, lo, hi)
    pos, q = (np.array(v) for v in pb.getBasePositionAndOrientation(b, physicsClientId=cid))
    turn = np.array(pb.getMatrixFromQuaternion(pb.getQuaternionFromEuler([0, 0, 1.2]))).reshape(3, 3)
    q2 = pb.multiplyTransforms([0, 0, 0], pb.getQuaternionFromEuler([0, 0, 1.2]), [0, 0, 0], q)[1]
    pb.resetBasePositionAndOrientation(b, c0 + turn @ (pos - c0), q2, physicsClientId=cid)  # turned about c0
    np.testing.assert_allclose(world.shape_centre(b), c0, atol=1e-6)
    moved = np.hypot(*(np.array(pb.getBasePositionAndOrientation(b, physicsClientId=cid)[0]) - pos)[:2])
    assert (moved > 0.01) == (category == "teddy bear"), moved


def test_object_positions_agree_with_depth(world, world_cfg):
    """Back-projecting an object's mask with depth lands its points near the object's known position."""
    world.load(sample_scene(3, 6, world_cfg))
    frame = world.render()
    for o in world.ground_truth(frame):
        pts = C.backproject(frame.depth, frame.K, (frame.seg & 0xFFFFFF) == o.body_id)
        pts_w = pts @ frame.R.T + frame.t
        assert np.linalg.norm(np.median(pts_w[:, :2], 0) - np.asarray(o.position[:2])) < 0.08, o.category


def _cli(*args):
    return subprocess.run([str(ROOT / "ingress"), *args], capture_output=True, text=True, timeout=120)


def test_scene_cli_writes_files(tmp_path):
    r = _cli("scene", "--seed", "3", "--objects", "4", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    for f in ("rgb.png", "depth.npy", "camera.json", "objects.json", "scene.json"):
        assert (tmp_path / f).exists()
    objs = json.loads((tmp_path / "objects.json").read_text())
    assert len(objs) == 4 and {"category", "colour", "size", "position", "box", "label"} <= set(objs[0])
    cam = json.loads((tmp_path / "camera.json").read_text())
    assert np.load(tmp_path / "depth.npy").shape == (cam["height"], cam["width"])
    again = tmp_path / "again"
    assert _cli("scene", "--spec", str(tmp_path / "scene.json"), "--out", str(again)).returncode == 0
    assert (again / "rgb.png").read_bytes() == (tmp_path / "rgb.png").read_bytes()


@pytest.mark.parametrize("args, words", [
    (["--objects", "0"], "between"), (["--objects", "500"], "between"), (["--seed", "abc"], "invalid int"),
    (["--categories", "spoon"], "unknown category"), (["--out", "/proc/forbidden"], "cannot write"),
])
def test_scene_cli_bad_input(tmp_path, args, words):
    argv = ["scene", "--out", str(tmp_path)] + args if "--out" not in args else ["scene"] + args
    r = _cli(*argv)
    assert r.returncode != 0
    assert words in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
