"""What the robot is sure of about each region, so that a question says only what is true of the asked object: the
colour its S-LSTM caption names, the category that caption names where the network is sure of it (else only the class,
"the red toy", or no category at all, "the red object"), and the printed label where sure; and which regions a
description may fit. Sureness is a noun-substitution posterior: the caption's noun (label) swapped for every category's
(brand's) and each variant's total S-LSTM loss on the region, softmaxed. On val crops the greedy caption names the right
category of 88 %; of those whose posterior is >= 0.8, 98 %."""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

from ..corpus.attributes import CLASS_NOUNS, CLASSES, COLOUR_WORDS, NOUNS
from ..world.catalog import BRANDS
from .calibration import softmax
from .referent_phrase import tokenize
from .user_noun import head_noun

_COLOUR = {w: c for c, ws in COLOUR_WORDS.items() for w in ws}
CATEGORIES = list(NOUNS)
_CLASS_OF = {c: k for k, members in CLASSES.items() for c in members}
_CATEGORY_NOUNS = {w for pairs in NOUNS.values() for pair in pairs for w in pair}
_DENIALS = {"not", "no", "without", "other", "except", "but", "non"}  # words after which a colour may be denied
_CLASS_WORDS = {tuple(w.split()): k for k, pairs in CLASS_NOUNS.items() for pair in pairs for w in pair}


@dataclass(frozen=True)
class Belief:
    """A region as the robot is sure of it, or a description of one (then None = not said)."""
    colour: Optional[str] = None    # colour name; None: not known (not said)
    category: Optional[str] = None  # category when sure of it
    klass: Optional[str] = None     # its class (fruit, toy, container) when sure of that much
    label: Optional[str] = None     # printed label word; "": sure it has none; None: not sure (not said)
    maybe: Optional[Tuple[str, ...]] = None  # where not sure of the category: those it may be (None: any)

    def noun(self) -> str:
        """The plainest noun for what is known: the category's (one that is not also the colour word: "the orange
        tangerine"), the class's, or "object"."""
        if self.category:
            return next(sg for sg, _ in NOUNS[self.category] if self.colour not in sg.split())
        if self.klass and self.colour and f"{self.colour} {self.klass}" in _CATEGORY_NOUNS:
            return CLASS_NOUNS[self.klass][-1][0]  # "the orange fruit" names the orange: "the orange piece of fruit"
        return self.klass or "object"

    def text(self) -> str:
        """"the <colour> <label> <noun>" of what is said ("the red zesty box", "the green toy", "the blue object")."""
        return " ".join(["the"] + [w for w in (self.colour, self.label) if w] + [self.noun()])

    def says_something(self) -> bool:
        """Whether the description names anything beyond "the object"."""
        return bool(self.colour or self.category or self.klass or self.label)


def believe(slstm, feats, captions: Sequence[str], min_share: float, maybe_share: float,
            labels: bool = True) -> List[Belief]:
    """Each region's Belief from its caption (feats: (N, F) region features): its category (label) is kept where the
    posterior share of the caption's noun (brand) is >= `min_share`, the class where the class's summed share is, and
    the categories it may be where their share is >= `maybe_share`. Each caption's words before the swapped one are run
    once, then every variant's rest, all regions in one batched S-LSTM pass. Without `labels` a label the caption
    names is not weighed: the belief says nothing of it (None)."""
    slots, prefixes, conts, which, spans = [], [], [], [], []  # a slot: one word of one caption, swapped
    for r, cap in enumerate(captions):
        w = tokenize(cap)
        noun, lab = head_noun(w), next((k for k, x in enumerate(w) if x in BRANDS), None)
        cat_rows = lab_rows = None
        if noun is not None and noun[2] is not None:
            s, e, _ = noun
            cat_rows = (len(conts), noun[2])
            _slot(slots, prefixes, conts, which, r, w[:s], [NOUNS[c][0][0].split() + w[e:] for c in CATEGORIES])
        if lab is not None and labels:
            lab_rows = (len(conts), w[lab])
            _slot(slots, prefixes, conts, which, r, w[:lab], [[b] + w[lab + 1:] for b in BRANDS])
        spans.append((_colour_of(w), cat_rows, lab_rows, lab is not None))
    # the words before the swapped one are the same in all its variants: their loss cancels in the share
    loss = slstm.continuation_losses(feats[slots], prefixes, conts, which).numpy() if conts else np.zeros(0)
    out = []
    for colour, cat_rows, lab_rows, named in spans:
        category = klass = maybe = None
        # a caption silent on a label: the region has none (the networks name 98 % of val labels); one naming no
        # object at all says nothing of it either
        label = "" if cat_rows and not named else None
        if cat_rows:
            p = softmax(-loss[cat_rows[0]:cat_rows[0] + len(CATEGORIES)], 1.0)
            said = cat_rows[1]
            if p[CATEGORIES.index(said)] >= min_share:
                category, klass = said, _CLASS_OF.get(said)
            else:
                klass = next((k for k, m in CLASSES.items()
                              if sum(p[CATEGORIES.index(c)] for c in m) >= min_share), None)
                maybe = tuple(c for c, v in zip(CATEGORIES, p) if v >= maybe_share) or None
        if lab_rows:
            p = softmax(-loss[lab_rows[0]:lab_rows[0] + len(BRANDS)], 1.0)
            label = lab_rows[1] if p[list(BRANDS).index(lab_rows[1])] >= min_share else None
        out.append(Belief(colour, category, klass, label, maybe))
    return out


