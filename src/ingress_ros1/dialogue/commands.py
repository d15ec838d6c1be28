"""Turns one utterance into a typed command or answer, so the state machine sees a small set of input kinds."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterable, Optional, Union

from .. import config

RELATIONS = {  # spoken relation -> PutIt relation (robot base frame words); "next to" is a config choice
    "on top of": "on", "onto": "on", "on": "on", "in": "on", "into": "on", "inside": "on",
    "to the left of": "left", "left of": "left", "on the left of": "left",
    "to the right of": "right", "right of": "right", "on the right of": "right",
    "in front of": "front", "before": "front",
    "behind": "behind", "in back of": "behind", "at the back of": "behind",
    "next to": "next_to", "beside": "next_to", "near": "next_to", "by": "next_to",
}
_REL = "|".join(sorted((re.escape(k) for k in RELATIONS), key=len, reverse=True))


def _alt(words: Iterable[str]) -> str:
    return "|".join(re.escape(w) for w in sorted(words, key=lambda w: (-len(w), w)))


_WORDS = config.load("words")["commands"]  # the command words, shared with the grounder (grounding/words.py)
_POLITE = rf"(?:(?:{_alt(_WORDS['polite'])})\s+)*"
_PICK = rf"{_POLITE}(?:{_alt(_WORDS['pick'])})"
_GIVE = rf"{_POLITE}(?:{_alt(_WORDS['give'])})\s+(?:{_alt(_WORDS['recipient'])})?"
_PUT = rf"{_POLITE}(?:{_alt(_WORDS['put'])})"
_LEADING = re.compile(rf"^(?:(?:{_alt(_WORDS['fillers'])})\b[\s,]*)+")
_TRAILING = re.compile(rf"(?:[\s,]+(?:{_alt(_WORDS['trailing'])}))+$")

YES = {"yes", "yeah", "yep", "yup", "yes please", "sure", "correct", "right", "that one", "that's it",
       "that is it", "thats it", "that's right", "that is right", "exactly", "affirmative", "ok", "okay",
       "yes that one", "yes it is", "this one", "uh huh", "indeed", "bingo", "you got it"}
NO = {"no", "nope", "nah", "not that one", "not this one", "wrong", "incorrect", "no it isn't", "no it is not",
      "not that", "no way", "negative", "wrong one", "that's wrong", "that is wrong", "no that's wrong",
      "no not that one", "other one", "the other one"}
_NO_PREFIX = re.compile(r"^(?:no|nope|nah|not that one|not this one|wrong(?: one)?|incorrect|not that)\b[\s,]*"
                        r"(?:i mean\s+)?")
CANCEL = {"stop", "cancel", "halt", "abort", "never mind", "nevermind", "freeze", "stop it", "stop that",
          "cancel that", "forget it", "wait stop"}
START_OVER = {"start over", "reset", "restart", "start again", "begin again", "from the beginning",
              "let's start over", "lets start over"}


@dataclass(frozen=True)
class Task:
    """A command: pick `obj` up (give: hand it over), and/or put the held object `relation` the `ref` object."""
    action: str                   # pick | give | put | pick_and_put
    obj: str = ""                 # expression of the object to pick ("" for put: the held one)
    relation: str = ""            # on | left | right | front | behind | next_to ("" for pick/give)
    ref: str = ""                 # expression of the reference object for put


@dataclass(frozen=True)
class Answer:
    """A reply to a question: yes, no, or a correction (a new description, rejecting the asked object or not)."""
    kind: str                     # yes | no | correction | description
    expression: str = ""          # the new description for correction / description


@dataclass(frozen=True)
class Control:
    """Stop / cancel everything, or start over."""
    kind: str                     # cancel | start_over


@dataclass(frozen=True)
class Unknown:
    """Words the parser cannot place (kind unknown) or nothing at all (kind empty)."""
    kind: str                     # unknown | empty
    text: str = ""


Parsed = Union[Task, Answer, Control, Unknown]


def normalise(text: str) -> str:
    """Lower case, curly quotes straightened, punctuation except apostrophes and commas dropped, spaces squeezed."""
    t = (text or "").lower().replace("\u2019", "'").replace("\u2018", "'")
    t = re.sub(r"[^a-z0-9',\s-]", " ", t)
    t = re.sub(r"\s*,\s*", ", ", t)
    return re.sub(r"\s+", " ", t).strip(" ,")


def _bare(t: str) -> str:
    return re.sub(r"\s+", " ", t.replace(",", " ")).strip()


def _strip_filler(t: str) -> str:
    return _TRAILING.sub("", _LEADING.sub("", t)).strip(" ,")


def _expr(t: str) -> str:
    t = t.strip(" ,")
    return t if re.match(r"^(?:the|a|an|this|that|my|your|some)\b", t) else (f"the {t}" if t else "")


def relation_of(words: str) -> str:
    """The PutIt relation for spoken relation words ("left of" -> "left"), "" when unknown."""
    return RELATIONS.get(words.strip(), "")


def parse(text: str) -> Parsed:
    """Parse one utterance; never raises (anything unplaceable is Unknown)."""
    t = normalise(text)
    if not t:
        return Unknown("empty", "")
    core = _strip_filler(t)
    bare = _bare(core)
    if not bare:
        return Unknown("empty", "")
    if bare in CANCEL or re.match(r"^(?:stop|cancel|abort|halt)\b", bare):
        return Control("cancel")
    if bare in START_OVER:
        return Control("start_over")
    if bare in YES or re.match(r"^yes\b(?:\s*(?:please|it is|that one|that's it|correct|exactly))?$", bare):
        return Answer("yes")
    if bare in NO:
        return Answer("no")
    task = _task(core)
    if task is not None:
        return task
    m = _NO_PREFIX.match(core)
    if m and core[m.end():].strip(" ,"):
        rest = core[m.end():].strip(" ,")
        rest = re.sub(r"^(?:it's|it is|its|i want|i meant|i mean|i said)\s+", "", rest)
        return Answer("correction", _expr(rest))
    m = re.match(r"^(?:i mean|i meant|i want|i said|it's|it is|i'd like)\s+(.+)$", bare)
    if m:
        return Answer("description", _expr(m.group(1)))
    if re.match(r"^(?:the|that|this)\b.*\b(?:one|ones|thing|object)\b", bare) or _looks_like_object(bare):
        return Answer("description", _expr(bare))
    return Unknown("unknown", t)


_OBJECT_WORDS = re.compile(
    r"\b(?:cup|mug|bottle|can|bowl|ball|box|block|cube|plate|banana|apple|orange|toy|duck|bear|book|phone|glass|"
    r"jar|tin|tray|lego|domino|brick|pen|remote|marker|spoon|fork|knife|sponge|fruit|object|thing|one)s?\b")


def _looks_like_object(bare: str) -> bool:
    """A bare noun phrase such as "the blue one" or "red cup" (a description given as an answer)."""
    return bool(re.match(r"^(?:the|a|an)\b", bare) or (len(bare.split()) <= 6 and _OBJECT_WORDS.search(bare)))


def _task(core: str) -> Optional[Task]:
    s = _bare(core)
    m = re.match(rf"^{_PICK}\s+(?P<obj>.+?)(?:\s+up)?(?:\s+and\s+(?:then\s+)?{_PUT}\s+(?:it\s+)?(?:down\s+)?"
                 rf"(?P<rel>{_REL})\s+(?P<ref>.+))?$", s)
    if m and m.group("obj") not in ("it", "up", "") and not m.group("obj").startswith("up "):
        if m.group("rel"):
            return Task("pick_and_put", _expr(m.group("obj")), relation_of(m.group("rel")), _expr(m.group("ref")))
        return Task("pick", _expr(m.group("obj")))
    m = re.match(rf"^(?:{_alt(_WORDS['pick'])})\s+up\s+(?P<obj>.+)$", s)
    if m:
        return Task("pick", _expr(m.group("obj")))
    m = re.match(rf"^{_GIVE}\s*(?P<obj>.+?)(?:\s+to me)?$", s)
    if m and m.group("obj") not in ("it", "me"):
        return Task("give", _expr(m.group("obj")))
    m = re.match(rf"^{_PUT}\s+(?P<obj>.+?)\s+(?:down\s+)?(?P<rel>{_REL})\s+(?P<ref>.+)$", s)
    if m:
        obj = m.group("obj")
        rel, ref = relation_of(m.group("rel")), _expr(m.group("ref"))
        if obj in ("it", "it down", "that", "this", "that down", "this down"):
            return Task("put", "", rel, ref)
        return Task("pick_and_put", _expr(re.sub(r"\s+down$", "", obj)), rel, ref)
    return None


_RELATION_START = re.compile(r"\b(?:on|in|at|to|left|right|next|near|beside|behind|under|above|below|close|"
                             r"closest|nearest|that|which|with|from|between|by|of)\b")


def head_noun(expression: str) -> str:
    """The noun of an expression's first noun phrase ("the red cup left of the bowl" -> "cup"), "" if none."""
    words = _bare(normalise(expression)).split()
    head = []
    for w in words:
        if _RELATION_START.fullmatch(w) and head:
            break
        head.append(w)
    head = [w for w in head if w not in ("the", "a", "an", "this", "that")]
    return head[-1] if head and head[-1] not in ("one", "ones", "thing", "object") else ""


def merge_correction(original: str, correction: str) -> str:
    """Put the original object noun into a correction: ("the red cup", "the one on the left") -> "the cup on the
    left"."""
    noun = head_noun(original)
    if noun and re.search(r"\bone\b", correction):
        return re.sub(r"\bone\b", noun, correction, count=1)
    return correction
