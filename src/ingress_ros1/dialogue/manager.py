"""The dialogue manager: feeds parsed utterances and ground/arm results into the state machine and does each
rule's action through injected callables (say, ground, point, pick, put), so it runs and tests without ROS."""
from __future__ import annotations

import logging
import queue
import re
import time
from dataclasses import dataclass, field
from typing import Any, Callable, List, Optional

from ..errors import InputError
from . import state_machine
from .commands import Answer, Parsed, Task, Unknown, merge_correction, parse

log = logging.getLogger("ingress.dialogue")


@dataclass
class GroundQuery:
    """One grounding call: the expression on the task's scene, restricted to candidates, never the excluded."""
    scene: Any
    expression: str
    boxes: Optional[List[List[float]]]    # None: automatic proposals (first call of a phase)
    candidate_idxs: List[int]
    excluded_idxs: List[int]


@dataclass
class GroundAnswer:
    """What the grounding service said (the fields of Ground.srv the dialogue uses)."""
    success: bool
    message: str = ""
    referred_idx: int = -1
    is_ambiguous: bool = False
    candidate_idxs: List[int] = field(default_factory=list)
    question: str = ""
    question_idx: int = -1
    boxes: List[List[float]] = field(default_factory=list)


@dataclass
class ArmTarget:
    """An arm goal on the task's scene: the object's (or the reference object's) box, and the put relation."""
    scene: Any
    box: List[float]
    relation: str = ""


@dataclass
class Outcome:
    """How an arm action ended."""
    success: bool
    message: str = ""


@dataclass
class DialogueIO:
    """The outside world. ground/point/pick/put start work and call `done` later (from any thread)."""
    say: Callable[[str], None]
    publish_state: Callable[[str], None]
    snapshot: Callable[[], Any]           # the current scene (camera frames); raises InputError if there is none
    ground: Callable[[GroundQuery, Callable[[GroundAnswer], None]], None]
    point: Callable[[ArmTarget, Callable[[Outcome], None]], None]
    pick: Callable[[ArmTarget, Callable[[Outcome], None]], None]
    put: Callable[[ArmTarget, Callable[[Outcome], None]], None]
    cancel_arm: Callable[[], None]
    now: Callable[[], float] = time.monotonic


@dataclass
class Settings:
    """config/dialogue.yaml `manager` section."""
    answer_timeout_s: float = 15.0
    max_reasks: int = 1
    ground_timeout_s: float = 60.0
    point_timeout_s: float = 20.0
    pick_timeout_s: float = 120.0
    put_timeout_s: float = 120.0
    next_to_relation: str = "right"

    @classmethod
    def from_config(cls, d: dict) -> "Settings":
        return cls(**{k: type(getattr(cls, k))(v) for k, v in d.items() if k in cls.__dataclass_fields__})


@dataclass
class _Event:
    kind: str                    # utterance | result | tick
    text: str = ""
    op: int = 0
    payload: Any = None


@dataclass
class _Op:
    id: int
    kind: str                    # ground | point | pick | put
    deadline: float


@dataclass
class _Job:
    task: Task
    phase: str                   # object | reference
    scene: Any = None
    base: str = ""               # the command's expression for this phase
    expression: str = ""         # the one grounded last (after corrections)
    boxes: Optional[List[List[float]]] = None
    candidates: List[int] = field(default_factory=list)
    excluded: List[int] = field(default_factory=list)
    question: str = ""
    question_idx: int = -1
    chosen: str = ""             # words for the chosen object
    reasks: int = 0


_REL_WORDS = {"on": "on", "left": "to the left of", "right": "to the right of", "front": "in front of",
              "behind": "behind"}


def _described(question: str, fallback: str) -> str:
    """The object words of "Do you mean X?" for later lines; the user's words when X is missing or degenerate
    (a word three times in a row, as an undertrained captioner produces)."""
    m = re.match(r"^\s*do you mean\s+(.+?)\s*\?*\s*$", question or "", re.I)
    if not m or re.search(r"\b(\w+)(?:\s+\1\b){2}", m.group(1), re.I):
        return fallback
    return m.group(1)


