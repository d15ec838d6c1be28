"""Looks of the corpus renderer: the standard look is the renderer's own, the held-out look's settings are never
drawn for training, every drawn setting is recorded in scene.json and renders again alike."""
import json
import math
import subprocess

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.corpus.dataset import Job, build
from ingress_ros1.errors import InputError
from ingress_ros1.world import looks, variants
from ingress_ros1.world.bullet import pb
from ingress_ros1.world.catalog import CATEGORIES
from ingress_ros1.world.scene import SceneSpec, sample_scene
from ingress_ros1.world.sim_world import SimWorld

TRAINING_LOOKS = ("standard", "varied")


def _inside(v, lo_hi):
    lo, hi = (float(x) for x in lo_hi)
    return lo <= v <= hi


def _heldout_values(look):
    """The recorded values of `look` that fall inside a held-out range."""
    held = config.load("corpus")["looks"]["heldout"]
    return {k: v for k in held for v in looks.values(look, k) if _inside(v, held[k])}


def test_heldout_ranges_lie_outside_every_training_look():
    cfg = config.load("corpus")["looks"]
    held = cfg["heldout"]
    assert held and set(held) == set(cfg["varied"])
    for name in TRAINING_LOOKS:
        for k, (lo, hi) in (cfg[name] or {}).items():
            hlo, hhi = held[k]
            assert hi < hlo or lo > hhi, (name, k)


def test_training_looks_never_draw_a_heldout_setting():
    cc = config.load("corpus")
    for name in TRAINING_LOOKS:
        for i in range(300):
            look = looks.sample(name, cc, 8, np.random.default_rng([5, i]))
            assert look is None if name == "standard" else not _heldout_values(look), (name, i)
    look = looks.sample("heldout", cc, 8, np.random.default_rng(0))
    assert all(_inside(v, cc["looks"]["heldout"][k]) for k in cc["looks"]["heldout"] for v in looks.values(look, k))


def test_shape_variants_are_whole_numbers_and_the_kept_back_ones_only_in_the_heldout_look():
    cc = config.load("corpus")
    vlo, vhi = cc["looks"]["varied"]["shape_variant"]
    hlo, hhi = cc["looks"]["heldout"]["shape_variant"]
    assert vhi < hlo and hhi < variants.COUNT
    seen = {"varied": set(), "heldout": set()}
    for name in seen:
        for i in range(200):
            drawn = looks.sample(name, cc, 6, np.random.default_rng([7, i]))["shape_variant"]
            assert len(drawn) == 6 and all(isinstance(v, int) for v in drawn)
            seen[name] |= set(drawn)
    assert seen["varied"] == set(range(vlo, vhi + 1)) and seen["heldout"] == set(range(hlo, hhi + 1))


def test_table_textures_are_drawn_per_scene_and_a_later_standard_scene_gets_the_wood_back():
    cc = config.load("corpus")
    drawn = {name: {looks.sample(name, cc, 3, np.random.default_rng([9, i]))["table_texture"] for i in range(100)}
             for name in ("varied", "heldout")}
    vlo, vhi = cc["looks"]["varied"]["table_texture"]
    assert drawn["varied"] == set(range(vlo, vhi + 1)) and drawn["heldout"] == {3}
    wcfg = config.load("world")
    w = SimWorld(wcfg)
    try:
        w.load(sample_scene(3, 4, wcfg))
        plain = w.render().rgb
        pictures = []
        for k in range(len(looks.TABLE_TEXTURES)):
            spec = sample_scene(3, 4, wcfg)
            spec.look = {"name": "varied", "seed": 1, "table_texture": k}
            w.load(spec)
            pictures.append(w.render().rgb)
        w.load(sample_scene(3, 4, wcfg))
        again = w.render().rgb
    finally:
        w.close()
    assert np.array_equal(plain, again) and np.array_equal(plain, pictures[0])
    assert all(np.abs(p.astype(int) - plain).mean() > 3 for p in pictures[1:])
    with pytest.raises(InputError, match="table_texture 4"):
        looks.table_texture({"table_texture": 4})


