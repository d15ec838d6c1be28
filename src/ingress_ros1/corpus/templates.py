"""Turns a Meaning into a noun-phrase expression with synonyms and paraphrase templates; reports which template."""
from __future__ import annotations

from typing import Callable, Dict, List, Sequence, Tuple

import numpy as np

from .attributes import COLOUR_WORDS, COMPARATIVE, SIZE_WORDS, SUPERLATIVE, Desc, nouns, shape_words
from .uniqueness import Meaning

NUMBERS = {2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight"}
LABEL_POST = ("labelled {L}", "labeled {L}", "with the {L} label", "that says {L}", "with {L} written on it",
              "with {L} printed on it", "of the {L} brand", "branded {L}", "with the word {L} on it",
              "with the {L} logo", "with the text {L}", "reading {L}", "marked {L}", "with {L} on the label",
              "that reads {L}", "with the {L} branding")
FINITE = ("sits", "stands", "rests", "is placed", "is located", "is positioned", "is set")
UNPAINTED = ("apple", "orange", "banana", "fruit", "teddy bear")  # nobody paints fruit or a teddy
PARTICIPLES = ("sitting", "standing", "placed", "located", "resting", "positioned", "set", "kept")


class Phrase:
    """Words for one description, drawn once per expression so all templates agree (noun, plural, adjectives, label)."""

    def __init__(self, desc: Desc, rng: np.random.Generator, kin: int = 0, shape_p: float = 0.2):
        self.desc = desc
        pair = nouns(desc.category)
        self.noun, self.plural = pair[rng.integers(len(pair))]
        self.colour = None if desc.colour is None else _pick(rng, COLOUR_WORDS[desc.colour])
        graded = COMPARATIVE if kin == 2 else SUPERLATIVE  # "the bigger mug" of two, "the biggest mug" of three
        words = graded if rng.random() < 0.5 else SIZE_WORDS
        self.size = None if desc.size is None else _pick(rng, words[desc.size])
        sw = shape_words(desc.category) if desc.category else ()
        self.verb = _pick(rng, PARTICIPLES)
        self.finite = _pick(rng, FINITE)
        self.shape = _pick(rng, sw) if sw and rng.random() < shape_p else None
        self.label = desc.label
        self.label_pre = desc.label is not None and rng.random() < 0.35
        self.label_post = _pick(rng, LABEL_POST).format(L=desc.label) if desc.label else None

    def adjs(self, colour: bool = True) -> List[str]:
        out = [w for w in (self.size, self.shape, self.colour if colour else None) if w]
        return out + ([self.label] if self.label_pre else [])

    def post(self) -> List[str]:
        return [self.label_post] if self.label and not self.label_pre else []

    def n(self) -> str:
        """Adjectives + noun + label phrase, without a determiner."""
        return " ".join(self.adjs() + [self.noun] + self.post())

    def np(self) -> str:
        return "the " + self.n()


def _pick(rng: np.random.Generator, seq: Sequence[str]) -> str:
    return seq[rng.integers(len(seq))]


CLAIMS_ONE = ("self:only",)  # templates that say the description fits one object


# ---- self-referential templates: (id, applicable(phrase), render(phrase)) -------------------------
def _pred(p: Phrase) -> str:
    parts = [w for w in (p.size, p.colour) if w]
    return " and ".join(parts)


SELF: List[Tuple[str, Callable[[Phrase], bool], Callable[[Phrase], str]]] = [
    ("self:the", lambda p: True, lambda p: p.np()),
    ("self:bare", lambda p: True, lambda p: p.n()),
    ("self:that", lambda p: True, lambda p: "that " + p.n()),
    ("self:this", lambda p: True, lambda p: "this " + p.n()),
    ("self:there", lambda p: True, lambda p: p.np() + (" over there" if len(p.noun) % 2 else " here")),
    ("self:only", lambda p: not p.size, lambda p: "the only " + p.n() + ("" if len(p.noun) % 2 else " on the table")),
    ("self:painted", lambda p: bool(p.colour) and p.desc.category not in UNPAINTED, lambda p: " ".join(
        ["the"] + p.adjs(colour=False) + [p.noun] + p.post() + ["painted", p.colour])),
    ("self:whose", lambda p: bool(p.colour) and not p.label, lambda p: " ".join(
        ["the"] + p.adjs(colour=False) + [p.noun, "whose", "colour" if len(p.noun) % 2 else "color", "is", p.colour])),
    ("self:on_table", lambda p: True, lambda p: f"{p.np()} {'' if len(p.noun) % 3 else p.verb + ' '}on the table"),
    ("self:that_is", lambda p: bool(p.size or p.colour), lambda p: " ".join(
        ["the", p.noun] + ([f"with the {p.label} label"] if p.label else []) + ["that is", _pred(p)])),
    ("self:which_is", lambda p: bool(p.size or p.colour), lambda p: " ".join(
        ["the"] + ([p.label] if p.label else []) + [p.noun, "which is", _pred(p)])),
    ("self:coloured", lambda p: bool(p.colour), lambda p: " ".join(
        ["the"] + p.adjs(colour=False) + [p.colour, "coloured" if len(p.noun) % 2 else "colored", p.noun] + p.post())),
    ("self:in_colour", lambda p: bool(p.colour), lambda p: " ".join(
        ["the"] + p.adjs(colour=False) + [p.noun] + p.post() + ["in", p.colour])),
    ("self:of_colour", lambda p: bool(p.colour) and not p.label, lambda p: " ".join(
        ["the"] + p.adjs(colour=False) + [p.noun, "that is", p.colour,
                                          "in colour" if len(p.noun) % 2 else "in color"])),
    ("self:label_post", lambda p: bool(p.label), lambda p: " ".join(
        ["the"] + [w for w in (p.size, p.shape, p.colour) if w] + [p.noun, p.label_post])),
    ("self:label_pre", lambda p: bool(p.label), lambda p: " ".join(
        ["the"] + [w for w in (p.size, p.colour) if w] + [p.label, "brand" if len(p.noun) % 2 else "branded", p.noun])),
]

# ---- relational templates: {t} = target NP, {l}/{l2} = landmark NPs, {n} = target words without "the" ----------------
_REL: Dict[str, Tuple[str, ...]] = {
    "left_of": ("{t} to the left of {l}", "{t} left of {l}", "{t} on the left of {l}", "{t} that is to the left of {l}",
                "{t} {v} to the left of {l}", "{t} on the left hand side of {l}", "{t} on {ls} left",
                "{t} that {f} to the left of {l}", "{t} on the left side of {l}"),
    "right_of": ("{t} to the right of {l}", "{t} right of {l}", "{t} on the right of {l}",
                 "{t} that is to the right of {l}",
                 "{t} {v} to the right of {l}", "{t} on the right hand side of {l}", "{t} on {ls} right",
                 "{t} that {f} to the right of {l}", "{t} on the right side of {l}"),
    "in_front_of": ("{t} in front of {l}", "{t} that is in front of {l}", "{t} {v} in front of {l}",
                    "{t} closer to the camera than {l}", "{t} nearer to the viewer than {l}",
                    "{t} between the camera and {l}", "{t} on the near side of {l}", "{t} that {f} in front of {l}"),
    "behind": ("{t} behind {l}", "{t} that is behind {l}", "{t} in back of {l}", "{t} {v} behind {l}", "{t} beyond {l}",
               "{t} further back than {l}", "{t} farther from the camera than {l}",
               "{t} on the far side of {l}", "{t} further away than {l}", "{t} that {f} behind {l}"),
    "near": ("{t} next to {l}", "{t} beside {l}", "{t} near {l}", "{t} by {l}", "{t} close to {l}",
             "{t} that is next to {l}",
             "{t} {v} next to {l}", "{t} adjacent to {l}", "{t} alongside {l}", "{t} {v} beside {l}",
             "{t} neighbouring {l}", "{t} close by {l}", "{t} in the vicinity of {l}", "{t} near to {l}",
             "{t} that {f} next to {l}"),
    "between": ("{t} between {l} and {l2}", "{t} in between {l} and {l2}", "{t} that is between {l} and {l2}",
                "{t} {v} between {l} and {l2}", "{t} in the gap between {l} and {l2}",
                "{t} flanked by {l} and {l2}", "{t} in the space between {l} and {l2}",
                "{t} sandwiched between {l} and {l2}", "{t} with {l} on one side and {l2} on the other"),
    "closest_to": ("{t} closest to {l}", "{t} nearest to {l}", "{t} nearest {l}", "{t} that is closest to {l}",
                   "{t} which is nearest to {l}",
                   "{t} at the smallest distance from {l}",
                   "{t} nearest to where {l} is"),
    "farthest_from": ("{t} farthest from {l}", "{t} furthest from {l}", "{t} farthest away from {l}",
                      "{t} that is furthest from {l}", "{t} most distant from {l}",
                      "{t} at the greatest distance from {l}"),
    "leftmost": ("the leftmost {n}", "the {n} on the far left", "the {n} furthest to the left", "the {n} farthest left",
                 "the {n} on the left side of the table",
                 "the first {n} from the left", "the {n} on the extreme left", "the {n} at the left end",
                 "the {n} closest to the left edge of the table", "the {n} all the way on the left"),
    "rightmost": ("the rightmost {n}", "the {n} on the far right", "the {n} furthest to the right",
                  "the {n} farthest right", "the {n} on the right side of the table",
                  "the first {n} from the right", "the {n} on the extreme right", "the {n} at the right end",
                  "the {n} closest to the right edge of the table", "the {n} all the way on the right"),
    "frontmost": ("the closest {n}", "the nearest {n}", "the frontmost {n}", "the {n} closest to the camera",
                  "the {n} nearest to the camera", "the {n} at the front of the table",
                  "the {n} closest to the viewer", "the {n} nearest the front",
                  "the {n} at the near end of the table", "the {n} in the foreground"),
    "backmost": ("the farthest {n}", "the furthest {n}", "the {n} at the back", "the {n} farthest from the camera",
                 "the {n} furthest away", "the rearmost {n}", "the {n} at the far end of the table",
                 "the {n} at the very back", "the most distant {n}", "the {n} in the rear",
                 "the {n} at the back of the table", "the {n} furthest back", "the {n} in the background"),
    "middle": ("the middle {n}", "the {n} in the middle", "the {n} in the center", "the {n} in the centre",
               "the central {n}",
               "the {n} {v} in the middle", "the {n} in the very middle", "the {n} at the centre of the group"),
    "second_left": ("the second {n} from the left", "the {n} second from the left", "the second {n} from left",
                    "counting from the left, the second {n}",
                    "the {n} that is second from the left"),
    "second_right": ("the second {n} from the right", "the {n} second from the right", "the second {n} from right",
                     "counting from the right, the second {n}",
                     "the {n} that is second from the right"),
    "third_left": ("the third {n} from the left", "the {n} third from the left",
                   "counting from the left, the third {n}"),
    "third_right": ("the third {n} from the right", "the {n} third from the right",
                    "counting from the right, the third {n}"),
    "fourth_left": ("the fourth {n} from the left", "the {n} fourth from the left"),
    "fourth_right": ("the fourth {n} from the right", "the {n} fourth from the right"),
}
# Extra wordings that only fit when the target's kind has exactly two members, or k >= 2 members
# ({k} = number, {ns} = plural).
_PAIR: Dict[str, Tuple[str, ...]] = {
    "leftmost": ("the left {n}", "the {n} on the left", "the left one of the two {ns}"),
    "rightmost": ("the right {n}", "the {n} on the right", "the right one of the two {ns}"),
    "frontmost": ("the front {n}", "the nearer of the two {ns}", "the {n} in front"),
    "backmost": ("the back {n}", "the farther of the two {ns}", "the {n} in the back"),
}
_COUNTED: Dict[str, Tuple[str, ...]] = {
    "leftmost": ("the leftmost of the {k} {ns}", "the leftmost among the {k} {ns}",
                 "of all the {ns}, the one on the left"),
    "rightmost": ("the rightmost of the {k} {ns}", "the rightmost among the {k} {ns}",
                  "of all the {ns}, the one on the right"),
    "frontmost": ("the closest of the {k} {ns}",), "backmost": ("the farthest of the {k} {ns}",),
    "middle": ("the middle one of the {k} {ns}", "the {n} between the other {ns}"),
    "second_left": ("the second of the {k} {ns} from the left",),
    "second_right": ("the second of the {k} {ns} from the right",),
}


def _plural_phrase(p: Phrase) -> str:
    return " ".join(p.adjs() + [p.plural] + p.post())


def relational_choices(relation: str, pool: int) -> List[Tuple[str, str]]:
    """(template id, pattern) pairs usable for `relation` when the target's description fits `pool` objects."""
    out = [(f"{relation}:{i}", s) for i, s in enumerate(_REL[relation])]
    if pool == 2:
        out += [(f"{relation}:pair{i}", s) for i, s in enumerate(_PAIR.get(relation, ()))]
    if pool >= 2 and pool in NUMBERS:
        out += [(f"{relation}:count{i}", s) for i, s in enumerate(_COUNTED.get(relation, ()))]
    return out


def render(meaning: Meaning, rng: np.random.Generator, pool: int = 1, kin: int = 0,
           unique: bool = True) -> Tuple[str, str]:
    """(expression, template id); `pool` = objects fitting the target's description, `kin` = objects of its category;
    unique=False (an expression that fits several objects) leaves out wordings that claim one ("the only cup")."""
    p = Phrase(meaning.target, rng, kin)
    if meaning.relation is None:
        usable = [(tid, f) for tid, ok, f in SELF if ok(p) and (unique or tid not in CLAIMS_ONE)]
        tid, f = usable[rng.integers(len(usable))]
        return _tidy(f(p)), tid
    tid, pattern = _pick_pair(rng, relational_choices(meaning.relation, pool))
    lms = [Phrase(d, rng).np() for d in meaning.landmarks] + ["", ""]
    text = pattern.format(t=p.np(), n=p.n(), l=lms[0], l2=lms[1], k=NUMBERS.get(pool, ""), ns=_plural_phrase(p),
                          v=p.verb, f=p.finite, ls=lms[0] + "'s")
    return _tidy(text), tid


def _pick_pair(rng: np.random.Generator, seq: List[Tuple[str, str]]) -> Tuple[str, str]:
    return seq[rng.integers(len(seq))]


def _tidy(text: str) -> str:
    return " ".join(text.split())