def _colour_of(words: Sequence[str]) -> Optional[str]:
    """The colour name of the first colour word (a caption's colour, as a Belief holds it)."""
    return next((_COLOUR[x] for x in words if x in _COLOUR), None)


def colour_clash(desc: Belief, caption: str) -> bool:
    """Whether a region captioned `caption` has a colour other than the one `desc` names: then no belief about it
    can fit `desc` (may_fit), and none needs computing."""
    said = _colour_of(tokenize(caption))
    return bool(desc.colour and said and said != desc.colour)


def _slot(slots, prefixes, conts, which, region: int, before: List[str], variants: List[List[str]]) -> None:
    """One swapped word of region's caption: the words before it, and each variant's words from it to the end."""
    which += [len(slots)] * len(variants)
    slots.append(region)
    prefixes.append(" ".join(before))
    conts += [" ".join(v) for v in variants]


def may_fit(desc: Belief, b: Belief) -> bool:
    """Whether a region the robot believes `b` of could be what `desc` describes (not known = could be)."""
    if desc.colour and b.colour and desc.colour != b.colour:
        return False
    if desc.label and b.label is not None and b.label != desc.label:
        return False
    if b.category:
        return desc.category == b.category if desc.category else (not desc.klass or _CLASS_OF.get(b.category) ==
                                                                   desc.klass)
    maybe = set(CATEGORIES if b.maybe is None else b.maybe) & set(CLASSES.get(b.klass, CATEGORIES))
    if desc.category:
        return desc.category in maybe
    return not desc.klass or bool(maybe & set(CLASSES[desc.klass]))


def surely_fits(desc: Belief, b: Belief) -> bool:
    """Whether the robot is sure that a region believed `b` fits every attribute `desc` names."""
    return ((not desc.colour or b.colour == desc.colour) and (not desc.label or b.label == desc.label) and
            (not desc.category or b.category == desc.category) and
            (not desc.klass or desc.category or _CLASS_OF.get(b.category, b.klass) == desc.klass))


def with_user_noun(b: Belief, category: Optional[str]) -> Belief:
    """The asked object's belief with the user's category where the robot is not sure of its own and the user's fits
    what it is sure of (its class, the categories it may be): the user named the object they mean."""
    if category is None or b.category or (b.klass and _CLASS_OF.get(category) != b.klass) or \
            (b.maybe is not None and category not in b.maybe):
        return b
    return Belief(b.colour, category, _CLASS_OF.get(category), b.label)  # (sure now: no other category it may be)


def described(words: Sequence[str]) -> Belief:
    """What a noun phrase's words say of its object, as a description: its head noun's category (or class), a colour
    word outside that noun, a label word. Words it cannot read say nothing here, so the description is never more
    specific than the phrase; a phrase that denies or excepts something ("the cup that is not red") says nothing at
    all. (A colour given to a part, "the cup with the red lid", is read as the object's.)"""
    if set(words) & _DENIALS:
        return Belief()
    noun = head_noun(words)
    s, e, cat = noun if noun else (len(words), len(words), None)
    klass = _CLASS_OF.get(cat) if cat else _CLASS_WORDS.get(tuple(words[s:e]))
    colour = next((_COLOUR[w] for w in list(words[:s]) + list(words[e:]) if w in _COLOUR), None)
    label = next((w for w in words if w in BRANDS), None)
    return Belief(colour, cat, klass, label)


def sure_single(words: Sequence[str], beliefs: Sequence[Belief], top: int, allowed: Sequence[int]) -> bool:
    """Whether the robot is sure that what the noun phrase `words` says (described) fits region `top` and may fit no
    other of `allowed`: then it singles the object out, however close the networks' losses on the others are."""
    desc = described(words)
    return desc.says_something() and surely_fits(desc, beliefs[top]) and \
        not any(may_fit(desc, beliefs[k]) for k in allowed if k != top)


def words_agree(words: Sequence[str], b: Belief) -> str:
    """"sure" where the robot is sure that all the noun phrase `words` says (described) fits a region believed `b`,
    "contradicted" where it is sure that something said does not ("the blue plate" of a region it is sure is a
    bowl), "" where the phrase says nothing it reads, or the robot is not sure either way."""
    desc = described(words)
    if not desc.says_something():
        return ""
    return "sure" if surely_fits(desc, b) else "contradicted" if not may_fit(desc, b) else ""


def variants(b: Belief) -> List[Belief]:
    """Descriptions of a region believed `b`, fullest first, each saying something: all it is sure of, without the
    label, without the colour, the noun alone."""
    label = b.label or None
    out = [Belief(b.colour, b.category, b.klass, label), Belief(b.colour, b.category, b.klass),
           Belief(None, b.category, b.klass, label), Belief(None, b.category, b.klass)]
    return [d for d in dict.fromkeys(out) if d.says_something()]
