"""The generated language on sampled scenes (no rendering): truthful, unique, varied, and both kinds plentiful."""
from collections import Counter

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.corpus.facts import facts_from_spec
from ingress_ros1.corpus.generate import GenCfg, expressions_for_scene
from ingress_ros1.corpus.scenes import describable, has_style, scene_for, split_of
from ingress_ros1.corpus.uniqueness import is_unique


@pytest.fixture(scope="module")
def corpus():
    wc, cc = config.load("world"), config.load("corpus")
    g = GenCfg.from_dict(cc)
    scenes = []
    for i in range(120):
        split = split_of(i, 5, cc["split_cycle"])
        objs = facts_from_spec(scene_for(i, 5, split, wc, cc), wc)
        scenes.append((split, objs, expressions_for_scene(objs, g, np.random.default_rng(i))))
    return g, scenes


def test_every_expression_is_unique_for_its_target(corpus):
    g, scenes = corpus
    for _, objs, exprs in scenes:
        for e in exprs:
            assert is_unique(e.meaning, e.target, objs, g.relations, g.target_min_pixels), e.text


def test_template_shares_vocabulary_and_kinds(corpus):
    _, scenes = corpus
    exprs = [e for _, _, ex in scenes for e in ex]
    shares = Counter(e.template for e in exprs)
    assert max(shares.values()) / len(exprs) <= 0.10
    words = {w for e in exprs for w in e.text.replace(",", " ").split()}
    assert len(words) >= 300
    kinds = Counter(e.kind for e in exprs)
    assert kinds["self"] >= 0.3 * len(exprs) and kinds["relational"] >= 0.3 * len(exprs)
    relations = Counter(e.meaning.relation for e in exprs)
    for r in ("left_of", "right_of", "in_front_of", "behind", "near", "between", "closest_to", "farthest_from",
              "leftmost", "rightmost", "middle", "second_left"):
        assert relations[r] > 0, r


def test_splits_have_their_properties(corpus):
    _, scenes = corpus
    splits = Counter(s for s, _, _ in scenes)
    assert set(splits) == {"train", "val", "testA", "testB"}
    for split, objs, exprs in scenes:
        if split == "testA":
            assert has_style("testA", objs)
        if split == "testB":
            hard = [o.index for o in objs if not describable(o, objs)]
            assert hard
            # the objects that self-description cannot single out get relational expressions only
            assert all(e.kind == "relational" for e in exprs if e.target in hard)


def test_generation_is_deterministic():
    wc, cc = config.load("world"), config.load("corpus")
    g = GenCfg.from_dict(cc)
    objs = facts_from_spec(scene_for(3, 1, "train", wc, cc), wc)
    a = [e.text for e in expressions_for_scene(objs, g, np.random.default_rng(0))]
    b = [e.text for e in expressions_for_scene(objs, g, np.random.default_rng(0))]
    assert a == b and a


def test_ambiguous_expressions_fit_every_listed_object(corpus):
    """Each fits several clearly visible objects, exactly those its description matches, and never claims one."""
    from ingress_ros1.corpus.attributes import candidates
    from ingress_ros1.corpus.generate import ambiguous_for_scene
    g, scenes = corpus
    n = 0
    for k, (_, objs, _) in enumerate(scenes):
        for e in ambiguous_for_scene(objs, g, np.random.default_rng(k), 3, [o.index for o in objs]):
            assert e.kind == "ambiguous" and len(e.fits) >= 2 and e.target in e.fits
            assert e.fits == tuple(o.index for o in candidates(e.meaning.target, objs)), e.text
            assert not e.text.startswith("the only"), e.text
            n += 1
    assert n >= 100
