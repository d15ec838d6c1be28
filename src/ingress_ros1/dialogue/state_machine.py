"""The dialogue state machine as one table: every state's handling of every input kind, built into a pytransitions
Machine. A rule's action runs first and may return False to keep the state (e.g. "I am not holding anything")."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

from transitions import Machine

STATES = ["idle", "grounding", "asking", "waiting_for_answer", "picking", "placing", "done", "error"]
USER_KINDS = ["command", "description", "yes", "no", "correction", "cancel", "start_over", "unknown", "empty"]
SYSTEM_KINDS = ["ground_unique", "ground_ambiguous", "ground_failed", "action_succeeded", "action_failed", "silence"]
KINDS = USER_KINDS + SYSTEM_KINDS
RESTING = ("idle", "done", "error")  # states that wait for a new command


@dataclass(frozen=True)
class Rule:
    """Run `action`; then go to `dest` (None: stay, an internal transition). `when` names a guard; the first rule
    of a cell whose guard holds is used."""
    action: str
    dest: Optional[str] = None
    when: Optional[str] = None


Cell = Tuple[Rule, ...]


def _resting() -> Dict[str, Cell]:
    return {
        "command": (Rule("start_task", "grounding"),),
        "description": (Rule("suggest_command"),),
        "yes": (Rule("nothing_asked"),), "no": (Rule("nothing_asked"),), "correction": (Rule("nothing_asked"),),
        "cancel": (Rule("cancel_task", "idle"),),
        "start_over": (Rule("reset_dialogue", "idle"),),
        "unknown": (Rule("clarify_command"),), "empty": (Rule("clarify_command"),),
        "ground_unique": (Rule("ignore"),), "ground_ambiguous": (Rule("ignore"),), "ground_failed": (Rule("ignore"),),
        "action_succeeded": (Rule("ignore"),), "action_failed": (Rule("ignore"),), "silence": (Rule("ignore"),),
    }


def _busy(acting: bool) -> Dict[str, Cell]:
    wait = "say_busy" if acting else "say_still_looking"
    cells = {k: (Rule(wait),) for k in ("description", "yes", "no", "correction", "unknown", "empty")}
    cells.update({
        "command": (Rule(wait),) if acting else (Rule("start_task", "grounding"),),
        "cancel": (Rule("cancel_task", "idle"),),
        "start_over": (Rule("reset_dialogue", "idle"),),
        "ground_unique": (Rule("ignore"),), "ground_ambiguous": (Rule("ignore"),), "ground_failed": (Rule("ignore"),),
        "action_succeeded": (Rule("ignore"),), "action_failed": (Rule("ignore"),), "silence": (Rule("ignore"),),
    })
    return cells


def _questioning(pointing: bool) -> Dict[str, Cell]:
    cells = {
        "command": (Rule("start_task", "grounding"),),
        "description": (Rule("refine", "grounding"),),
        "yes": (Rule("start_pick", "picking", when="grounding_object"), Rule("start_put", "placing")),
        "no": (Rule("reject", "grounding", when="others_left"), Rule("out_of_candidates", "error")),
        "correction": (Rule("reject_and_refine", "grounding", when="others_left"),
                       Rule("refine_among_all", "grounding")),
        "cancel": (Rule("cancel_task", "idle"),),
        "start_over": (Rule("reset_dialogue", "idle"),),
        "unknown": (Rule("clarify_answer"),), "empty": (Rule("clarify_answer"),),
        "ground_unique": (Rule("ignore"),), "ground_ambiguous": (Rule("ignore"),), "ground_failed": (Rule("ignore"),),
    }
    if pointing:  # the question is out and the arm is pointing; its end (either way) starts the answer timer
        cells.update({"action_succeeded": (Rule("start_waiting", "waiting_for_answer"),),
                      "action_failed": (Rule("start_waiting", "waiting_for_answer"),),
                      "silence": (Rule("ignore"),)})
    else:
        cells.update({"action_succeeded": (Rule("ignore"),), "action_failed": (Rule("ignore"),),
                      "silence": (Rule("ask_again", when="may_ask_again"), Rule("give_up_silent", "idle"))})
    return cells


def _grounding() -> Dict[str, Cell]:
    cells = _busy(acting=False)
    cells.update({
        "ground_unique": (Rule("start_pick", "picking", when="grounding_object"), Rule("start_put", "placing")),
        "ground_ambiguous": (Rule("ask", "asking"),),
        "ground_failed": (Rule("report_not_found", "error"),),
    })
    return cells


def _acting(placing: bool) -> Dict[str, Cell]:
    cells = _busy(acting=True)
    if placing:
        cells["action_succeeded"] = (Rule("report_placed", "done"),)
    else:
        cells["action_succeeded"] = (Rule("ground_reference", "grounding", when="has_reference"),
                                     Rule("report_picked", "done"))
    cells["action_failed"] = (Rule("report_action_failed", "error"),)
    return cells


TABLE: Dict[str, Dict[str, Cell]] = {
    "idle": _resting(), "done": _resting(), "error": _resting(),
    "grounding": _grounding(),
    "asking": _questioning(pointing=True), "waiting_for_answer": _questioning(pointing=False),
    "picking": _acting(placing=False), "placing": _acting(placing=True),
}


def actions() -> List[str]:
    """Every action name the table uses (the manager defines a method for each)."""
    return sorted({r.action for cells in TABLE.values() for cell in cells.values() for r in cell})


def guards() -> List[str]:
    """Every guard name the table uses."""
    return sorted({r.when for cells in TABLE.values() for cell in cells.values() for r in cell if r.when})


def build(model, initial: str = "idle") -> Machine:
    """A Machine on `model` with one trigger per input kind; model has a method per action and per guard.

    Triggers return True when a rule ran (pytransitions' own return value)."""
    m = Machine(model=model, states=STATES, initial=initial, auto_transitions=False, ignore_invalid_triggers=False,
                send_event=False)
    for state, cells in TABLE.items():
        for kind, cell in cells.items():
            earlier: List[str] = []  # a later rule applies only when no earlier rule's guard held
            for rule in cell:
                conds = ([rule.when] if rule.when else []) + [rule.action]
                m.add_transition(kind, state, rule.dest, conditions=conds, unless=list(earlier))
                if rule.when:
                    earlier.append(rule.when)
    return m


def mermaid(states: Sequence[str] = STATES) -> str:
    """A mermaid stateDiagram of the table's state changes (stays are listed in the table, not drawn)."""
    lines = ["stateDiagram-v2", "    [*] --> idle"]
    edges: Dict[Tuple[str, str], List[str]] = {}
    for state in states:
        for kind, cell in TABLE[state].items():
            for rule in cell:
                if rule.dest and rule.dest != state:
                    label = kind + (f" [{rule.when}]" if rule.when else "")
                    edges.setdefault((state, rule.dest), []).append(label)
    for (src, dst), labels in edges.items():
        lines.append(f"    {src} --> {dst}: {', '.join(labels)}")
    return "\n".join(lines)


def markdown_table() -> str:
    """The whole table as markdown: one row per state, one column per input kind ("action -> dest")."""
    head = "| state | " + " | ".join(KINDS) + " |"
    rows = [head, "|" + "---|" * (len(KINDS) + 1)]
    for state in STATES:
        cells = []
        for kind in KINDS:
            cells.append("<br>".join(
                (f"[{r.when}] " if r.when else "") + r.action + (f" &rarr; {r.dest}" if r.dest else "")
                for r in TABLE[state][kind]))
        rows.append(f"| **{state}** | " + " | ".join(cells) + " |")
    return "\n".join(rows)
