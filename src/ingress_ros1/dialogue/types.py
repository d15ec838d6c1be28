"""What the dialogue manager exchanges with the outside world (grounding queries and answers, arm targets and
outcomes, the injected callables) and its settings; plain dataclasses, no ROS."""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Callable, List, Optional

from .commands import Task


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
    question_words: str = ""      # the asked object's words in the question ("" when it names none)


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
    """What the manager reads of config/dialogue.yaml's `manager` section (meanings and units there); no values
    here, so that the YAML is the one place they live."""
    answer_timeout_s: float
    max_reasks: int
    ground_timeout_s: float
    point_timeout_s: float
    pick_timeout_s: float
    put_timeout_s: float
    next_to_relation: str

    @classmethod
    def from_config(cls, d: dict) -> "Settings":
        """From a `manager` section already checked by config.load (its other keys belong to the node)."""
        return cls(**{k: d[k] for k in cls.__dataclass_fields__})

    @classmethod
    def shipped(cls, **overrides) -> "Settings":
        """The shipped config/dialogue.yaml values, with `overrides` (tests)."""
        from .. import config
        return cls.from_config({**config.load("dialogue")["manager"], **overrides})


@dataclass
class Event:
    """One input of the manager's queue."""
    kind: str                    # utterance | result | tick
    text: str = ""
    op: int = 0
    payload: Any = None


@dataclass
class Op:
    """The one ground or arm operation in flight; its result is dropped unless its id is still current."""
    id: int
    kind: str                    # ground | point | pick | put
    deadline: float


@dataclass
class Job:
    """The task being worked on and where its current phase (the object, then the reference object) stands."""
    task: Task
    phase: str                   # object | reference
    scene: Any = None
    base: str = ""               # the command's expression for this phase
    expression: str = ""         # the one grounded last (after corrections)
    boxes: Optional[List[List[float]]] = None
    candidates: List[int] = field(default_factory=list)
    excluded: List[int] = field(default_factory=list)
    question: str = ""
    question_words: str = ""     # the asked object's words in the question ("" when it names none)
    question_idx: int = -1
    chosen: str = ""             # words for the chosen object
    reasks: int = 0
