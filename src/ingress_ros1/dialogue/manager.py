"""The dialogue manager: feeds parsed utterances and ground/arm results into the state machine and does each
rule's action (actions.TableActions) through injected callables (say, ground, point, pick, put), so it runs and
tests without ROS."""
from __future__ import annotations

import logging
import queue
from typing import Any, Callable, List, Optional

from ..errors import InputError
from . import phrases, state_machine
from .actions import TableActions
from .commands import Parsed, Task, Unknown, parse
from .types import DialogueIO, Event, GroundAnswer, GroundQuery, Job, Op, Outcome, Settings

log = logging.getLogger("ingress.dialogue")


class DialogueManager(TableActions):
    """One dialogue at a time; post() from any thread, pump() (or run()) on one thread."""

    def __init__(self, io: DialogueIO, settings: Optional[Settings] = None):
        self.io, self.cfg = io, settings or Settings.shipped()
        self.queue: "queue.Queue[Event]" = queue.Queue()
        self.job: Optional[Job] = None
        self.holding = ""                 # words for the object in the hand ("" = empty hand)
        self.op: Optional[Op] = None
        self.answer_deadline: Optional[float] = None
        self._next_op = 0
        self._input: Parsed = Unknown("empty")
        self._result: Any = None
        self._lines: List[str] = []
        self.machine = state_machine.build(self)
        self.history: List[str] = ["idle"]

    # ---- feeding -------------------------------------------------------------------------------------------
    def post_utterance(self, text: str) -> None:
        self.queue.put(Event("utterance", text=text))

    def tick(self) -> None:
        self.queue.put(Event("tick"))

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
                self._handle(Event("tick"))

    # ---- dispatch ------------------------------------------------------------------------------------------
    def _handle(self, ev: Event) -> None:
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
                msg = phrases.took_too_long(op.kind)
                self._handle(Event("result", op=op.id, payload=GroundAnswer(False, msg) if op.kind == "ground"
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
            self._lines.append(phrases.went_wrong(e))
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
        op = Op(self._next_op, kind, self.io.now() + timeout)
        self.op = op
        call(arg, lambda result, _id=op.id: self.queue.put(Event("result", op=_id, payload=result)))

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
            raise InputError(phrases.no_box(idx))
        return [float(v) for v in boxes[idx]]

    def _remaining(self) -> List[int]:
        j = self.job
        return [c for c in j.candidates if c != j.question_idx and c not in j.excluded]
