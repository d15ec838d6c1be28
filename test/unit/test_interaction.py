"""Asking only when unsure: the calibrated distribution and its threshold from config, candidate sets, questions that
the listener brings back to the asked object, corrections that lead to acting, and the reader of descriptions."""
import json

import numpy as np
import pytest

from ingress_ros1 import config
from ingress_ros1.corpus.attributes import Desc
from ingress_ros1.corpus.reading import read
from ingress_ros1.dialogue import phrases
from ingress_ros1.dialogue.manager import DialogueManager
from ingress_ros1.dialogue.types import DialogueIO, GroundAnswer, Outcome
from ingress_ros1.grounding import calibration, decision, listener
from ingress_ros1.grounding.calibration import Calibration
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.grounding.types import GroundingRequest
from ingress_ros1.world.scene import SceneSpec
from ingress_ros1.world.sim_world import SimWorld


@pytest.fixture(scope="module")
def grounder():
    return Grounder()


@pytest.fixture(scope="module")
def demo():
    """The demo tabletop (three cups, two red), rendered, with its ground truth."""
    wcfg = config.load("world")
    w = SimWorld(wcfg)
    w.load(SceneSpec.from_json((config.CONFIG_DIR / "demo_scene.json").read_text()))
    f = w.render()
    truth = [o for o in w.ground_truth(f) if o.visible_pixels > 0]
    w.close()
    return f, np.array([o.box for o in truth], np.float32), truth


def _req(demo, expr, cands=(), excl=()):
    f, boxes, _ = demo
    return GroundingRequest(f.rgb, expr, f.depth, f.K, boxes, list(cands), list(excl))


def test_the_threshold_comes_from_config_and_decides(grounder, demo):
    assert grounder.cfg["decision"]["ask_below"] == config.load("grounding")["decision"]["ask_below"]
    assert grounder.calibration.fitted, "the shipped models/calibration.json is loaded"
    res = grounder.ground(_req(demo, "the red cup on the left"))
    p = res.scores["confidence"]  # the decision's (decision.py); the referred object's probability without a model
    assert abs(sum(res.probabilities) - 1) < 1e-6
    assert max(res.probabilities) == pytest.approx(res.probabilities[res.referred_idx])
    assert res.is_ambiguous == (p < grounder.cfg["decision"]["ask_below"])
    old = grounder.cfg["decision"]["ask_below"]
    try:
        for tau, asks in ((p + 1e-3, True), (p - 1e-3, False)):
            grounder.cfg["decision"]["ask_below"] = tau
            r = grounder.ground(_req(demo, "the red cup on the left"))
            assert r.is_ambiguous == asks and r.candidate_idxs[0] == res.referred_idx
            assert len(r.candidate_idxs) >= 2 or not asks
            assert r.referred_idx == res.referred_idx and bool(r.question) == asks
    finally:
        grounder.cfg["decision"]["ask_below"] = old


def test_a_bare_noun_phrase_among_look_alikes_is_asked_however_sure(grounder, demo):
    """With a decision model that is sure of every pick: "the cup" among three cups is still asked (its words fit
    another cup within the model's margin), "the red cup on the left" is acted on."""
    d, old = grounder.cfg["decision"], (grounder.calibration.act, grounder.cfg["decision"]["ask_below"])
    gap = grounder.ground(_req(demo, "the cup")).scores["decision"]["gaps"][0]
    grounder.calibration.act = {"weights": {f: 0.0 for f in decision.FEATURES}, "bias": 10.0, "near_nats": gap + 0.01}
    d["ask_below"] = 0.5
    try:
        res = grounder.ground(_req(demo, "the cup"))
        assert res.is_ambiguous and res.scores["confidence"] == 0.0 and len(res.candidate_idxs) >= 2
        res = grounder.ground(_req(demo, "the red cup on the left"))
        assert not res.is_ambiguous and res.scores["confidence"] > 0.99
    finally:
        grounder.calibration.act, d["ask_below"] = old


