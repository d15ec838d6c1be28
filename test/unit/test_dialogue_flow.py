"""Scripted dialogues against fake ground/arm calls: ambiguity solved by one correction, yes/no answers, silence,
unknown words, cancel during a pick, put with and without an object in the hand."""
import pytest

from ingress_ros1.dialogue import phrases
from ingress_ros1.dialogue.types import GroundAnswer

from dialogue_helpers import BOXES, ambiguous, make, say


def test_ambiguous_command_solved_with_one_correction():
    w, m = make()
    say(m, "pick up the red cup")
    assert m.state == "waiting_for_answer"
    assert w.said == ["Do you mean the red cup on the right?"]
    assert w.arm == [("point", w.arm[0][1])] and w.arm[0][1].box == BOXES[0]  # pointed at the asked candidate
    say(m, "no, the one on the left")
    q = w.queries[-1]
    assert q.expression == "the cup on the left"
    assert q.excluded_idxs == [0] and q.candidate_idxs == [] and q.boxes == BOXES and q.scene == "scene-1"  # all left
    assert w.arm[-1][0] == "pick" and w.arm[-1][1].box == BOXES[1]
    assert w.states == ["grounding", "asking", "waiting_for_answer", "grounding", "picking", "done"]
    assert w.said[-1] == phrases.have_where("the cup on the left")
    assert len(w.queries) == 2


@pytest.mark.parametrize("answer", ["yes", "Yeah.", "yep", "correct", "that one", "that's it"])
def test_yes_picks_the_asked_candidate(answer):
    w, m = make()
    say(m, "pick up the red cup")
    say(m, answer)
    assert w.arm[-1][0] == "pick" and w.arm[-1][1].box == BOXES[0]
    assert phrases.picking("the red cup on the right") in w.said
    assert m.holding == "the red cup on the right"
    assert len(w.queries) == 1


@pytest.mark.parametrize("answer", ["no", "nope", "not that one", "wrong"])
def test_no_moves_on_to_the_other_candidate(answer):
    w, m = make(lambda q: ambiguous(q, candidates=(0, 1, 2)))
    say(m, "pick up the cup")
    say(m, answer)
    assert w.queries[-1].excluded_idxs == [0] and w.queries[-1].candidate_idxs == []  # every object not rejected
    assert m.state == "waiting_for_answer" and w.said[-1] == "Do you mean box 1?"
    assert w.arm[-1][0] == "point" and w.arm[-1][1].box == BOXES[1]
    say(m, "no")
    assert w.queries[-1].excluded_idxs == [0, 1]
    assert w.arm[-1] [0] == "pick" and w.arm[-1][1].box == BOXES[2]


def test_no_to_the_last_candidate_gives_up_cleanly():
    def grounder(q):
        return GroundAnswer(True, "", 0, True, [0], "Do you mean the cup?", 0, BOXES)
    w, m = make(grounder)
    say(m, "pick up the cup")
    say(m, "no")
    assert m.state == "error" and w.said[-1] == phrases.out_of_candidates("the cup")
    say(m, "pick up the cup")  # a new command works from error
    assert m.state == "waiting_for_answer"


def test_description_regrounds_every_object_without_rejecting():
    w, m = make(lambda q: ambiguous(q, candidates=(0, 1, 2)))
    say(m, "pick up the cup")
    say(m, "the one on the left")
    q = w.queries[-1]
    assert q.expression == "the cup on the left" and q.excluded_idxs == [] and q.candidate_idxs == []
    assert w.arm[-1][0] == "pick" and w.arm[-1][1].box == BOXES[2]


def test_silence_reasks_once_then_resets():
    w, m = make(answer_timeout_s=5.0)
    say(m, "pick up the red cup")
    w.t = 4.0
    m.tick()
    m.pump()
    assert m.state == "waiting_for_answer" and len(w.said) == 1
    w.t = 5.5
    m.tick()
    m.pump()
    assert w.said[-1] == phrases.ask_again("Do you mean the red cup on the right?")
    assert m.state == "waiting_for_answer"
    w.t = 10.0
    m.tick()
    m.pump()
    assert m.state == "waiting_for_answer"
    w.t = 11.0
    m.tick()
    m.pump()
    assert m.state == "idle" and w.said[-1] == phrases.GAVE_UP_SILENT
    say(m, "yes")  # the question is gone
    assert w.said[-1] == phrases.NOTHING_ASKED and not any(k == "pick" for k, _ in w.arm)