def test_every_variant_is_its_own_shape_within_the_category_footprint_and_variant_0_is_todays():
    for cat, options in variants.VARIANTS.items():
        assert len(options) == variants.COUNT, cat
        c = CATEGORIES[cat]
        objs = [variants.build(cat, 1.0, v).to_obj() for v in range(variants.COUNT)]
        assert objs[0] == c.build(1.0).to_obj() and len(set(objs)) == variants.COUNT, cat
        for v in range(variants.COUNT):
            m = variants.build(cat, 1.0, v)
            assert max(math.hypot(x, y) for x, y, _ in m.v) <= c.footprint + 0.0015, (cat, v)
            assert min(z for _, _, z in m.v) >= 0.0, (cat, v)
            assert (variants.collision(cat, 1.0, v) is None) == (c.collision is None), (cat, v)
    assert variants.build("ball", 1.0, 3).to_obj() == CATEGORIES["ball"].build(1.0).to_obj()  # one shape
    with pytest.raises(InputError, match="shape_variant 4 of a cup"):
        variants.build("cup", 1.0, 4)


def test_every_variant_settles_on_the_table(tmp_path):
    """Each variant of each built category, dropped on the table alone, comes to rest upright on it near where it
    was put (collision shapes sane: no explosion, no sinking through the table)."""
    from ingress_ros1.world.scene import ObjectSpec
    wcfg = config.load("world")
    w = SimWorld(wcfg)
    try:
        for cat in variants.VARIANTS:
            for v in range(variants.COUNT):
                spec = sample_scene(1, 1, wcfg)
                x0, y0 = spec.objects[0].x, spec.objects[0].y
                spec.objects = [ObjectSpec(cat, CATEGORIES[cat].colours[0], "medium", x0, y0, 0.3)]
                spec.look = {"name": "varied", "seed": 1, "shape_variant": [v]}
                w.load(spec)
                w.step(240)
                (x, y, z), q = pb.getBasePositionAndOrientation(w.bodies[0], physicsClientId=w.client)
                up = pb.getMatrixFromQuaternion(q)[8]
                assert math.hypot(x - x0, y - y0) < 0.02 and up > 0.95, (cat, v, x, y, up)
                assert abs(z - wcfg["table_top_z"]) < 0.03, (cat, v, z)
    finally:
        w.close()


def test_unknown_look_is_a_one_line_error(tmp_path):
    with pytest.raises(InputError, match="unknown look 'shiny'.*standard, varied, heldout"):
        looks.check("shiny", config.load("corpus"))
    r = subprocess.run(["./ingress", "dataset", "--scenes", "2", "--look", "shiny", "--out", str(tmp_path / "d")],
                       capture_output=True, text=True, cwd=str(config.CONFIG_DIR.parent), timeout=120)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "shiny" in r.stderr


@pytest.fixture(scope="module")
def corpora(tmp_path_factory):
    """Three train scenes in the varied look, four test scenes held out, two of them also in the standard look."""
    wcfg, cc = config.load("world"), config.load("corpus")
    out = {}
    for name, scenes, splits in (("varied", 3, ["train"]), ("heldout", 17, ["testA", "testB"]),
                                 ("standard", 15, ["testA"])):
        d = tmp_path_factory.mktemp(name)
        build(Job(str(d), 3, wcfg, cc, depth=False, look=name), scenes, progress=False, splits=splits)
        out[name] = d
    return out


def _scene_files(d):
    return sorted(d.glob("scenes/*/scene.json"))


def test_a_heldout_setting_never_appears_in_a_training_scene_json(corpora):
    files = _scene_files(corpora["varied"])
    assert len(files) >= 2
    for f in files:
        look = json.loads(f.read_text())["look"]
        assert look["name"] == "varied" and not _heldout_values(look), f
        assert len(look["shape_variant"]) == len(json.loads(f.read_text())["objects"]), f
    for f in _scene_files(corpora["heldout"]):
        look = json.loads(f.read_text())["look"]
        assert look["name"] == "heldout" and len(_heldout_values(look)) > 0


def test_standard_look_writes_the_renderers_own_scene_and_a_look_renders_again_alike(corpora):
    import cv2
    for f in _scene_files(corpora["standard"]):
        assert "look" not in json.loads(f.read_text())
    f = _scene_files(corpora["heldout"])[0]
    spec = SceneSpec.from_json(f.read_text())
    w = SimWorld(config.load("world"))
    try:
        w.load(spec)
        again = w.render().rgb
        w.load(SceneSpec.from_json(f.read_text().replace('"look"', '"unused"')))  # the same scene, standard look
        plain = w.render().rgb
    finally:
        w.close()
    assert np.array_equal(again, cv2.imread(str(f.parent / "rgb.png"))[:, :, ::-1])
    assert np.abs(again.astype(int) - plain).mean() > 5  # the look really changes the picture


def test_a_standard_spec_round_trips_without_a_look():
    spec = sample_scene(4, 5, config.load("world"))
    d = json.loads(spec.to_json())
    assert "look" not in d and SceneSpec.from_json(spec.to_json()).look is None