def test_distribution_and_prediction_set():
    cal = Calibration(1.0, 1.0, 1.0)
    p = calibration.distribution(4, [0, 1, 3], np.array([2.0, 1.0, 9.0, 0.0]), [0, 1], {0: 0.0, 1: 3.0}, "relational",
                                 cal)
    assert p[2] == 0 and abs(p.sum() - 1) < 1e-9 and p[1] > max(p[0], p[3])
    assert p[0] + p[1] == pytest.approx(np.exp([2, 1]).sum() / np.exp([2, 1, 0]).sum())  # R's mass is the self stage's
    assert calibration.prediction_set(np.array([0.6, 0.3, 0.1]), 0.85, 0) == [0, 1]
    assert calibration.prediction_set(np.array([0.97, 0.02, 0.01]), 0.9, 0, at_least=2) == [0, 1]
    assert calibration.ece([0.9, 0.9], [True, False]) == pytest.approx(0.4)


def test_a_description_the_listener_sends_elsewhere_is_never_asked():
    texts = [("the red cup", "self"), ("the cup left of the bowl", "relational"), ("the blue cup", "self")]
    scores = np.array([[-1.0, -0.5], [-2.0, -1.0], [-0.2, -3.0]])  # the first two fit candidate 7 better than 4
    heard, k = listener.choose(texts, scores, [4, 7], 4, 0.0)
    assert k == 2 and heard[0].margin < 0 and heard[1].margin < 0
    _, k = listener.choose(texts[:2], scores[:2], [4, 7], 4, 0.0)
    assert k == -1  # none comes back to the asked object: the fallback question, no description
    assert not listener.usable("the brown brown drink bottle") and listener.usable("the brown drink bottle")


def test_a_placed_description_is_asked_before_a_relational_one_and_a_self_one_before_both():
    texts = [("the cup left of the bowl", "relational"), ("the red cup on the left", "positional"),
             ("the red cup", "self")]
    scores = np.array([[-0.1, -3.0], [-1.0, -1.6], [-1.0, -1.2]])  # all come back to 4; the relational one by most
    assert listener.choose(texts, scores, [4, 7], 4, 0.1)[1] == 2
    assert listener.choose(texts[:2], scores[:2], [4, 7], 4, 0.1)[1] == 1
    assert listener.choose(texts[:1], scores[:1], [4, 7], 4, 0.1)[1] == 0


def test_questions_come_back_to_the_asked_object(grounder, demo):
    """With the real networks: the asked description, grounded over the offered candidates, picks the asked one."""
    old = grounder.cfg["decision"]["ask_below"]
    grounder.cfg["decision"]["ask_below"] = 1.01  # ask every time
    try:
        for expr in ("the cup", "the red cup", "the object"):
            res = grounder.ground(_req(demo, expr))
            assert res.is_ambiguous and res.question_idx == res.referred_idx == res.candidate_idxs[0]
            if res.question == grounder.cfg["questions"]["fallback"]:
                assert res.question_words == ""
                continue
            assert res.question == grounder.cfg["questions"]["template"].format(res.question_words)
            back = grounder.ground(_req(demo, res.question_words, res.candidate_idxs))
            assert back.referred_idx == res.question_idx, (expr, res.question)
    finally:
        grounder.cfg["decision"]["ask_below"] = old


def _manager(grounder, demo):
    """The dialogue manager on the real grounder (synchronous calls, an arm that always succeeds)."""
    said, arm = [], []

    def ground(q, done):
        r = grounder.ground(_req(demo, q.expression, q.candidate_idxs, q.excluded_idxs))
        done(GroundAnswer(True, r.message, r.referred_idx, r.is_ambiguous, r.candidate_idxs, r.question, r.question_idx,
                          r.boxes, r.question_words))

    def act(kind):
        return lambda target, done: (arm.append((kind, target.box)), done(Outcome(True)))
    io = DialogueIO(said.append, lambda s: None, lambda: "scene", ground, act("point"), act("pick"), act("put"),
                    lambda: None)
    return DialogueManager(io), said, arm


def test_a_correction_that_fits_one_object_leads_to_acting(grounder, demo):
    _, boxes, truth = demo
    left_red = min((i for i, o in enumerate(truth) if o.category == "cup" and o.colour == "red"),
                   key=lambda i: truth[i].position[0])
    m, said, arm = _manager(grounder, demo)
    m.post_utterance("pick up the cup")
    m.pump()
    assert m.state == "waiting_for_answer" and said[-1].startswith("Do you mean")
    if arm[-1][1] == list(boxes[left_red]):  # it asked about the right cup
        m.post_utterance("yes")
    else:
        m.post_utterance("no, the red cup on the left")
    m.pump()
    questions = [s for s in said if s.endswith("?") and not s.endswith(phrases.WHERE_TO_PUT)]
    assert len(questions) == 1, said
    assert arm[-1][0] == "pick" and arm[-1][1] == [float(v) for v in boxes[left_red]]


