"""Settings of config/words.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple


@dataclass(frozen=True)
class Commands:
    """commands: command words before (and after) a description, dropped by the grounder and the dialogue."""
    fillers: Tuple[str, ...]  # said before all else ("hey robot")
    polite: Tuple[str, ...]  # said before the verb of a command
    pick: Tuple[str, ...]  # verbs of a pick command ("grab the cup")
    give: Tuple[str, ...]  # verbs of a give command ("hand me the cup")
    put: Tuple[str, ...]  # verbs of a put command (kept: a put names two objects)
    recipient: Tuple[str, ...]  # who gets it, after a pick or give verb ("get me", "hand me")
    want: Tuple[str, ...]  # wanting or pointing ("i want", "point at")
    trailing: Tuple[str, ...]  # politeness after a command
    particles: Tuple[str, ...]  # after the object of a pick or give ("pick the cup up"): dropped


@dataclass(frozen=True)
class Wordnet:
    """wordnet: how an unknown word is matched to a known one through WordNet."""
    max_up: int  # hypernym steps climbed from an unknown word's sense to a known word (WordNet edges)
    down_cost: int  # cost of a hyponym step down ("saucer" -> flatware -> "plate"); up steps cost 1
    max_cost: int  # a known word further than this from every sense of an unknown word is no match
    noun_domains: Tuple[str, ...]  # noun senses used (WordNet synsets)
    colour_adjectives: Tuple[str, ...]  # WordNet's colour-adjective heads
    vague: Tuple[str, ...]  # words that are never targets
    function_words: Tuple[str, ...]  # words that say nothing of an object


@dataclass(frozen=True)
class WordsSettings:
    """config/words.yaml: words the networks were not taught; read by the grounder and the command parser."""
    commands: Commands
    wordnet: Wordnet


SCHEMA = WordsSettings
