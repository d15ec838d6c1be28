"""Words the networks were not taught: WordNet mapping of unknown words, command words, unknown-word refusals."""
import time

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.dialogue.commands import Task, parse
from ingress_ros1.errors import InputError
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.grounding.types import GroundingRequest
from ingress_ros1.grounding.words import UnknownWordsError, WordMapper, strip_commands
from ingress_ros1.models import checkpoint
from ingress_ros1.world.scene import SceneSpec
from ingress_ros1.world.sim_world import SimWorld

# 50 words no training template uses (each is checked to be outside the networks' vocabulary), with the known words
# that are right for them. Colour and size words are asked as a modifier ("the maroon cup"), the others as the noun.
OOV_SYNONYMS = {
    "saucer": "plate", "platter": "plate", "beaker": "cup", "teacup": "cup", "tankard": "mug", "stein": "mug",
    "carafe": "bottle", "jug": "bottle", "canteen": "bottle|flask", "vial": "bottle|flask", "decanter": "bottle",
    "thermos": "bottle|flask", "basin": "bowl", "crock": "jar|pot", "crate": "box", "parcel": "box|package|packet",
    "hardback": "book", "tome": "book", "booklet": "book", "dictionary": "book", "football": "ball",
    "pear": "fruit", "peach": "fruit", "plum": "fruit", "mango": "fruit", "lemon": "fruit|orange",
    "clementine": "orange|mandarin|tangerine", "plantain": "banana", "pippin": "apple", "doll": "toy",
    "plaything": "toy", "duckling": "duck", "mallard": "duck", "highlighter": "marker|pen", "biro": "pen",
    "ballpoint": "pen",
    "maroon": "red", "crimson": "red", "scarlet": "red", "burgundy": "red", "navy": "blue", "azure": "blue",
    "emerald": "green", "beige": "brown", "ivory": "white", "ebony": "black", "lavender": "purple|violet",
    "tiny": "small|little", "huge": "big|large", "miniature": "small|little",
}
MODIFIERS = {"maroon", "crimson", "scarlet", "burgundy", "navy", "azure", "emerald", "beige", "ivory", "ebony",
             "lavender", "tiny", "huge", "miniature"}


def _mapped(mapper, word):
    """What `word` is read as, asked in its place in a phrase; None when WordNet maps it to nothing."""
    try:
        return mapper.apply(f"the {word} cup" if word in MODIFIERS else f"the {word}").mapped.get(word)
    except UnknownWordsError:
        return None


@pytest.fixture(scope="module")
def known():
    g = config.load("grounding")
    s, _ = checkpoint.load(Grounder._path(g["slstm_model"]), "slstm")
    r, _ = checkpoint.load(Grounder._path(g["rlstm_model"]), "rlstm")
    return set(s.vocab.stoi) | set(r.vocab.stoi)


@pytest.fixture(scope="module")
def mapper(known):
    return WordMapper(known, config.load("words")["wordnet"], config.load("grounding")["referent_phrase"]["stop_words"])


def test_out_of_vocabulary_synonyms_map_to_the_right_known_word(mapper, known):
    assert len(OOV_SYNONYMS) == 50
    right, wrong = 0, {}
    for word, accepted in OOV_SYNONYMS.items():
        assert word not in known, word  # really out of vocabulary: no training expression had it
        got = _mapped(mapper, word)
        if got in accepted.split("|"):
            right += 1
        else:
            wrong[word] = got
    print(f"{right} / {len(OOV_SYNONYMS)} right; wrong: {wrong}")
    assert right >= 0.9 * len(OOV_SYNONYMS), wrong


def test_mapping_keeps_inflections_possessives_and_compounds(mapper):
    assert mapper.apply("the saucers").text == "the plates"
    assert mapper.apply("the saucer's left side").text == "the plate's left side"
    assert mapper.apply("the tiniest cup").text == "the smallest cup"
    assert mapper.apply("the tennis ball").mapped == {"tennis ball": "ball"}
    assert mapper.apply("the crimson saucer on the left").text == "the red plate on the left"


def test_known_expressions_pass_unchanged(mapper):
    text = "The red cup, left of the bowl"
    used = mapper.apply(text)
    assert used.text is text and not used.mapped and not used.unknown


