"""Words the networks were not taught. Command words before the description are dropped ("can you get me the cup"
-> "the cup"), and each unknown word is replaced by the nearest word the networks know of the same part of speech in
WordNet ("saucer" -> "plate", "maroon" -> "red", "pear" -> "fruit"); words that map to nothing are left out and named,
and a phrase left with nothing that describes an object is refused, so "the saucer" is never grounded as "the"."""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Dict, FrozenSet, Iterable, List, Optional, Sequence, Tuple

from ..corpus.attributes import COLOUR_WORDS
from ..errors import InputError
from ..models.vocab import tokenize

POSSESSIVE = "'s"
SYNSET_MEMO = 4096  # synset-keyed memos (lemma counts, domains): each entry keeps a ~2 kB WordNet synset alive


class UnknownWordsError(InputError):
    """A phrase of the expression is left with nothing that describes an object once its unknown words are out."""

    def __init__(self, words: Sequence[str], message: str):
        super().__init__(message)
        self.words = list(words)


@dataclass
class WordsUsed:
    """The expression the networks read and how it was made from the one given."""
    text: str                                             # what the networks read (the input itself when unchanged)
    mapped: Dict[str, str] = field(default_factory=dict)  # unknown word(s) -> the known word(s) used instead
    unknown: List[str] = field(default_factory=list)      # unknown words that map to nothing, left out


def _phrases(items: Iterable[str]) -> List[Tuple[str, ...]]:
    """Phrases as token tuples, longest first (so "pick up" is tried before "pick")."""
    return sorted({tuple(tokenize(p)) for p in items if tokenize(p)}, key=lambda p: (-len(p), p))


def _match(toks: Sequence[str], i: int, phrases: Sequence[Tuple[str, ...]]) -> int:
    """Length of the first phrase found at toks[i:], 0 if none."""
    return next((len(p) for p in phrases if tuple(toks[i:i + len(p)]) == p), 0)


_COMMAND_KEYS = ("fillers", "polite", "want", "pick", "give", "recipient", "trailing", "particles")


@lru_cache(maxsize=8)
def _command_phrases(lists: Tuple[Tuple[str, ...], ...]):
    """(lead, verbs, recipient, tail) phrase lists of the command-word lists (in _COMMAND_KEYS order), tokenized
    once per configuration instead of on every request."""
    fillers, polite, want, pick, give, recipient, trailing, particles = lists
    return (_phrases(fillers + polite + want), _phrases(pick + give), _phrases(recipient),
            _phrases(trailing + particles))


def strip_commands(text: str, cfg: Dict) -> str:
    """The description without the command words before it ("please hand me the red cup" -> "the red cup") and the
    particles and thanks after it; `text` itself when there are none. Raises InputError when nothing is left."""
    toks = tokenize(text)
    lead, verbs, recipient, tail = _command_phrases(tuple(tuple(cfg[k]) for k in _COMMAND_KEYS))
    i, verb_seen = 0, False
    while i < len(toks):
        n = _match(toks, i, lead)
        if not n and not verb_seen:
            n = _match(toks, i, verbs)
            if n:
                verb_seen = True
                n += _match(toks, i + n, recipient)
        if not n:
            break
        i += n
    j = len(toks)
    while j > i:
        n = next((len(p) for p in tail if len(p) <= j - i and tuple(toks[j - len(p):j]) == p), 0)
        if not n:
            break
        j -= n
    if i == 0 and j == len(toks):
        return text
    if i >= j:
        raise InputError(f"'{text[:60]}' asks for something but names no object")
    return " ".join(toks[i:j])


