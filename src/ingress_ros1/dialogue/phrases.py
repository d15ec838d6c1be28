"""Every sentence the robot says, in one place: the dialogue manager, its ROS node, the demo and the tests build
and recognise the robot's lines from these (the Echo bridge's welcome and help lines are config: bridge)."""
from __future__ import annotations

SORRY = "Sorry"  # every line that reports a failure starts with it (a listener's cue that the task ended badly)

# ---- questions -----------------------------------------------------------------------------------------------
FALLBACK_QUESTION = "Do you mean this one?"  # when the grounding answer has no question of its own
WHERE_TO_PUT = "Where should I put it?"


def clarify_answer(question: str) -> str:
    return f"Sorry, please say yes or no, or tell me which one, for example: the one on the left. {question}"


def ask_again(question: str) -> str:
    return f"Sorry, I did not hear you. {question}"


# ---- commands it cannot start --------------------------------------------------------------------------------
NOT_HOLDING = "I am not holding anything. Tell me what to pick up first."
NOTHING_ASKED = "I have not asked anything. Tell me what to do, for example: pick up the red cup."
NOTHING_HEARD = "I did not hear anything. What should I do?"


def already_holding(what: str) -> str:
    return f"I am already holding {what}. Tell me where to put it."


def cannot_see(why: str) -> str:
    return f"Sorry, I cannot see the table: {why}."


def suggest_command(expression: str) -> str:
    return f"What should I do with {expression}? You can say, for example: pick up {expression}."


def not_understood(text: str) -> str:
    return (f"Sorry, I did not understand \"{text}\". You can say, for example: "
            "pick up the red cup, or put it on the plate.")


# ---- control -------------------------------------------------------------------------------------------------
STOPPED = "OK, I stopped."
OK = "OK."
START_OVER = "OK, let's start over. What should I do?"
STILL_LOOKING = "One moment, I am still looking. Say stop to cancel."
GAVE_UP_SILENT = "I did not hear an answer, so I stopped. Tell me again when you are ready."
RETRYING = "Let me try again."  # the grounding service went away; the node asks once more


def busy_picking(what: str) -> str:
    return f"I am busy picking up {what}. Say stop to cancel."


def busy_putting(what: str) -> str:
    return f"I am busy putting {what} down. Say stop to cancel."


# ---- acting and reporting ------------------------------------------------------------------------------------
IT = "it"  # the held object when its words are unknown
RELATION_WORDS = {"on": "on", "left": "to the left of", "right": "to the right of", "front": "in front of",
                  "behind": "behind"}
PICKING = "OK, picking up "      # + the object's words + "."
PUTTING = "OK, putting "         # + held object, relation, reference + "."
HAVE = "I have "                 # + the object's words + "." (+ WHERE_TO_PUT when the task ends there)
HERE_IS = "Here is "             # + the object's words + "."
PLACED = "Done: "                # + held object, relation, reference + "."


def relation(rel: str) -> str:
    """The spoken words of a PutIt relation ("left" -> "to the left of")."""
    return RELATION_WORDS.get(rel, rel)


def picking(what: str) -> str:
    return f"{PICKING}{what}."


def putting(held: str, rel: str, ref: str) -> str:
    return f"{PUTTING}{held or IT} {relation(rel)} {ref}."


def have(what: str) -> str:
    return f"{HAVE}{what}."


def have_where(what: str) -> str:
    return f"{have(what)} {WHERE_TO_PUT}"


def here_is(what: str) -> str:
    return f"{HERE_IS}{what}."


def placed(held: str, rel: str, ref: str) -> str:
    return f"{PLACED}{held or IT} is {relation(rel)} {ref}."


def out_of_candidates(expression: str) -> str:
    return f"Then I cannot tell which one you mean by {expression}. Please describe it differently."


def not_found(expression: str, why: str = "") -> str:
    return f"Sorry, I could not find {expression}{f' ({why})' if why else ''}."


def pick_failed(what: str, why: str) -> str:
    return f"Sorry, I could not pick up {what}: {why or ARM_FAILED}."


def put_failed(what: str, why: str) -> str:
    return f"Sorry, I could not put down {what or IT}: {why or ARM_FAILED}."


def went_wrong(why: object) -> str:
    return f"Sorry, something went wrong: {why}."


# ---- reasons, spoken after "Sorry, I could not ...:" or "Sorry, something went wrong:" ------------------------
ARM_FAILED = "the arm failed"
IMAGE_TOO_OLD = "the latest camera image is too old"


def no_camera_image(topic: str) -> str:
    return f"no camera image has arrived on {topic}"


def table_out_of_sight(why: object) -> str:
    return f"I cannot see the table any more: {why}"


def no_box(idx: int) -> str:
    return f"the grounding answer has no box {idx}"


def grounding_down(why: object) -> str:
    return f"the grounding service is not available ({why})"


def arm_action_down(kind: str) -> str:
    return f"the arm's {kind} action is not available"


def took_too_long(op: str) -> str:
    return f"{op} took too long"
