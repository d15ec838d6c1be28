"""The ask-or-act decision (grounding/decision.py) and its fit on val (evaluation/calibration_fit.py): a bare noun
phrase that fits another object nearly as well is not acted on however sure the networks are, a placed or compared
object is judged by its probability, and calibrate fits the margin and the model from val items."""
import json

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.evaluation import calibration_fit
from ingress_ros1.grounding import decision
from ingress_ros1.grounding.calibration import Calibration

WORDS = config.load("grounding")["decision"]["relation_words"]
ACT = {"weights": {f: 0.0 for f in decision.FEATURES} | {"logit_top": 1.0}, "bias": 0.0, "near_nats": 1.0}


def _raw(expr, cel, own=None, top=0):
    return decision.raw(np.array(cel), own or expr, expr, top, list(range(len(cel))), "plain", False, WORDS)


def test_a_bare_noun_phrase_that_fits_another_object_is_not_acted_on():
    p = np.array([0.97, 0.02, 0.01])
    cups = _raw("the cup", [1.0, 1.1, 4.0])  # the second cup: 0.1 nats per word from the first, 0.3 in all
    assert cups["gaps"][0] == pytest.approx(0.3) and not cups["relation"]
    assert not decision.singles_out(cups, 1.0) and decision.confidence(p, 0, cups, ACT) == 0.0
    assert decision.singles_out(cups, 0.2)  # closer than the fitted margin only
    red = _raw("the red cup", [1.0, 3.0, 4.0])  # its words fit no other object nearly as well
    assert decision.confidence(p, 0, red, ACT) == pytest.approx(1 / (1 + np.exp(-np.log(0.97 / 0.03))))


def test_a_bare_noun_phrase_the_robot_is_sure_fits_only_the_referred_object_is_judged_by_its_probability():
    p = np.array([0.97, 0.02, 0.01])
    cups = _raw("the cup", [1.0, 1.1, 4.0])
    assert decision.doubts_bare(cups)  # the pipeline asks its beliefs
    assert not decision.doubts_bare(cups, {**ACT, "near_nats": 0.2})  # beyond the fitted margin the gap rule acts
    sure = {**cups, "sure_single": True}
    assert decision.singles_out(sure, 1.0) and decision.confidence(p, 0, sure, ACT) > 0.5
    assert not decision.singles_out({**cups, "sure_single": False}, 1.0)
    assert not decision.doubts_bare(_raw("the red cup", [1.0, 9.0, 9.0]))  # no other object fits it closely
    assert not decision.doubts_bare(_raw("the leftmost cup", [1.0, 1.1, 4.0]))  # it places the object


def test_a_placed_or_compared_object_is_judged_by_its_probability():
    p = np.array([0.9, 0.1])
    for expr, own in (("the cup on the left", None), ("the bigger cup", None),
                      ("the cup near the bowl", "the cup")):  # a landmark phrase split off the referent's words
        r = _raw(expr, [1.0, 1.0], own)
        assert r["relation"] and decision.singles_out(r, 5.0), expr
        assert decision.confidence(p, 0, r, ACT) > 0.5
    assert decision.confidence(p, 0, _raw("the cup", [1.0, 1.0]), None) == pytest.approx(0.9)  # a file without it


def test_an_ordered_pick_counts_by_its_own_weights_and_older_files_read_them_as_zero():
    p = np.array([0.6, 0.4])
    r = decision.raw(np.array([1.0, 2.0]), "the biggest cup", "the biggest cup", 0, [0, 1], "plain", False, WORDS,
                     "overrode")
    x = decision.features(p, 0, r)
    at = decision.FEATURES.index("ordered_agreed")
    assert list(x[at:at + 2]) == [0.0, 1.0] and r["ordered"] == "overrode"
    old = {"weights": {f: w for f, w in ACT["weights"].items() if not f.startswith("ordered")}, "bias": 0.0,
           "near_nats": 1.0}  # a calibration file from before the ordered picks
    assert decision.confidence(p, 0, r, old) == pytest.approx(decision.confidence(p, 0, r, ACT))
    doubt = {**ACT, "weights": {**ACT["weights"], "ordered_overrode": -2.0}}
    assert decision.confidence(p, 0, r, doubt) < decision.confidence(p, 0, r, ACT)
    legacy = {k: v for k, v in r.items() if k != "ordered"}  # items collected before the field: none
    assert list(decision.features(p, 0, legacy)[at:at + 2]) == [0.0, 0.0]


def test_the_geometrys_opinion_counts_by_its_own_weights_and_older_items_have_none():
    p = np.array([0.6, 0.4])
    r = decision.raw(np.array([1.0, 2.0]), "the leftmost cup", "the leftmost cup", 0, [0, 1], "relational", False,
                     WORDS, "", "disagreed")
    at = decision.FEATURES.index("spatial_agreed")
    assert list(decision.features(p, 0, r)[at:at + 2]) == [0.0, 1.0]
    doubt = {**ACT, "weights": {**ACT["weights"], "spatial_disagreed": -2.0}}
    assert decision.confidence(p, 0, r, doubt) < decision.confidence(p, 0, r, ACT)
    legacy = {k: v for k, v in r.items() if k != "spatial"}
    assert list(decision.features(p, 0, legacy)[at:at + 2]) == [0.0, 0.0]