@pytest.mark.parametrize("text", ["blah blah", "", "   ", "what is the weather"])
def test_unknown_words_or_nothing_get_a_clarifying_reply(text):
    w, m = make()
    say(m, text)
    assert m.state == "idle" and w.said[-1] == (phrases.not_understood(text) if text.strip() else phrases.NOTHING_HEARD)
    say(m, "pick up the red cup")
    n = len(w.said)
    say(m, text)
    assert m.state == "waiting_for_answer" and len(w.said) == n + 1
    assert w.said[-1] == phrases.clarify_answer("Do you mean the red cup on the right?")


def test_cancel_during_pick_cancels_the_arm_and_ignores_its_late_result():
    w, m = make(lambda q: GroundAnswer(True, "", 1, False, [1], "", -1, BOXES), auto_arm=False)
    say(m, "pick up the bottle")
    assert m.state == "picking"
    say(m, "what are you doing")
    assert m.state == "picking" and w.said[-1] == phrases.busy_picking("the bottle")
    say(m, "stop")
    assert m.state == "idle" and w.cancels == 1 and w.said[-1] == phrases.STOPPED
    w.finish_arm(False, "preempted")
    m.pump()
    assert m.state == "idle" and w.said[-1] == phrases.STOPPED


def test_pick_timeout_cancels_and_reports():
    w, m = make(lambda q: GroundAnswer(True, "", 1, False, [1], "", -1, BOXES), auto_arm=False, pick_timeout_s=30)
    say(m, "pick up the bottle")
    w.t = 31
    m.tick()
    m.pump()
    assert m.state == "error" and w.cancels == 1
    assert w.said[-1] == phrases.pick_failed("the bottle", phrases.took_too_long("pick"))


def test_put_needs_an_object_in_the_hand_and_pick_and_put_does_both():
    w, m = make(lambda q: GroundAnswer(True, "", 2 if "plate" in q.expression else 1, False, [1], "", -1, BOXES))
    say(m, "put it on the plate")
    assert m.state == "idle" and w.said[-1] == phrases.NOT_HOLDING
    say(m, "pick up the mug and put it next to the plate")
    assert [k for k, _ in w.arm] == ["pick", "put"]
    assert w.arm[1][1].box == BOXES[2] and w.arm[1][1].relation == "right"  # next_to_relation default
    assert m.state == "done" and m.holding == "" and w.said[-1] == phrases.placed("the mug", "right", "the plate")
    say(m, "give me the mug")
    assert m.holding == "the mug" and w.said[-1] == phrases.here_is("the mug")
    say(m, "put it behind the plate")
    assert w.arm[-1][1].relation == "behind" and m.holding == ""


def test_grounding_failure_and_broken_answers_never_crash():
    w, m = make(lambda q: GroundAnswer(False, "no recent image"))
    say(m, "pick up the cup")
    assert m.state == "error" and w.said[-1] == phrases.not_found("the cup", "no recent image")
    w2, m2 = make(lambda q: GroundAnswer(True, "", 7, False, [7], "", -1, BOXES))  # index without a box
    say(m2, "pick up the cup")
    assert m2.state == "error" and w2.said[-1] == phrases.went_wrong(phrases.no_box(7))
    say(m2, "start over")
    assert m2.state == "idle"


def test_a_degenerate_question_is_asked_but_later_lines_use_the_users_words():
    w, m = make(lambda q: ambiguous(q, words="the the the the"))
    say(m, "pick up the red cup")
    assert w.said == ["Do you mean the the the the?"]
    say(m, "yes")
    assert w.said[-2] == phrases.picking("the red cup") and m.holding == "the red cup"


def test_later_lines_name_the_asked_object_by_the_answers_words_not_by_reading_the_question():
    w, m = make(lambda q: GroundAnswer(True, "", 0, True, [0, 1], "Is it the red mug?", 1, BOXES, "the red mug"))
    say(m, "pick up the cup")
    assert w.said == ["Is it the red mug?"]
    say(m, "yes")
    assert w.arm[-1][0] == "pick" and w.arm[-1][1].box == BOXES[1]
    assert w.said[-2:] == [phrases.picking("the red mug"), phrases.have_where("the red mug")]