def test_reader_gives_the_corpus_meaning():
    m = read("the red cup to the left of the bowl")
    assert m.target == Desc("cup", "red") and m.relation == "left_of" and m.landmarks == (Desc("bowl"),)
    assert read("the rearmost blue object").relation == "backmost"
    assert read("the zesty can").target == Desc("can", label="zesty")
    assert read("the frobnicated gizmo") is None


def test_calibration_file_round_trip(tmp_path):
    cal = Calibration(0.5, 2.0, 3.0, 0.9, {"ece_after": 0.01})
    p = tmp_path / "c.json"
    p.write_text(cal.to_json())
    back = Calibration.load(p)
    assert (back.t_self, back.t_relational, back.t_plain, back.candidate_share) == (0.5, 2.0, 3.0, 0.9)
    assert json.loads(p.read_text())["fitted"]["ece_after"] == 0.01


def test_questions_are_judged_on_ground_truth():
    """The corpus's reader and fact checker, not the networks, say whether a question fits the asked object only."""
    from types import SimpleNamespace

    from corpus_helpers import scene
    from ingress_ros1.corpus.relations import RelCfg
    from ingress_ros1.evaluation.interaction import judge
    facts = scene(("cup", "red", -0.2, 0.5), ("cup", "blue", 0.2, 0.5), ("bowl", "white", 0.0, 0.6))
    sc = SimpleNamespace(facts=facts, obj_of={0: 0, 1: 1, 2: 2})
    rel = RelCfg.from_dict(config.load("corpus")["relations"])
    t = "Do you mean {}?"
    assert judge("Do you mean the red cup?", 0, [0, 1], sc, t, rel) == "true"
    assert judge("Do you mean the cup?", 0, [0, 1], sc, t, rel) == "false"
    assert judge("Do you mean the blue cup?", 0, [0, 1], sc, t, rel) == "false"
    assert judge("Do you mean the cup to the left of the bowl?", 0, [0, 1], sc, t, rel) == "true"
    assert judge("Do you mean this one?", 0, [0, 1], sc, t, rel) == "pointing"
    assert judge("Do you mean the frobnicated gizmo?", 0, [0, 1], sc, t, rel) == "unreadable"


def test_interaction_section_and_plot_are_written(tmp_path):
    from ingress_ros1.evaluation import interaction_report
    from ingress_ros1.evaluation.interaction import curve, summary
    items = [{"asked": a, "right": r, "conf": c, "truth": "true" if a else None, "question": "Do you mean the cup?"}
             for a, r, c in ((True, True, 0.4), (False, True, 0.95), (False, False, 0.9), (True, False, 0.3))]
    users = {"0.79": [{"asked": True, "solved": True, "questions": 1, "truth": ["true"]}],
             "0.0": [{"asked": True, "solved": True, "questions": 2, "truth": ["false", "true"]}]}
    s = summary(items, users)
    assert s["asked"] == 0.5 and s["wrong_without_asking"] == 0.25 and s["user_0.79"]["mean_questions"] == 1
    r = {"dataset": "d", "unambiguous_items": 4, "ambiguous_items": 1, "ask_below": 0.8, "correction_share": 0.79,
         "calibrated": s, "paper": s, "curve": curve(items)}
    md = tmp_path / "BENCHMARKS.md"
    md.write_text("# Benchmarks\n\nkept\n")
    interaction_report.plot(r, tmp_path / "figures" / "risk_coverage.png")
    interaction_report.write(md, interaction_report.section(r, "./ingress interaction d"))
    interaction_report.write(md, interaction_report.section(r, "./ingress interaction d"))  # replaced, not added twice
    text = md.read_text()
    assert "kept" in text and text.count("## Interaction") == 1 and "| unambiguous: asked | 50.0 %" in text
    assert (tmp_path / "figures" / "risk_coverage.png").stat().st_size > 1000