def _item(kind, referred, target, p_top, gap, expr="the cup"):
    """A calibrate item (collect's format) over two boxes whose self-stage scores give p_top at temperature 1."""
    s = np.log(p_top / (1 - p_top))
    scores = [s, 0.0] if referred == 0 else [0.0, s]
    cel = [1.0, 1.0 + gap / 3] if referred == 0 else [1.0 + gap / 3, 1.0]
    return {"id": f"{kind}{len(expr)}", "kind": kind, "target": target, "fits": [target], "n": 2, "referred": referred,
            "relevant": [referred], "scores": {"self": scores, "allowed": [0, 1], "group": "self",
                                               "clusters_ambiguous": False, "relational": {},
                                               "decision": decision.raw(np.array(cel), expr, expr, referred, [0, 1],
                                                                        "self", False, WORDS)}}


def test_calibrate_fits_the_margin_and_the_model_on_val_items():
    rng = np.random.default_rng(0)
    items = []
    for _ in range(120):  # unambiguous: right when sure; the other object far from the words
        p = float(rng.uniform(0.5, 0.99))
        items.append(_item("self", 0, 0 if rng.random() < p else 1, p, float(rng.uniform(2.5, 8.0))))
    for _ in range(30):  # ambiguous "the cup": another cup within a nat in all, however sure the pick
        items.append(_item("ambiguous", 0, int(rng.integers(2)), float(rng.uniform(0.5, 0.99)),
                           float(rng.uniform(0.0, 1.0))))
    cal = Calibration(1.0, 1.0, 1.0)
    cal.act = calibration_fit.fit_act(items, cal)
    assert 1.0 <= cal.act["near_nats"] < 2.5  # between the ambiguous items' gaps and the unambiguous ones'
    assert cal.act["weights"]["logit_top"] > 0  # surer picks are righter
    tau = calibration_fit.threshold(items, cal, 0.02)
    f = calibration_fit.figures(items, cal, tau)
    assert f["ambiguous_asked"] == 1.0 and f["wrong_without_asking"] <= 0.02
    assert 0 < f["asked"] < 1


def test_a_calibration_whose_margin_the_beliefs_never_check_is_refused(tmp_path):
    from ingress_ros1.errors import InputError
    f = tmp_path / "calibration.json"
    f.write_text(json.dumps({"t_self": 1, "t_relational": 1, "t_plain": 1, "candidate_share": 0.9,
                             "act": {**ACT, "near_nats": decision.SURE_CHECK_NATS + 1}}))
    with pytest.raises(InputError, match="near_nats 7.0 is above 6.0"):
        Calibration.load(f)


def test_calibrate_fits_on_the_whole_split_unless_told_and_refuses_a_tiny_limit(capsys):
    import argparse
    from ingress_ros1.cli import calibrate
    from ingress_ros1.errors import InputError
    p = argparse.ArgumentParser()
    calibrate.add_parser(p.add_subparsers())
    assert p.parse_args(["calibrate", "--data", "x"]).limit is None
    with pytest.raises(InputError, match="--limit must be at least 20"):
        calibrate.run(p.parse_args(["calibrate", "--data", "x", "--limit", "5"]))


def test_the_words_check_is_two_features_and_items_without_it_read_zero():
    p = np.array([0.8, 0.2])
    r = _raw("the blue cup", [1.0, 3.0])
    at = decision.FEATURES.index("words_sure")
    assert list(decision.features(p, 0, r)[at:at + 2]) == [0.0, 0.0]  # collected before the check
    assert list(decision.features(p, 0, {**r, "words": "sure"})[at:at + 2]) == [1.0, 0.0]
    assert list(decision.features(p, 0, {**r, "words": "contradicted"})[at:at + 2]) == [0.0, 1.0]
    act = {**ACT, "weights": {**ACT["weights"], "words_contradicted": -3.0}}
    assert decision.confidence(p, 0, {**r, "words": "contradicted"}, act) < decision.confidence(p, 0, r, act)


def test_the_words_are_checked_only_where_that_can_change_whether_the_robot_asks():
    act = {**ACT, "weights": {**ACT["weights"], "words_sure": 0.5, "words_contradicted": -3.0}}
    r = _raw("the blue cup", [1.0, 3.0])
    assert decision.words_can_decide(np.array([0.8, 0.2]), 0, r, None, 0.5)  # no model: always (calibrate)
    assert decision.words_can_decide(np.array([0.8, 0.2]), 0, r, act, 0.5)  # a contradiction would make it ask
    assert not decision.words_can_decide(np.array([0.9999, 0.0001]), 0, r, act, 0.5)  # acts either way
    assert not decision.words_can_decide(np.array([0.2, 0.8]), 0, r, act, 0.9)  # asks either way
