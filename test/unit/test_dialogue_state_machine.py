"""The state table is total (every state x input kind), names only existing actions/guards, and the Machine obeys it."""
import pytest

from ingress_ros1.dialogue import state_machine as sm
from ingress_ros1.dialogue.manager import DialogueManager

from dialogue_helpers import make


def test_every_state_handles_every_input_kind():
    assert set(sm.TABLE) == set(sm.STATES)
    for state in sm.STATES:
        assert set(sm.TABLE[state]) == set(sm.KINDS), state
        for kind, cell in sm.TABLE[state].items():
            assert cell, (state, kind)
            assert cell[-1].when is None, f"{state}/{kind}: the last rule must be unguarded (a fallback)"
            for r in cell:
                assert r.dest is None or r.dest in sm.STATES


def test_every_action_and_guard_exists_on_the_manager():
    for name in sm.actions() + sm.guards():
        assert callable(getattr(DialogueManager, name, None)), name
    assert not set(sm.actions()) & set(sm.KINDS), "an action named like a trigger would shadow it"


def test_cancel_and_start_over_always_end_in_idle():
    for state in sm.STATES:
        for kind in ("cancel", "start_over"):
            assert [r.dest for r in sm.TABLE[state][kind]] == ["idle"], (state, kind)


def test_stale_system_results_are_ignored_where_nothing_is_running():
    for state in sm.RESTING:
        for kind in sm.SYSTEM_KINDS:
            assert sm.TABLE[state][kind] == (sm.Rule("ignore"),)


@pytest.mark.parametrize("state", sm.STATES)
@pytest.mark.parametrize("kind", sm.KINDS)
def test_machine_follows_the_table_for_each_cell(state, kind):
    """Put the machine in `state` with all actions stubbed to succeed and every guard true: it must go to the first
    rule's destination (or stay)."""
    calls = []

    class Stub:
        pass

    stub = Stub()
    for name in sm.actions():
        setattr(stub, name, lambda name=name: calls.append(name) or True)
    for name in sm.guards():
        setattr(stub, name, lambda: True)
    sm.build(stub, initial=state)
    stub.trigger(kind)
    first = sm.TABLE[state][kind][0]
    assert calls == [first.action]
    assert stub.state == (first.dest or state)


def test_guard_false_falls_back_and_failed_action_keeps_state():
    class Stub:
        grounding_object = staticmethod(lambda: False)

    stub = Stub()
    seen = []
    for name in sm.actions():
        setattr(stub, name, lambda name=name: seen.append(name) or name != "start_task")
    for g in sm.guards():
        if not hasattr(stub, g):
            setattr(stub, g, lambda: True)
    sm.build(stub, initial="grounding")
    stub.trigger("ground_unique")
    assert stub.state == "placing" and seen == ["start_put"]
    sm.build(stub, initial="idle")
    stub.trigger("command")
    assert stub.state == "idle"


def test_diagram_and_table_come_from_the_table():
    text = sm.mermaid()
    assert text.startswith("stateDiagram-v2")
    assert "grounding --> asking: ground_ambiguous" in text
    assert "waiting_for_answer --> idle: cancel, start_over, silence" in text
    md = sm.markdown_table()
    assert md.count("\n") == len(sm.STATES) + 1


def test_manager_publishes_each_state_change():
    w, m = make()
    m.post_utterance("pick up the cup")
    m.pump()
    assert w.states[:3] == ["grounding", "asking", "waiting_for_answer"]


def test_docs_diagram_is_up_to_date():
    from pathlib import Path
    from ingress_ros1.cli.dialogue_diagram import DEFAULT, render
    assert Path(DEFAULT).read_text() == render(), "run ./ingress dialogue-diagram"
