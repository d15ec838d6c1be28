"""Looks of the corpus renderer: the standard look is the renderer's own, the held-out look's settings are never
drawn for training, every drawn setting is recorded in scene.json and renders again alike."""
import json
import subprocess

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.corpus.dataset import Job, build
from ingress_ros1.errors import InputError
from ingress_ros1.world import looks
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
