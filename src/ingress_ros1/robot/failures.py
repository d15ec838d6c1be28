"""Why a robot action failed, as types: exceptions raised while a goal is checked or planned, and the arm's stops
(values an arm returns when it did not play a trajectory to its end). Callers branch on these, never on message text;
the messages are for people."""
from __future__ import annotations

import enum
from dataclasses import dataclass

from ..errors import InputError


class GoalError(InputError):
    """A goal the arm cannot act on (bad box, no depth, NaN point, out of reach); the message says why."""


class TooLarge(GoalError):
    """An object the two-finger hand cannot hold (wider than its opening and too flat for a rim): refused untried."""


class PlanningError(RuntimeError):
    """A path that cannot be timed or that breaks a limit; the message says which and where."""


class OutOfReach(PlanningError):
    """No grasp that can close on the object reaches its pre-grasp (a book lying side-on far out): refused untried."""


class WristFlip(PlanningError):
    """A Cartesian line whose IK jumps to the other wrist branch between two waypoints."""


class LimitExceeded(PlanningError):
    """A timed path whose sampled velocity or acceleration exceeds its limit (toppra overshoots between gridpoints)."""


class BlockedByTable(PlanningError):
    """A path on which a link, the palm or the fingertips would come too near the table."""


class BlockedByObject(PlanningError):
    """A path on which a link would come too near another object seen round the target."""


class Failure(enum.Enum):
    """What kind of failure ended an action (Result.failure) or stopped the arm (Stop.kind)."""
    BAD_GOAL = "bad goal"            # GoalError: nothing was tried
    TOO_LARGE = "too large"          # TooLarge: the hand cannot take the object; nothing was tried
    UNREACHABLE = "unreachable"      # PlanningError: no motion plans; nothing moved
    CANCELLED = "cancelled"          # a cancel stopped the arm
    SHUTTING_DOWN = "shutting down"  # the node is shutting down: the arm was left where it was
    REFUSED = "refused"              # the safety checks refused a trajectory: nothing moved
    BLOCKED = "blocked"              # the arm stopped short of a trajectory's end (something in the way)
    ARM_FAILED = "arm failed"        # the arm's driver reported another failure
    MISSED = "missed"                # the fingers closed on nothing
    SLIPPED = "slipped"              # the object slipped out of the hand on the way to the target


def planning_failure(e: Exception) -> Failure:
    """The Failure kind of an exception raised while checking or planning a goal."""
    if isinstance(e, TooLarge):
        return Failure.TOO_LARGE
    return Failure.BAD_GOAL if isinstance(e, GoalError) else Failure.UNREACHABLE


@dataclass(frozen=True)
class Stop:
    """Why an arm did not play a trajectory to its end: the kind, and the sentence for people."""
    kind: Failure
    message: str

    def __str__(self) -> str:
        return self.message

    @property
    def ends_action(self) -> bool:
        """A cancel or a shutdown: the whole action ends here (other stops may leave a placement standing)."""
        return self.kind in (Failure.CANCELLED, Failure.SHUTTING_DOWN)


CANCELLED = Stop(Failure.CANCELLED, "cancelled")
SHUTTING_DOWN = Stop(Failure.SHUTTING_DOWN, "shutting down")
