"""The guards and actions of the state machine's table (state_machine.TABLE names them): what each rule does to
the task and what the robot says; mixed into DialogueManager, which supplies the queue and the operations."""
from __future__ import annotations

import logging
import re
from ..errors import InputError
from . import phrases
from .commands import Task, Unknown, merge_correction
from .types import ArmTarget, GroundAnswer, Job, Outcome

log = logging.getLogger("ingress.dialogue")


def _described(words: str, fallback: str) -> str:
    """The asked object's words (the grounding answer's question_words) for later lines; the user's words when
    there are none or they are degenerate (a word three times in a row, as an undertrained captioner produces)."""
    if not words.strip() or re.search(r"\b(\w+)(?:\s+\1\b){2}", words, re.I):
        return fallback
    return words.strip()


class TableActions:
    """Guards return whether a rule applies; actions return True to take the rule's transition (False: stay)."""

    # ---- guards ------------------------------------------------------------------------------------------------
    def grounding_object(self) -> bool:
        return self.job is not None and self.job.phase == "object"

    def has_reference(self) -> bool:
        return self.job is not None and self.job.task.action == "pick_and_put"

    def others_left(self) -> bool:
        return self.job is not None and bool(self._remaining())

    def may_ask_again(self) -> bool:
        return self.job is not None and self.job.reasks < self.cfg.max_reasks

    # ---- actions -----------------------------------------------------------------------------------------------
    def ignore(self) -> bool:
        log.info("ignored in %s", self.state)
        return True

    def start_task(self) -> bool:
        t: Task = self._input
        if t.relation == "next_to":
            t = Task(t.action, t.obj, self.cfg.next_to_relation, t.ref)
        if t.action == "put" and not self.holding:
            self._say(phrases.NOT_HOLDING)
            return False
        if t.action != "put" and self.holding:
            self._say(phrases.already_holding(self.holding))
            return False
        try:
            scene = self.io.snapshot()
        except InputError as e:
            self._say(phrases.cannot_see(e))
            return False
        self._cancel_op()
        phase = "reference" if t.action == "put" else "object"
        base = t.ref if phase == "reference" else t.obj
        self.job = Job(t, phase, scene, base)
        self._ground(base, [])
        return True

    def suggest_command(self) -> bool:
        self._say(phrases.suggest_command(self._input.expression))
        return True

    def nothing_asked(self) -> bool:
        self._say(phrases.NOTHING_ASKED)
        return True

    def cancel_task(self) -> bool:
        busy = self.job is not None or self.op is not None
        self._cancel_op()
        self.job = None
        self._say(phrases.STOPPED if busy else phrases.OK)
        return True

    def reset_dialogue(self) -> bool:
        self._cancel_op()
        self.job = None
        self._say(phrases.START_OVER)
        return True

    def clarify_command(self) -> bool:
        if isinstance(self._input, Unknown) and self._input.kind == "unknown":
            self._say(phrases.not_understood(self._input.text))
        else:
            self._say(phrases.NOTHING_HEARD)
        return True

    def say_busy(self) -> bool:
        if self.state == "picking":
            self._say(phrases.busy_picking(self.job.chosen))
        else:
            self._say(phrases.busy_putting(self.holding or phrases.IT))
        return True

    def say_still_looking(self) -> bool:
        self._say(phrases.STILL_LOOKING)
        return True

    def ask(self) -> bool:
        r: GroundAnswer = self._result
        j = self.job
        j.boxes = [list(b) for b in r.boxes] or j.boxes
        j.candidates = [c for c in r.candidate_idxs if c not in j.excluded]
        j.question_idx = r.question_idx if r.question_idx in j.candidates else j.candidates[0]
        j.question = r.question or phrases.FALLBACK_QUESTION
        j.question_words = r.question_words if r.question else ""
        j.reasks = 0
        self._start("point", self.cfg.point_timeout_s, self.io.point, ArmTarget(j.scene, self._box(j.question_idx)))
        self._say(j.question)
        return True

    def start_waiting(self) -> bool:
        self.answer_deadline = self.io.now() + self.cfg.answer_timeout_s
        return True

    def clarify_answer(self) -> bool:
        if self.state == "waiting_for_answer":
            self.answer_deadline = self.io.now() + self.cfg.answer_timeout_s
        self._say(phrases.clarify_answer(self.job.question))
        return True

    def ask_again(self) -> bool:
        self.job.reasks += 1
        self.answer_deadline = self.io.now() + self.cfg.answer_timeout_s
        self._say(phrases.ask_again(self.job.question))
        return True

    def give_up_silent(self) -> bool:
        self._cancel_op()
        self.job = None
        self._say(phrases.GAVE_UP_SILENT)
        return True

    # After an answer the expression is grounded again over every object not rejected ("what is left"), and the
    # grounder's calibrated rule decides again whether to act or ask: the offered set can miss the object meant.
    def reject(self) -> bool:
        j = self.job
        self._cancel_op()
        j.excluded.append(j.question_idx)
        self._ground(j.expression, [])
        return True

    def reject_and_refine(self) -> bool:
        j = self.job
        self._cancel_op()
        j.excluded.append(j.question_idx)
        self._ground(merge_correction(j.base, self._input.expression), [])
        return True

    def refine_among_all(self) -> bool:
        return self.reject_and_refine()

    def refine(self) -> bool:
        j = self.job
        self._cancel_op()
        self._ground(merge_correction(j.base, self._input.expression), [])
        return True

    def out_of_candidates(self) -> bool:
        self._cancel_op()
        self._say(phrases.out_of_candidates(self.job.base))
        self.job = None
        return True

    def _chosen_idx(self) -> int:
        if isinstance(self._result, GroundAnswer) and self.state == "grounding":
            r: GroundAnswer = self._result
            self.job.boxes = [list(b) for b in r.boxes] or self.job.boxes
            self.job.chosen = self.job.expression
            return r.referred_idx
        self.job.chosen = _described(self.job.question_words, self.job.expression)
        return self.job.question_idx

    def start_pick(self) -> bool:
        j = self.job
        box = self._box(self._chosen_idx())
        self._cancel_op()
        self._start("pick", self.cfg.pick_timeout_s, self.io.pick, ArmTarget(j.scene, box))
        self._say(phrases.picking(j.chosen))
        return True

    def start_put(self) -> bool:
        j = self.job
        box = self._box(self._chosen_idx())
        self._cancel_op()
        rel = j.task.relation
        self._start("put", self.cfg.put_timeout_s, self.io.put, ArmTarget(j.scene, box, rel))
        self._say(phrases.putting(self.holding, rel, j.chosen))
        return True

    def ground_reference(self) -> bool:
        j = self.job
        self.holding = j.chosen
        try:
            scene = self.io.snapshot()
        except InputError as e:
            raise InputError(phrases.table_out_of_sight(e)) from None
        self.job = Job(j.task, "reference", scene, j.task.ref)
        self._ground(j.task.ref, [])
        self._say(phrases.have(self.holding))
        return True

    def report_picked(self) -> bool:
        self.holding = self.job.chosen
        if self.job.task.action == "give":
            self._say(phrases.here_is(self.holding))
        else:
            self._say(phrases.have_where(self.holding))
        self.job = None
        return True

    def report_placed(self) -> bool:
        self._say(phrases.placed(self.holding, self.job.task.relation, self.job.chosen))
        self.holding = ""
        self.job = None
        return True

    def report_not_found(self) -> bool:
        r: GroundAnswer = self._result
        self._say(phrases.not_found(self.job.expression, r.message if not r.success else ""))
        self.job = None
        return True

    def report_action_failed(self) -> bool:
        r: Outcome = self._result
        if self.state == "picking":
            self._say(phrases.pick_failed(self.job.chosen, r.message))
            self.holding = ""
        else:
            self._say(phrases.put_failed(self.holding, r.message))
        self.job = None
        return True