class WordMapper:
    """Maps an expression's unknown words to the nearest known ones (WordNet, loaded once; each word memoised)."""

    def __init__(self, known: Iterable[str], cfg: Dict, stop_words: Sequence[str]):
        from nltk.corpus import wordnet as wn
        self.wn, self.cfg = wn, cfg
        self.known: FrozenSet[str] = frozenset(known)
        self.stops = frozenset(stop_words)
        self.function = frozenset(cfg["function_words"])
        self.domains = frozenset(wn.synset(n) for n in cfg["noun_domains"])
        vague = set(cfg["vague"])
        # every WordNet sense of a known word -> the known words that have it ("plates" has plate.n.04's sense too)
        self.index: Dict[object, List[str]] = {}
        # the colour names the networks were taught: a shade maps to one of these ("maroon" -> "red")
        self.colour_words = frozenset(w for names in COLOUR_WORDS.values() for w in names) & self.known
        for w in sorted(self.known):
            if "'" in w or w in vague or w in self.function:
                continue
            nouns = [s for s in wn.synsets(w, "n") if self._in_domain(s)]
            colour = bool(nouns) and self._under(nouns[0], "color.n.01")
            for s in wn.synsets(w):
                if s.pos() == "n" and (w in self.stops or not self._in_domain(s) or
                                       colour and not self._under(s, "color.n.01")):
                    continue  # relation words ("back") never stand for an object, a colour first ("green") for a colour
                self.index.setdefault(s, []).append(w)

    def apply(self, text: str) -> WordsUsed:
        """The expression with unknown words mapped (`text` itself when every word is known); raises
        UnknownWordsError when a phrase ("the saucerz", a landmark's "the xyzzy") has nothing left."""
        toks = tokenize(text)
        if all(t in self.known for t in toks):
            return WordsUsed(text)
        units = self._units(toks)
        out: List[List[str]] = []
        used = WordsUsed("")
        for k, (a, b) in enumerate(units):
            span = toks[a:b]
            if b - a == 1 and span[0] in self.known:
                out.append(span)
                continue
            nxt = toks[b] if b < len(toks) else None
            head = nxt is None or nxt in self.stops or nxt in self.function or span[-1].endswith(POSSESSIVE)
            got = self._map(tuple(span), head)
            if got is None:
                used.unknown.append(" ".join(span))
                out.append([])
            else:
                used.mapped[" ".join(span)] = got
                out.append(got.split())
        self._check(text, toks, units, out, used.unknown)
        used.text = " ".join(w for ws in out for w in ws)
        return used

    def _units(self, toks: Sequence[str]) -> List[Tuple[int, int]]:
        """Token spans to map as one: a WordNet compound holding an unknown word ("tennis ball", "tea kettle"),
        else single tokens."""
        units, i = [], 0
        while i < len(toks):
            n = next((n for n in (3, 2) if i + n <= len(toks) and any(t not in self.known for t in toks[i:i + n])
                      and self._senses("_".join(toks[i:i + n]), "n")), 1)
            units.append((i, i + n))
            i += n
        return units

    def _check(self, text, toks, units, out, unknown) -> None:
        """Refuses when a phrase between relation words lost an unknown word and has nothing descriptive left."""
        if not unknown:
            return
        phrases: List[Tuple[bool, List[str]]] = [(False, [])]
        for (a, b), ws in zip(units, out):
            if b - a == 1 and toks[a] in self.stops:
                phrases.append((False, []))
                continue
            lost = not ws
            phrases[-1] = (phrases[-1][0] or lost, phrases[-1][1] + ws)
        if any(lost and all(w in self.function for w in ws) for lost, ws in phrases) or not any(out):
            names = ", ".join(f"'{w}'" for w in unknown)
            raise UnknownWordsError(unknown, f"{names}: not known to the grounding networks and no known word is near "
                                             f"in WordNet, so nothing else in '{text[:60]}' says which object")

    def _map(self, span: Tuple[str, ...], head: bool) -> Optional[str]:
        """The known word(s) for an unknown span, keeping a possessive and the plural or comparative form."""
        word = "_".join(span)
        poss = word.endswith(POSSESSIVE)
        base = word[: -len(POSSESSIVE)] if poss else word
        got = self._nearest(base, head)
        if got is None:
            return None
        if poss and got + POSSESSIVE in self.known:
            return got + POSSESSIVE
        return got

    @lru_cache(maxsize=8192)
    def _nearest(self, word: str, head: bool) -> Optional[str]:
        """Senses in order of use (a head noun's noun senses first, a modifier's adjective and colour senses first);
        the first sense that reaches a known word within max_cost decides, and of its known words the one inflected
        like `word` ("saucers" -> "plates", "tiniest" -> "smallest")."""
        for s in self._ordered(word, head):
            forms = self._from_sense(s)
            if forms:
                pos = "a" if s.pos() == "s" else s.pos()
                inflected = (self.wn.morphy(word, pos) or word) != word
                return min(forms, key=lambda w: (((self.wn.morphy(w, pos) or w) != w) != inflected, len(w), w))
        return None

    def _ordered(self, word: str, head: bool) -> List[object]:
        nouns = self._senses(word, "n")
        colours = [s for s in nouns if self._under(s, "color.n.01")]
        adjs = self._senses(word, "a")
        rest = self._senses(word, "v") + self._senses(word, "r")
        if head:
            return nouns + adjs + rest
        return adjs + colours + [s for s in nouns if s not in colours] + rest

    def _senses(self, word: str, pos: str) -> List[object]:
        ss = self.wn.synsets(word, pos)
        if pos == "a":
            ss = [s for s in ss if s.pos() in "as"]  # satellites come with adjectives
        if pos == "n":
            ss = [s for s in ss if self._in_domain(s)]
        return ss

    def _from_sense(self, s) -> List[str]:
        """The known words nearest to sense `s`: up its hypernyms at cost 1 a step, then at most one step down to a
        sibling at down_cost ("saucer" -> flatware -> "plate"); an adjective only to the head adjective it is similar
        to ("tiny" -> "small"). A colour sense maps to colour names only, through its hypernyms or else the first
        colour its definition names (WordNet gives colour adjectives one common head: "lilac: of a pale purple
        color"). Ties: a known word the sense's definition names ("basin: a bowl-shaped vessel" -> "bowl"), then the
        more used sense (SemCor counts: "flagon" -> "bottle", not "bath")."""
        max_up, down_cost, max_cost = int(self.cfg["max_up"]), float(self.cfg["down_cost"]), float(self.cfg["max_cost"])
        adjective = s.pos() in "as"
        colour = self._is_colour(s)
        gloss = tokenize(s.definition())
        found: List[Tuple[float, int, bool, int, str, List[str]]] = []

        def add(cost: float, down: int, t) -> None:
            words = [w for w in self.index.get(t, ()) if not colour or w in self.colour_words]
            if words:
                found.append((cost, down, not set(gloss) & set(words), -self._count(t), t.name(), words))
        up = (lambda x: x.similar_tos()) if adjective else (lambda x: x.hypernyms() + x.instance_hypernyms())
        frontier, seen = [s], {s}
        for k in range(min(max_up, 1 if adjective else max_up) + 1):
            for a in frontier:
                add(k, 0, a)
                if k >= 1 and k + down_cost <= max_cost and not adjective:
                    for h in a.hyponyms() + a.instance_hyponyms():
                        if h not in seen:
                            add(k + down_cost, 1, h)
            if any(f[1] == 0 for f in found):
                break  # a known hypernym: anything further up costs more
            frontier = sorted({b for a in frontier for b in up(a) if b not in seen}, key=lambda x: x.name())
            seen.update(frontier)
        if found:
            return min(found, key=lambda f: f[:5])[5]
        if colour:
            named = [i for i, w in enumerate(gloss) if w in self.colour_words]
            if named:  # "yellow-green": the last of the first run of colour names
                i = named[0]
                while i + 1 < len(gloss) and gloss[i + 1] in self.colour_words:
                    i += 1
                return [gloss[i]]
        return []

    @lru_cache(maxsize=SYNSET_MEMO)
    def _count(self, s) -> int:
        return sum(lemma.count() for lemma in s.lemmas())

    def _is_colour(self, s) -> bool:
        if s.pos() in "as":
            return any(h.name() in self.cfg["colour_adjectives"] for h in s.similar_tos())
        return s.pos() == "n" and self._under(s, "color.n.01")

    @lru_cache(maxsize=SYNSET_MEMO)
    def _in_domain(self, s) -> bool:
        return s.pos() != "n" or any(self._under(s, d.name()) for d in self.domains)

    @lru_cache(maxsize=SYNSET_MEMO)
    def _under(self, s, root: str) -> bool:
        r = self.wn.synset(root)
        return s == r or r in s.closure(lambda x: x.hypernyms() + x.instance_hypernyms())
