"""Utterances -> typed commands and answers, including the loose ways people answer a question."""
import pytest
from hypothesis import given, settings, strategies as st

from ingress_ros1.dialogue.commands import Answer, Control, Task, Unknown, head_noun, merge_correction, parse


@pytest.mark.parametrize("text, task", [
    ("pick up the red cup", Task("pick", "the red cup")),
    ("Pick the red cup up, please.", Task("pick", "the red cup")),
    ("grab the bottle", Task("pick", "the bottle")),
    ("give me the banana", Task("give", "the banana")),
    ("hand me the small ball please", Task("give", "the small ball")),
    ("put it on the plate", Task("put", "", "on", "the plate")),
    ("put it to the left of the bowl", Task("put", "", "left", "the bowl")),
    ("place it down behind the box", Task("put", "", "behind", "the box")),
    ("put it in front of the mug", Task("put", "", "front", "the mug")),
    ("pick up the mug and put it next to the bottle", Task("pick_and_put", "the mug", "next_to", "the bottle")),
    ("put the red cup on the plate", Task("pick_and_put", "the red cup", "on", "the plate")),
    ("pick up blue can", Task("pick", "the blue can")),
])
def test_commands(text, task):
    assert parse(text) == task


@pytest.mark.parametrize("text", ["yes", "Yes.", "yeah", "yep", "yup", "correct", "that one", "Yes, that one!",
                                  "that's it", "right", "exactly", "sure"])
def test_yes_like(text):
    assert parse(text) == Answer("yes")


@pytest.mark.parametrize("text", ["no", "No.", "nope", "nah", "not that one", "wrong", "incorrect", "the other one"])
def test_no_like(text):
    assert parse(text) == Answer("no")


@pytest.mark.parametrize("text, expr", [
    ("no, the one on the left", "the one on the left"),
    ("No the blue one", "the blue one"),
    ("not that one, the one behind the bowl", "the one behind the bowl"),
    ("no it is the small ball", "the small ball"),
    ("wrong, I mean the green can", "the green can"),
])
def test_corrections_reject_and_describe(text, expr):
    assert parse(text) == Answer("correction", expr)


@pytest.mark.parametrize("text, expr", [("the blue one", "the blue one"), ("I mean the green can", "the green can"),
                                        ("the one on the left", "the one on the left"), ("red cup", "the red cup")])
def test_descriptions(text, expr):
    assert parse(text) == Answer("description", expr)


@pytest.mark.parametrize("text, kind", [("stop", "cancel"), ("Cancel!", "cancel"), ("never mind", "cancel"),
                                        ("stop picking", "cancel"), ("start over", "start_over"),
                                        ("reset", "start_over")])
def test_controls(text, kind):
    assert parse(text) == Control(kind)


@pytest.mark.parametrize("text, kind", [("", "empty"), ("   ", "empty"), ("?!", "empty"), ("um", "empty"),
                                        ("blah blah", "unknown"), ("what is the weather", "unknown"),
                                        ("hello", "unknown")])
def test_unknown_and_empty(text, kind):
    assert isinstance(parse(text), Unknown) and parse(text).kind == kind


def test_correction_borrows_the_original_noun():
    assert head_noun("the red cup left of the bowl") == "cup"
    assert merge_correction("the red cup", "the one on the left") == "the cup on the left"
    assert merge_correction("the red cup", "the blue mug") == "the blue mug"
    assert merge_correction("the one near me", "the one on the left") == "the one on the left"


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=80))
def test_parse_never_raises(text):
    assert isinstance(parse(text), (Task, Answer, Control, Unknown))
