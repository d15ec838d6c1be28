"""Reads a description back into a Meaning with the corpus's own words and templates, so that a generated question
("the red cup left of the bowl") can be judged against a scene's ground truth by `uniqueness.resolve`."""
from __future__ import annotations

import re
from functools import lru_cache
from typing import List, Optional, Tuple

from ..world.catalog import BRANDS
from .attributes import (CLASS_NOUNS, COLOUR_WORDS, COMPARATIVE, GENERIC_NOUNS, NOUNS, SIZE_WORDS, SUPERLATIVE, Desc,
                         shape_words)
from .templates import _COUNTED, _PAIR, _REL
from .uniqueness import Meaning

_COLOURS = {w: c for c, ws in COLOUR_WORDS.items() for w in ws}
_SIZES = {w: s for table in (SIZE_WORDS, COMPARATIVE, SUPERLATIVE) for s, ws in table.items() for w in ws}
_FILL = {"the", "a", "this", "that", "one", "on", "table", "over", "there", "here", "coloured", "colored", "in",
         "colour",
         "color", "is", "whose", "which", "painted", "brand", "branded", "labelled", "labeled", "with", "label", "of",
         "printed", "it", "written", "word", "logo", "text", "says", "reads", "reading", "marked", "branding"}


def _nouns() -> List[Tuple[List[str], Optional[str]]]:
    """(noun words, category or class or None) longest first, singular and plural."""
    out = []
    for cat, pairs in list(NOUNS.items()) + list(CLASS_NOUNS.items()) + [(None, GENERIC_NOUNS)]:
        for sg, pl in pairs:
            out += [(sg.split(), cat), (pl.split(), cat)]
    return sorted(out, key=lambda x: -len(x[0]))


_NOUNS = _nouns()


def noun_phrase(text: str) -> Optional[Desc]:
    """A Desc from a noun phrase ("the big red zesty can"), or None without a known noun; shape and filler words
    are ignored, any other word makes it unreadable."""
    words = re.sub(r"[^a-z ]", " ", text.lower()).split()
    # every place a noun is said, so that a word that is both a colour and a noun ("the orange block") is read as the
    # reading that leaves no word unknown
    for noun, cat in _NOUNS:
        for k in (i for i in range(len(words) - len(noun) + 1) if words[i:i + len(noun)] == noun):
            d = _reading(words[:k] + words[k + len(noun):], cat)
            if d is not None:
                return d
    return None


def _reading(rest: List[str], cat: Optional[str]) -> Optional[Desc]:
    """The Desc of a noun of category (or class) `cat` with the other words `rest`, or None if one is not known."""
    colour = next((_COLOURS[w] for w in rest if w in _COLOURS), None)
    size = next((_SIZES[w] for w in rest if w in _SIZES), None)
    label = next((w for w in rest if w in BRANDS), None)
    known = set(_COLOURS) | set(_SIZES) | set(BRANDS) | _FILL | set(shape_words(cat) if cat in NOUNS else ())
    if any(w not in known for w in rest):
        return None
    if cat is None and colour is None and label is None:
        return None  # "the one": says nothing
    return Desc(cat, colour, size, label)


@lru_cache(maxsize=1)
def _patterns() -> List[Tuple[str, "re.Pattern"]]:
    """(relation, compiled pattern) for every relational template, the most literal first."""
    subs = {"t": r"(?P<t>.+?)", "l": r"(?P<l>.+?)", "l2": r"(?P<l2>.+?)", "n": r"(?P<n>.+?)", "ns": r"(?P<ns>.+?)",
            "k": r"\w+", "v": r"\w+", "f": r"(?:is )?\w+", "ls": r"(?P<l>.+?)'s"}
    out = []
    for table in (_REL, _PAIR, _COUNTED):
        for rel, pats in table.items():
            for pat in pats:
                rx = re.sub(r"\\\{(\w+)\\\}", lambda m: subs[m.group(1)], re.escape(pat))
                out.append((len(re.sub(r"\{\w+\}", "", pat)), rel, re.compile(f"^{rx}$")))
    return [(rel, rx) for _, rel, rx in sorted(out, key=lambda x: -x[0])]


def read(text: str) -> Optional[Meaning]:
    """The Meaning of a description, or None when the corpus's words cannot read it."""
    t = " ".join(text.lower().replace("?", " ").split())
    for rel, rx in _patterns():
        m = rx.match(t)
        if not m:
            continue
        g = m.groupdict()
        target = noun_phrase(g.get("t") or g.get("n") or g.get("ns") or "")
        lms = [noun_phrase(g[k]) for k in ("l", "l2") if g.get(k)]
        if target is not None and all(lms):
            return Meaning(target, rel, tuple(lms))
    d = noun_phrase(t)
    return Meaning(d) if d else None
