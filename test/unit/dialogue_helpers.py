"""A scripted outside world for the dialogue manager: fake ground/arm calls whose answers the test decides."""
from __future__ import annotations

from typing import Callable, List, Optional

from ingress_ros1.dialogue.manager import DialogueManager
from ingress_ros1.dialogue.types import DialogueIO, GroundAnswer, Outcome, Settings

BOXES = [[10, 10, 50, 60], [100, 10, 150, 60], [200, 10, 250, 60], [300, 10, 350, 60]]


class FakeWorld:
    """Records everything the manager does; ground answers come from `grounder`, arm actions finish on demand."""

    def __init__(self, grounder: Callable[[object], GroundAnswer], auto_arm: Optional[bool] = True):
        self.grounder, self.auto_arm = grounder, auto_arm
        self.t = 0.0
        self.said: List[str] = []
        self.states: List[str] = []
        self.queries: list = []
        self.arm: list = []             # (kind, target)
        self.pending: list = []         # done callbacks of arm actions still running
        self.cancels = 0
        self.io = DialogueIO(say=self.said.append, publish_state=self.states.append, snapshot=lambda: "scene-1",
                             ground=self._ground, point=self._arm("point"), pick=self._arm("pick"),
                             put=self._arm("put"), cancel_arm=self._cancel, now=lambda: self.t)

    def _ground(self, q, done):
        self.queries.append(q)
        done(self.grounder(q))

    def _arm(self, kind):
        def start(target, done):
            self.arm.append((kind, target))
            if self.auto_arm:
                done(Outcome(True, ""))
            else:
                self.pending.append(done)
        return start

    def _cancel(self):
        self.cancels += 1

    def finish_arm(self, success=True, message=""):
        self.pending.pop(0)(Outcome(success, message))


def ambiguous(q, candidates=(0, 1), question_idx=0, words="the red cup on the right"):
    """The two-cup scene: the first call is ambiguous (a question about `words`, as the grounder's template puts
    them), later calls resolve what is left."""
    cands = [c for c in (q.candidate_idxs or candidates) if c not in q.excluded_idxs]
    if len(cands) > 1 and "left" not in q.expression:
        qi = question_idx if question_idx in cands else cands[0]
        asked = words if qi == question_idx else f"box {qi}"
        return GroundAnswer(True, "", cands[0], True, cands, f"Do you mean {asked}?", qi, BOXES, asked)
    if not cands:
        return GroundAnswer(True, "nothing left", -1, False, [], "", -1, BOXES)
    return GroundAnswer(True, "", cands[-1] if "left" in q.expression else cands[0], False, cands[:1], "", -1, BOXES)


def make(grounder=ambiguous, auto_arm=True, **settings):
    w = FakeWorld(grounder, auto_arm)
    m = DialogueManager(w.io, Settings.shipped(**settings))
    return w, m


def say(m, text):
    m.post_utterance(text)
    m.pump()
