"""A question keeps the user's name for the object: when the user's own phrase names a category ("the jam jar") and
a generated description of the asked object names another ("the brown zesty box"), the description's noun becomes
the user's ("the brown zesty jam jar"). The category is the networks' least reliable attribute (the S-LSTM's greedy
caption names the right category of 84 % of val crops, the right colour of 97 %), and a question that renames the
object the user named is false whenever the user was right about it."""
from __future__ import annotations

from functools import lru_cache
from typing import List, Optional, Sequence, Tuple

from ..corpus.attributes import CLASS_NOUNS, GENERIC_NOUNS, NOUNS
from .referent_phrase import head, tokenize

Match = Tuple[int, int, Optional[str]]  # word span [start, end) of a noun and its category (None: a class noun)


@lru_cache(maxsize=1)
def _lexicon() -> List[Tuple[Tuple[str, ...], Optional[str]]]:
    """(noun words, category) for the categories' nouns, singular and plural, and (words, None) for class and generic
    nouns ("toy", "fruit", "object"), longest first."""
    out = [(tuple(w.split()), cat) for cat, pairs in NOUNS.items() for pair in pairs for w in pair]
    out += [(tuple(w.split()), None) for pairs in CLASS_NOUNS.values() for pair in pairs for w in pair]
    out += [(tuple(w.split()), None) for pair in GENERIC_NOUNS for w in pair]
    return sorted(set(out), key=lambda x: -len(x[0]))


def head_noun(words: Sequence[str]) -> Optional[Match]:
    """The last noun of `words` (a noun phrase: its head), the longest reading at each place; None without one."""
    return _head_noun(tuple(words))


@lru_cache(maxsize=4096)  # the same few captions come back in every request
def _head_noun(words: Tuple[str, ...]) -> Optional[Match]:
    found: Optional[Match] = None
    k = 0
    while k < len(words):
        m = next(((len(n), cat) for n, cat in _lexicon() if tuple(words[k:k + len(n)]) == n), None)
        if m:
            found = (k, k + m[0], m[1])
            k += m[0]
        else:
            k += 1
    return found


def keep(text: str, user_phrase: str, stop_words: Sequence[str]) -> str:
    """`text` with its referent's noun replaced by the one of `user_phrase` where the two name different categories;
    `text` as it is when either names none (or only a class of objects: "the orange toy")."""
    user = tokenize(user_phrase)
    mine = head_noun(user)
    words = tokenize(text)
    ref = tokenize(head(text, stop_words, 2))  # the described object's own words, before any relation
    theirs = head_noun(ref[1:]) if ref[:1] == ["the"] and words[:len(ref)] == ref else None
    if mine is None or theirs is None or mine[2] is None or theirs[2] is None or mine[2] == theirs[2]:
        return text
    start, end = theirs[0] + 1, theirs[1] + 1  # ref[0] is "the"
    return " ".join(words[:start] + user[mine[0]:mine[1]] + words[end:])