def test_mapping_is_deterministic_and_memoised(mapper, known):
    other = WordMapper(known, config.load("words")["wordnet"],
                       config.load("grounding")["referent_phrase"]["stop_words"])
    assert [_mapped(mapper, w) for w in OOV_SYNONYMS] == [_mapped(other, w) for w in OOV_SYNONYMS]
    hits = mapper._nearest.cache_info().hits
    t0 = time.perf_counter()
    for w in OOV_SYNONYMS:
        _mapped(mapper, w)
    assert mapper._nearest.cache_info().hits >= hits + len(OOV_SYNONYMS)  # every word from the cache the second time
    assert (time.perf_counter() - t0) / len(OOV_SYNONYMS) < 0.005  # a remembered word costs well under a millisecond


@pytest.mark.parametrize("text, words", [("the saucerz", ["saucerz"]), ("xyzzy plugh", ["xyzzy", "plugh"]),
                                         ("the cup left of the xyzzy", ["xyzzy"]),
                                         ("the xyzzy on the left", ["xyzzy"])])
def test_a_phrase_left_with_nothing_is_refused_naming_the_words(mapper, text, words):
    with pytest.raises(UnknownWordsError) as e:
        mapper.apply(text)
    assert e.value.words == words and all(w in str(e.value) for w in words)


def test_unknown_words_beside_a_description_are_left_out_and_named(mapper):
    used = mapper.apply("the red xyzzy")
    assert used.text == "the red" and used.unknown == ["xyzzy"]


@pytest.mark.parametrize("text, left", [
    ("pick up the red cup", "the red cup"), ("grab the bottle", "the bottle"),
    ("hand me the small ball", "the small ball"),
    ("give me the banana", "the banana"), ("I want the blue can", "the blue can"),
    ("can you get me the cup please", "the cup"), ("could you please hand me the mug", "the mug"),
    ("pick the cup up", "the cup"), ("the red cup", "the red cup"), ("the can", "the can"),
])
def test_command_words_are_dropped(text, left):
    assert strip_commands(text, config.load("words")["commands"]) == left


@pytest.mark.parametrize("text", ["pick up", "please hand me", "can you get me please"])
def test_command_words_alone_are_refused(text):
    with pytest.raises(InputError, match="names no object"):
        strip_commands(text, config.load("words")["commands"])


def test_grounder_and_dialogue_read_the_same_command_words():
    cfg = config.load("words")["commands"]
    for verb in cfg["pick"]:
        assert parse(f"{verb} the red cup") == Task("pick", "the red cup"), verb
        assert strip_commands(f"{verb} the red cup", cfg) == "the red cup", verb
    for verb in cfg["give"]:
        assert parse(f"{verb} me the red cup") == Task("give", "the red cup"), verb
        assert strip_commands(f"{verb} me the red cup", cfg) == "the red cup", verb


@pytest.fixture(scope="module")
def demo():
    w = SimWorld(config.load("world"))
    w.load(SceneSpec.from_json(open(config.CONFIG_DIR / "demo_scene.json").read()))
    f = w.render()
    truth = [o for o in w.ground_truth(f) if o.visible_pixels > 0]
    w.close()
    return f, np.array([o.box for o in truth], np.float32), truth


def test_the_grounder_reads_unknown_and_command_words(demo):
    f, boxes, truth = demo
    g = Grounder()
    plate = next(i for i, o in enumerate(truth) if o.category == "plate")
    for text in ("the saucer", "grab the saucer", "can you get me the platter please"):
        r = g.ground(GroundingRequest(f.rgb, text, f.depth, f.K, boxes))
        assert r.referred_idx == plate and not r.is_ambiguous and r.expression_used == "the plate", text
    assert r.words_mapped == {"platter": "plate"}
    r = g.ground(GroundingRequest(f.rgb, "I want the blue cup", f.depth, f.K, boxes))
    assert r.viewpoint == "camera" and r.expression_used == "the blue cup"  # "I" asked; it named no viewpoint
    assert truth[r.referred_idx].colour == "blue"
    with pytest.raises(UnknownWordsError, match="saucerz"):
        g.ground(GroundingRequest(f.rgb, "the saucerz", f.depth, f.K, boxes))
