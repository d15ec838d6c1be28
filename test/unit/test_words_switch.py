"""The relational stage's words check (relational_stage.words_switch): the networks' first choice gives way to the
best-scored member of R' that the referent's own words are surely true of, only where they are surely not true of
the first choice; a colour the captions contradict is read without a network pass."""
from types import SimpleNamespace

from ingress_ros1.grounding import relational_stage
from ingress_ros1.grounding.beliefs import Belief

CAPTIONS = ["the blue cup", "the red cup", "the red bowl", "the red cup", "the cup"]
BELIEFS = [Belief("blue", "cup", None, ""), Belief("red", "cup", None, ""), Belief("red", "bowl", None, ""),
           Belief("red", "cup", None, ""), Belief(None, None, None, None, ("cup", "mug"))]


def _fake(own):
    """A Grounder whose beliefs are BELIEFS (and that counts the regions it is asked about) and a query for `own`."""
    asked = []

    def beliefs_of(q, regions, labels=True):
        asked.extend(regions)
        return [BELIEFS[r] for r in regions]
    g = SimpleNamespace(beliefs_of=beliefs_of, belief=lambda q, r, labels=True: beliefs_of(q, [r], labels)[0])
    return g, SimpleNamespace(own=own, captions=CAPTIONS, switched=False), asked


def test_a_first_choice_the_words_surely_do_not_fit_gives_way_to_the_best_scored_one_they_do():
    g, q, asked = _fake("the red cup")
    best = {0: 5.0, 2: 4.0, 3: 3.0, 1: 2.0}  # region 2 is red but a bowl; 3 scores better than 1
    assert relational_stage.words_switch(g, q, [0, 2], best) == [3, 0, 2] and q.switched
    assert 0 not in asked  # the first choice's colour clashes with the words: no network pass for it


def test_a_first_choice_the_words_fit_or_may_fit_stays():
    g, q, _ = _fake("the red cup")
    assert relational_stage.words_switch(g, q, [1, 3], {1: 5.0, 3: 4.0}) == [1, 3] and not q.switched
    g, q, _ = _fake("the cup")
    assert relational_stage.words_switch(g, q, [4, 1], {4: 5.0, 1: 4.0}) == [4, 1]  # it may be a cup
    g, q, asked = _fake("the shiny one")
    assert relational_stage.words_switch(g, q, [0, 1], {0: 5.0, 1: 4.0}) == [0, 1] and asked == []  # says nothing


def test_no_switch_without_another_member_the_words_are_surely_true_of():
    g, q, asked = _fake("the blue bowl")
    assert relational_stage.words_switch(g, q, [2, 0], {2: 5.0, 0: 4.0, 1: 3.0}) == [2, 0] and not q.switched
    assert asked == [0]  # the red cup's caption rules it out; the blue cup is believed, and is no bowl
