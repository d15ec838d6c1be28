"""The uniqueness check: an expression's meaning must be clearly true of its target and clearly false of the rest."""
from ingress_ros1 import config
from ingress_ros1.corpus.attributes import Desc, size_word
from ingress_ros1.corpus.uniqueness import Meaning, is_unique, resolve
from corpus_helpers import scene

CFG = config.settings("corpus").relations  # the shipped thresholds
TWO_CUPS = scene(("cup", "red", -0.2, 0.6), ("cup", "blue", 0.2, 0.6), ("bowl", "green", 0.0, 0.6))


def test_the_cup_with_two_cups_is_rejected():
    m = Meaning(Desc("cup"))
    assert resolve(m, TWO_CUPS, CFG).definite == [0, 1]
    assert not is_unique(m, 0, TWO_CUPS, CFG)
    assert not is_unique(m, 1, TWO_CUPS, CFG)


def test_colour_or_relation_makes_it_unique():
    assert is_unique(Meaning(Desc("cup", colour="red")), 0, TWO_CUPS, CFG)
    assert not is_unique(Meaning(Desc("cup", colour="red")), 1, TWO_CUPS, CFG)
    assert is_unique(Meaning(Desc("bowl")), 2, TWO_CUPS, CFG)
    left = Meaning(Desc("cup"), "left_of", (Desc("bowl"),))
    assert is_unique(left, 0, TWO_CUPS, CFG) and not is_unique(left, 1, TWO_CUPS, CFG)
    assert is_unique(Meaning(Desc("cup"), "rightmost"), 1, TWO_CUPS, CFG)


def test_landmark_must_be_unique_itself():
    m = Meaning(Desc("bowl"), "right_of", (Desc("cup"),))  # which cup?
    assert resolve(m, TWO_CUPS, CFG).error is not None
    assert not is_unique(m, 2, TWO_CUPS, CFG)
    assert is_unique(Meaning(Desc("bowl"), "right_of", (Desc("cup", colour="red"),)), 2, TWO_CUPS, CFG)


def test_borderline_competitor_makes_it_ambiguous():
    objs = scene(("cup", "red", -0.2, 0.6), ("cup", "red", -0.08, 0.72), ("bowl", "green", 0.0, 0.6))
    # cup 1 is diagonally behind-left of the bowl: "left of" is too close to call for it, so "the cup left of the bowl"
    # is rejected
    m = Meaning(Desc("cup"), "left_of", (Desc("bowl"),))
    res = resolve(m, objs, CFG)
    assert res.definite == [0] and res.unclear == [1]
    assert not is_unique(m, 0, objs, CFG)


def test_relative_size_words():
    objs = scene(("mug", "red", -0.2, 0.6, {"size": "large"}), ("mug", "red", 0.2, 0.6), ("mug", "red", 0.0, 0.8),
                 ("bowl", "red", 0.0, 0.4, {"size": "large"}))
    assert size_word(objs[0], objs) == "big"
    assert size_word(objs[1], objs) is None  # two medium mugs: neither is the small one
    assert size_word(objs[3], objs) is None  # the only bowl has nothing to be bigger than
    assert is_unique(Meaning(Desc("mug", size="big")), 0, objs, CFG)
    assert not is_unique(Meaning(Desc("mug", colour="red")), 0, objs, CFG)


def test_between_two_landmarks_and_generic_nouns():
    objs = scene(("cup", "red", 0.0, 0.6), ("bowl", "red", -0.2, 0.6), ("plate", "blue", 0.2, 0.6),
                 ("cup", "red", 0.3, 0.9))
    m = Meaning(Desc("cup"), "between", (Desc("bowl"), Desc("plate")))
    assert is_unique(m, 0, objs, CFG)
    assert not is_unique(Meaning(Desc(None, colour="red")), 0, objs, CFG)  # "the red one": three red objects
    assert is_unique(Meaning(Desc(None, colour="blue")), 2, objs, CFG)


def test_hidden_targets_and_landmarks():
    objs = scene(("cup", "red", -0.2, 0.6), ("bowl", "green", 0.0, 0.6, {"pixels": 10}))
    assert not is_unique(Meaning(Desc("cup"), "left_of", (Desc("bowl"),)), 0, objs, CFG, min_pixels=250)
    assert is_unique(Meaning(Desc("cup"), "left_of", (Desc("bowl"),)), 0, objs, CFG, min_pixels=0)
