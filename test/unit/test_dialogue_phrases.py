"""The robot's sentences: failure lines start with phrases.SORRY, the leads a listener (the demo) waits for begin
their lines, and the dialogue code says nothing that is not built in phrases."""
import ast
from pathlib import Path

import pytest

from ingress_ros1.dialogue import phrases

SRC = Path(phrases.__file__).resolve().parents[1]


@pytest.mark.parametrize("line", [
    phrases.cannot_see("no camera"), phrases.not_understood("blah"), phrases.clarify_answer("Do you mean x?"),
    phrases.ask_again("Do you mean x?"), phrases.not_found("the cup"), phrases.not_found("the cup", "why"),
    phrases.pick_failed("the cup", ""), phrases.put_failed("", "why"), phrases.went_wrong(ValueError("bad"))])
def test_failure_lines_start_with_sorry(line):
    assert line.startswith(phrases.SORRY + ",")


@pytest.mark.parametrize("lead, line", [
    (phrases.PICKING, phrases.picking("the cup")), (phrases.PUTTING, phrases.putting("the cup", "left", "the plate")),
    (phrases.HAVE, phrases.have("the cup")), (phrases.HAVE, phrases.have_where("the cup")),
    (phrases.HERE_IS, phrases.here_is("the cup")), (phrases.PLACED, phrases.placed("", "front", "the plate"))])
def test_leads_begin_their_lines(lead, line):
    assert line.startswith(lead) and line.endswith((".", "?"))


def test_relations_and_the_unknown_object_are_spoken():
    assert phrases.putting("", "left", "the plate") == phrases.PUTTING + "it to the left of the plate."
    assert phrases.placed("the cup", "on", "the plate") == phrases.PLACED + "the cup is on the plate."
    assert phrases.have_where("the cup").endswith(" " + phrases.WHERE_TO_PUT)
    assert phrases.not_found("the cup") == phrases.not_found("the cup", "")  # no empty brackets
    assert phrases.pick_failed("the cup", "") == phrases.pick_failed("the cup", phrases.ARM_FAILED)


def _said_literals(path: Path):
    """String literals handed straight to a say call (_say, say, _lines.append) in `path`."""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.args and \
                node.func.attr in ("_say", "say", "append") and isinstance(node.args[0], (ast.Constant, ast.JoinedStr)):
            if node.func.attr != "append" or getattr(node.func.value, "attr", "") == "_lines":
                yield node.lineno


@pytest.mark.parametrize("rel", ["dialogue/actions.py", "dialogue/manager.py", "ros/dialogue_manager_node.py"])
def test_the_dialogue_says_only_phrases(rel):
    assert list(_said_literals(SRC / rel)) == []


def test_a_sentence_written_in_place_is_found(tmp_path):
    f = tmp_path / "x.py"
    f.write_text('def a(self):\n    self._say("Hello.")\n    self._lines.append(f"Bye {1}.")\n    x.append("ok")\n')
    assert list(_said_literals(f)) == [2, 3]
