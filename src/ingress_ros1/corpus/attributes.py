"""Describable attributes of objects (category nouns and synonyms, colours, relative size, printed label, shape
words)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

from ..world.catalog import CATEGORIES
from .facts import ObjFact

# Singular and plural nouns a speaker may use for each category (first one = the plain name).
NOUNS: Dict[str, Tuple[Tuple[str, str], ...]] = {
    "mug": (("mug", "mugs"), ("coffee mug", "coffee mugs"), ("tea mug", "tea mugs"), ("ceramic mug", "ceramic mugs")),
    "cup": (("cup", "cups"), ("paper cup", "paper cups"), ("plastic cup", "plastic cups"),
            ("drinking cup", "drinking cups"), ("tumbler", "tumblers")),
    "bowl": (("bowl", "bowls"), ("cereal bowl", "cereal bowls"), ("soup bowl", "soup bowls"),
             ("salad bowl", "salad bowls"), ("mixing bowl", "mixing bowls")),
    "plate": (("plate", "plates"), ("dish", "dishes"), ("dinner plate", "dinner plates"),
              ("serving plate", "serving plates")),
    "bottle": (("bottle", "bottles"), ("water bottle", "water bottles"), ("plastic bottle", "plastic bottles"),
               ("flask", "flasks"), ("drink bottle", "drink bottles")),
    "can": (("can", "cans"), ("tin", "tins"), ("soda can", "soda cans"), ("drink can", "drink cans"),
            ("beverage can", "beverage cans"), ("aluminium can", "aluminium cans"),
            ("soft drink can", "soft drink cans")),
    "box": (("box", "boxes"), ("carton", "cartons"), ("cardboard box", "cardboard boxes"), ("package", "packages"),
            ("packet", "packets")),
    "book": (("book", "books"), ("notebook", "notebooks"), ("hardcover book", "hardcover books"),
             ("textbook", "textbooks"), ("paperback", "paperbacks"), ("novel", "novels")),
    "ball": (("ball", "balls"), ("toy ball", "toy balls"), ("rubber ball", "rubber balls"),
             ("bouncy ball", "bouncy balls"), ("play ball", "play balls")),
    "apple": (("apple", "apples"), ("apple fruit", "apples")),
    "orange": (("orange", "oranges"), ("orange fruit", "oranges"), ("tangerine", "tangerines"),
               ("mandarin", "mandarins")),
    "banana": (("banana", "bananas"), ("banana fruit", "bananas")),
    "block": (("block", "blocks"), ("cube", "cubes"), ("toy block", "toy blocks"), ("wooden block", "wooden blocks"),
              ("building block", "building blocks"), ("brick", "bricks"), ("toy cube", "toy cubes")),
    "toy duck": (("toy duck", "toy ducks"), ("rubber duck", "rubber ducks"), ("duck", "ducks"),
                 ("rubber ducky", "rubber duckies"), ("bath duck", "bath ducks")),
    "teddy bear": (("teddy bear", "teddy bears"), ("teddy", "teddies"), ("bear", "bears"),
                   ("stuffed bear", "stuffed bears"),
                   ("plush bear", "plush bears"), ("stuffed animal", "stuffed animals"), ("toy bear", "toy bears"),
                   ("cuddly toy", "cuddly toys")),
    "marker": (("marker", "markers"), ("pen", "pens"), ("marker pen", "marker pens"), ("felt pen", "felt pens"),
               ("felt tip", "felt tips"), ("felt marker", "felt markers")),
    "jar": (("jar", "jars"), ("glass jar", "glass jars"), ("pot", "pots"), ("canister", "canisters"),
            ("storage jar", "storage jars"), ("jam jar", "jam jars")),
}
# Kinds that span categories: "the yellow fruit", "the blue toy", "the red container".
CLASSES: Dict[str, Tuple[str, ...]] = {"fruit": ("apple", "orange", "banana"),
                                       "toy": ("ball", "block", "toy duck", "teddy bear"),
                                       "container": ("jar", "can", "bottle", "box")}
CLASS_NOUNS: Dict[str, Tuple[Tuple[str, str], ...]] = {
    "fruit": (("fruit", "fruits"), ("piece of fruit", "pieces of fruit")), "toy": (("toy", "toys"),),
    "container": (("container", "containers"),)}
# Shape words true of every object of a category, beyond the catalogue's own.
EXTRA_SHAPES: Dict[str, Tuple[str, ...]] = {
    "can": ("cylindrical",), "jar": ("cylindrical",), "cup": ("conical",), "ball": ("spherical",),
    "orange": ("spherical",),
    "box": ("rectangular",), "book": ("rectangular", "thick"), "banana": ("curved", "long"), "marker": ("long", "slim"),
    "teddy bear": ("fluffy", "furry", "soft"), "plate": ("shallow",), "bowl": ("deep",),
    "bottle": ("narrow",)}
GENERIC_NOUNS: Tuple[Tuple[str, str], ...] = (("one", "ones"), ("object", "objects"), ("thing", "things"),
                                              ("item", "items"))
COLOUR_WORDS: Dict[str, Tuple[str, ...]] = {c: (c,) for c in ("red", "green", "blue", "yellow", "orange", "purple",
                                                                "pink", "white", "black", "brown")}
COLOUR_WORDS["grey"] = ("grey", "gray")
COLOUR_WORDS["purple"] = ("purple", "violet")
SIZE_WORDS: Dict[str, Tuple[str, ...]] = {"big": ("big", "large"), "small": ("small", "little")}
COMPARATIVE: Dict[str, Tuple[str, ...]] = {"big": ("bigger", "larger"), "small": ("smaller",)}  # of two
SUPERLATIVE: Dict[str, Tuple[str, ...]] = {"big": ("biggest", "largest"), "small": ("smallest",)}  # of three or more


@dataclass(frozen=True)
class Desc:
    """The self-referential content of a noun phrase: category (None = any: "the red one"), colour, size word, label."""
    category: Optional[str]
    colour: Optional[str] = None
    size: Optional[str] = None  # "big" | "small": relative to the other objects of the same category
    label: Optional[str] = None


def size_word(obj: ObjFact, objs: Sequence[ObjFact]) -> Optional[str]:
    """"big" if strictly the largest of its category in the scene, "small" if strictly the smallest, else None."""
    others = [o.scale for o in objs if o.category == obj.category and o.index != obj.index]
    if not others:
        return None
    if obj.scale > max(others):
        return "big"
    if obj.scale < min(others):
        return "small"
    return None


def matches(desc: Desc, obj: ObjFact, objs: Sequence[ObjFact]) -> bool:
    """Whether `obj` fits every attribute `desc` names."""
    if desc.category in CLASSES:
        if obj.category not in CLASSES[desc.category]:
            return False
    elif desc.category is not None and obj.category != desc.category:
        return False
    if desc.colour is not None and obj.colour != desc.colour:
        return False
    if desc.label is not None and obj.label != desc.label:
        return False
    if desc.size is not None and size_word(obj, objs) != desc.size:
        return False
    return True


def candidates(desc: Desc, objs: Sequence[ObjFact]) -> List[ObjFact]:
    return [o for o in objs if matches(desc, o, objs)]


def true_descs(obj: ObjFact, objs: Sequence[ObjFact]) -> List[Desc]:
    """Every description true of `obj`: its category with any of its attributes, or "one"/a class with colour or
    label."""
    sw = size_word(obj, objs)
    out = []
    for colour in (None, obj.colour):
        for size in (None, sw) if sw else (None,):
            for label in (None, obj.label) if obj.label else (None,):
                out.append(Desc(obj.category, colour, size, label))
                if size is None and (colour or label):
                    out.append(Desc(None, colour, None, label))
                    out += [Desc(k, colour, None, label) for k, members in CLASSES.items() if obj.category in members]
    return out


def shape_words(category: str) -> Tuple[str, ...]:
    if category not in CATEGORIES:
        return ()
    return tuple(CATEGORIES[category].shape_words) + EXTRA_SHAPES.get(category, ())


def nouns(category: Optional[str]) -> Tuple[Tuple[str, str], ...]:
    """(singular, plural) nouns for a category, a class ("fruit") or None (any object)."""
    if category is None:
        return GENERIC_NOUNS
    return CLASS_NOUNS.get(category) or NOUNS[category]


def is_specific(desc: Desc) -> bool:
    """Whether the description names a category (not "the red one" or "the blue toy")."""
    return desc.category in CATEGORIES
