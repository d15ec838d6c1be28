"""config/alexa/interaction_model.json agrees with the bridge's config, and what each intent publishes parses."""
import json
from pathlib import Path

from ingress_ros1 import config
from ingress_ros1.dialogue.commands import Answer, Task, parse

ROOT = Path(__file__).resolve().parents[2]


def _model():
    return json.loads((ROOT / "config/alexa/interaction_model.json").read_text())["interactionModel"]["languageModel"]


def test_custom_intents_match_the_config_and_use_one_free_text_slot():
    cfg = config.load("dialogue")["bridge"]
    custom = [i for i in _model()["intents"] if not i["name"].startswith("AMAZON.")]
    assert {i["name"] for i in custom} == set(cfg["intents"])
    for i in custom:
        assert i["slots"] == [{"name": cfg["slot"], "type": "AMAZON.SearchQuery"}]
        for s in i["samples"]:
            assert "{%s}" % cfg["slot"] in s and s.strip() != "{%s}" % cfg["slot"], s  # SearchQuery needs a carrier


def test_what_the_intents_publish_parses_as_meant():
    prefix = config.load("dialogue")["bridge"]["intents"]
    said = lambda intent, value: parse(f"{prefix[intent]} {value}".strip())
    assert said("PickIntent", "the red cup") == Task("pick", "the red cup")
    assert said("GiveIntent", "the banana") == Task("give", "the banana")
    assert said("PutIntent", "it on the plate") == Task("put", "", "on", "the plate")
    assert said("PutIntent", "the mug left of the bowl") == Task("pick_and_put", "the mug", "left", "the bowl")
    assert said("PlaceIntent", "it behind the box") == Task("put", "", "behind", "the box")
    assert said("CorrectionIntent", "the one on the left") == Answer("correction", "the one on the left")
    assert said("DescribeIntent", "blue one") == Answer("description", "the blue one")
    assert said("CommandIntent", "pick up the cup and put it next to the bottle") == \
        Task("pick_and_put", "the cup", "next_to", "the bottle")