class DialogueManager:
    """One dialogue at a time; post() from any thread, pump() (or run()) on one thread."""

    def __init__(self, io: DialogueIO, settings: Optional[Settings] = None):
        self.io, self.cfg = io, settings or Settings()
        self.queue: "queue.Queue[_Event]" = queue.Queue()
        self.job: Optional[_Job] = None
        self.holding = ""                 # words for the object in the hand ("" = empty hand)
        self.op: Optional[_Op] = None
        self.answer_deadline: Optional[float] = None
        self._next_op = 0
        self._input: Parsed = Unknown("empty")
        self._result: Any = None
        self._lines: List[str] = []
        self.machine = state_machine.build(self)
        self.history: List[str] = ["idle"]

    # ---- feeding -------------------------------------------------------------------------------------------
    def post_utterance(self, text: str) -> None:
        self.queue.put(_Event("utterance", text=text))

    def tick(self) -> None:
        self.queue.put(_Event("tick"))

    def pump(self) -> None:
        """Handle every queued event (results that actions trigger synchronously included)."""
        while True:
            try:
                ev = self.queue.get_nowait()
            except queue.Empty:
                return
            self._handle(ev)

    def run(self, is_shutdown: Callable[[], bool], tick_s: float = 0.1) -> None:
        """Handle events until is_shutdown(); checks timeouts every tick_s."""
        while not is_shutdown():
            try:
                self._handle(self.queue.get(timeout=tick_s))
            except queue.Empty:
                self._handle(_Event("tick"))

    # ---- dispatch ------------------------------------------------------------------------------------------
    def _handle(self, ev: _Event) -> None:
        if ev.kind == "utterance":
            self._input = parse(ev.text)
            p = self._input
            kind = "command" if isinstance(p, Task) else p.kind
            log.info("heard %r -> %s", ev.text, kind)
            self._fire(kind)
        elif ev.kind == "result":
            if self.op is None or ev.op != self.op.id:
                log.info("dropping a stale result of operation %d", ev.op)
                return
            op, self.op = self.op, None
            self._result = ev.payload
            self._fire(self._result_kind(op.kind, ev.payload))
        elif ev.kind == "tick":
            now = self.io.now()
            if self.op is not None and now > self.op.deadline:
                op = self.op
                log.warning("%s timed out", op.kind)
                if op.kind != "ground":
                    self.io.cancel_arm()
                msg = f"{op.kind} took too long"
                self._handle(_Event("result", op=op.id, payload=GroundAnswer(False, msg) if op.kind == "ground"
                                    else Outcome(False, msg)))
            elif self.state == "waiting_for_answer" and self.answer_deadline is not None and now > self.answer_deadline:
                self.answer_deadline = None
                self._fire("silence")

    @staticmethod
    def _result_kind(op_kind: str, r: Any) -> str:
        if op_kind == "ground":
            if not r.success:
                return "ground_failed"
            if r.is_ambiguous and r.candidate_idxs:
                return "ground_ambiguous"
            return "ground_unique" if r.referred_idx >= 0 else "ground_failed"
        return "action_succeeded" if r.success else "action_failed"

    def _fire(self, kind: str) -> None:
        before = self.state
        try:
            self.trigger(kind)
        except Exception as e:  # a bug in an action must not end the dialogue; say so and rest in error
            log.exception("dialogue action failed on %s in %s", kind, before)
            self._cancel_op()
            self.job = None
            self.machine.set_state("error")
            self._lines.append(f"Sorry, something went wrong: {e}.")
        if self.state != before:
            self.history.append(self.state)
            self.io.publish_state(self.state)
        lines, self._lines = self._lines, []
        for line in lines:
            self.io.say(line)

    def _say(self, text: str) -> None:
        self._lines.append(text)

    # ---- operations ------------------------------------------------------------------------------------------
    def _start(self, kind: str, timeout: float, call: Callable, arg: Any) -> None:
        self._next_op += 1
        op = _Op(self._next_op, kind, self.io.now() + timeout)
        self.op = op
        call(arg, lambda result, _id=op.id: self.queue.put(_Event("result", op=_id, payload=result)))

    def _cancel_op(self) -> None:
        if self.op is not None and self.op.kind != "ground":
            self.io.cancel_arm()
        self.op = None
        self.answer_deadline = None

    def _ground(self, expression: str, candidates: List[int]) -> None:
        j = self.job
        j.expression = expression
        j.candidates = [c for c in candidates if c not in j.excluded]
        self._start("ground", self.cfg.ground_timeout_s, self.io.ground,
                    GroundQuery(j.scene, expression, j.boxes, list(j.candidates), list(j.excluded)))

    def _box(self, idx: int) -> List[float]:
        boxes = self.job.boxes or []
        if not 0 <= idx < len(boxes):
            raise InputError(f"the grounding answer has no box {idx}")
        return [float(v) for v in boxes[idx]]

    def _remaining(self) -> List[int]:
        j = self.job
        return [c for c in j.candidates if c != j.question_idx and c not in j.excluded]

    # ---- guards ------------------------------------------------------------------------------------------------
    def grounding_object(self) -> bool:
        return self.job is not None and self.job.phase == "object"

    def has_reference(self) -> bool:
        return self.job is not None and self.job.task.action == "pick_and_put"

    def others_left(self) -> bool:
        return self.job is not None and bool(self._remaining())

    def may_ask_again(self) -> bool:
        return self.job is not None and self.job.reasks < self.cfg.max_reasks

    # ---- actions (names from state_machine.TABLE; True = take the rule's transition) -------------------------------
    def ignore(self) -> bool:
        log.info("ignored in %s", self.state)
        return True

    def start_task(self) -> bool:
        t: Task = self._input
        if t.relation == "next_to":
            t = Task(t.action, t.obj, self.cfg.next_to_relation, t.ref)
        if t.action == "put" and not self.holding:
            self._say("I am not holding anything. Tell me what to pick up first.")
            return False
        if t.action != "put" and self.holding:
            self._say(f"I am already holding {self.holding}. Tell me where to put it.")
            return False
        try:
            scene = self.io.snapshot()
        except InputError as e:
            self._say(f"Sorry, I cannot see the table: {e}.")
            return False
        self._cancel_op()
        phase = "reference" if t.action == "put" else "object"
        base = t.ref if phase == "reference" else t.obj
        self.job = _Job(t, phase, scene, base)
        self._ground(base, [])
        return True

    def suggest_command(self) -> bool:
        e = self._input.expression
        self._say(f"What should I do with {e}? You can say, for example: pick up {e}.")
        return True

    def nothing_asked(self) -> bool:
        self._say("I have not asked anything. Tell me what to do, for example: pick up the red cup.")
        return True

    def cancel_task(self) -> bool:
        busy = self.job is not None or self.op is not None
        self._cancel_op()
        self.job = None
        self._say("OK, I stopped." if busy else "OK.")
        return True

    def reset_dialogue(self) -> bool:
        self._cancel_op()
        self.job = None
        self._say("OK, let's start over. What should I do?")
        return True

    def clarify_command(self) -> bool:
        if isinstance(self._input, Unknown) and self._input.kind == "unknown":
            self._say(f"Sorry, I did not understand \"{self._input.text}\". You can say, for example: "
                      "pick up the red cup, or put it on the plate.")
        else:
            self._say("I did not hear anything. What should I do?")
        return True

    def say_busy(self) -> bool:
        j = self.job
        what = f"picking up {j.chosen}" if self.state == "picking" else f"putting {self.holding or 'it'} down"
        self._say(f"I am busy {what}. Say stop to cancel.")
        return True

    def say_still_looking(self) -> bool:
        self._say("One moment, I am still looking. Say stop to cancel.")
        return True

    def ask(self) -> bool:
        r: GroundAnswer = self._result
        j = self.job
        j.boxes = [list(b) for b in r.boxes] or j.boxes
        j.candidates = [c for c in r.candidate_idxs if c not in j.excluded]
        j.question_idx = r.question_idx if r.question_idx in j.candidates else j.candidates[0]
        j.question = r.question or "Do you mean this one?"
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
        self._say(f"Sorry, please say yes or no, or tell me which one, for example: the one on the left. "
                  f"{self.job.question}")
        return True

    def ask_again(self) -> bool:
        self.job.reasks += 1
        self.answer_deadline = self.io.now() + self.cfg.answer_timeout_s
        self._say(f"Sorry, I did not hear you. {self.job.question}")
        return True

    def give_up_silent(self) -> bool:
        self._cancel_op()
        self.job = None
        self._say("I did not hear an answer, so I stopped. Tell me again when you are ready.")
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
        j = self.job
        self._cancel_op()
        j.excluded.append(j.question_idx)
        self._ground(merge_correction(j.base, self._input.expression), [])
        return True

    def refine(self) -> bool:
        j = self.job
        self._cancel_op()
        self._ground(merge_correction(j.base, self._input.expression), [])
        return True

    def out_of_candidates(self) -> bool:
        self._cancel_op()
        self._say(f"Then I cannot tell which one you mean by {self.job.base}. Please describe it differently.")
        self.job = None
        return True

    def _chosen_idx(self) -> int:
        if isinstance(self._result, GroundAnswer) and self.state == "grounding":
            r: GroundAnswer = self._result
            self.job.boxes = [list(b) for b in r.boxes] or self.job.boxes
            self.job.chosen = self.job.expression
            return r.referred_idx
        self.job.chosen = _described(self.job.question, self.job.expression)
        return self.job.question_idx

    def start_pick(self) -> bool:
        j = self.job
        idx = self._chosen_idx()
        box = self._box(idx)
        self._cancel_op()
        self._start("pick", self.cfg.pick_timeout_s, self.io.pick, ArmTarget(j.scene, box))
        self._say(f"OK, picking up {j.chosen}.")
        return True

    def start_put(self) -> bool:
        j = self.job
        idx = self._chosen_idx()
        box = self._box(idx)
        self._cancel_op()
        rel = j.task.relation
        self._start("put", self.cfg.put_timeout_s, self.io.put, ArmTarget(j.scene, box, rel))
        self._say(f"OK, putting {self.holding or 'it'} {_REL_WORDS.get(rel, rel)} {j.chosen}.")
        return True

    def ground_reference(self) -> bool:
        j = self.job
        self.holding = j.chosen
        try:
            scene = self.io.snapshot()
        except InputError as e:
            raise InputError(f"I cannot see the table any more: {e}") from None
        self.job = _Job(j.task, "reference", scene, j.task.ref)
        self._ground(j.task.ref, [])
        self._say(f"I have {self.holding}.")
        return True

    def report_picked(self) -> bool:
        self.holding = self.job.chosen
        if self.job.task.action == "give":
            self._say(f"Here is {self.holding}.")
        else:
            self._say(f"I have {self.holding}. Where should I put it?")
        self.job = None
        return True

    def report_placed(self) -> bool:
        j = self.job
        self._say(f"Done: {self.holding or 'it'} is {_REL_WORDS.get(j.task.relation, j.task.relation)} {j.chosen}.")
        self.holding = ""
        self.job = None
        return True

    def report_not_found(self) -> bool:
        r: GroundAnswer = self._result
        why = f" ({r.message})" if r.message and not r.success else ""
        self._say(f"Sorry, I could not find {self.job.expression}{why}.")
        self.job = None
        return True

    def report_action_failed(self) -> bool:
        r: Outcome = self._result
        verb = "pick up" if self.state == "picking" else "put down"
        what = self.job.chosen if self.state == "picking" else (self.holding or "it")
        if self.state == "picking":
            self.holding = ""
        self._say(f"Sorry, I could not {verb} {what}: {r.message or 'the arm failed'}.")
        self.job = None
        return True
