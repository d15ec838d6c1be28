"""The grounding core: input checks (property-based), proposals, clustering, questions, perspective, exclusion."""

import numpy as np
import pytest
import torch
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ingress_ros1 import config
from ingress_ros1.errors import InputError
from ingress_ros1.grounding import perspective, proposals, questions, referent_phrase, relevancy_clustering
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.grounding.types import GroundingRequest
from ingress_ros1.models import region_features as RF
from ingress_ros1.models.landmark_prior import landmark_phrases, likely_landmarks
from ingress_ros1.world.scene import sample_scene
from ingress_ros1.world.sim_world import SimWorld


@pytest.fixture(scope="module")
def grounder():
    return Grounder()


@pytest.fixture(scope="module")
def scene():
    wcfg = config.load("world")
    w = SimWorld(wcfg)
    w.load(sample_scene(32, 6, wcfg))
    f = w.render()
    truth = [o for o in w.ground_truth(f) if o.visible_pixels > 0]
    w.close()
    assert len(truth) == 6
    return f, np.array([o.box for o in truth], np.float32), truth, perspective.viewpoints_from_world(wcfg)


def request(scene, expression, **kw):
    f, boxes, _, views = scene
    args = dict(depth=f.depth, camera=f.K, boxes=boxes, viewpoints=views)
    args.update(kw)
    return GroundingRequest(f.rgb, expression, **args)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(max_size=400))
def test_any_text_is_answered_or_refused_with_a_message(grounder, scene, text):
    try:
        r = grounder.ground(request(scene, text))
    except InputError as e:
        assert str(e)
    else:
        assert -1 <= r.referred_idx < len(r.boxes)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.lists(st.floats(-2000, 3000) | st.just(float("nan")), min_size=4, max_size=4), max_size=6))
def test_any_boxes_are_answered_or_refused_with_a_message(grounder, scene, boxes):
    try:
        r = grounder.ground(request(scene, "the red cup", boxes=np.array(boxes).reshape(-1, 4)))
    except InputError as e:
        assert "box" in str(e)
    else:
        assert len(r.boxes) == len(boxes)


@pytest.mark.parametrize("kw, words", [
    (dict(expression=""), "empty"), (dict(expression="the cup " * 300), "characters long"),
    (dict(expression="\u676f\u5b50"), "non-Latin"), (dict(expression="xyzzy plugh"), "known"),
    (dict(boxes=np.array([[10, 10, 5, 50]])), "negative"), (dict(boxes=np.array([[10, 10, 2000, 50]])), "outside"),
    (dict(boxes=np.tile([1, 1, 20, 20], (500, 1))), "at most"), (dict(candidate_idxs=[17]), "out of range"),
    (dict(excluded_idxs=[-3]), "out of range"), (dict(depth=np.zeros((5, 5), np.float32)), "depth is"),
    (dict(depth=np.full((540, 960), np.nan, np.float32)), "no valid readings"),
])
def test_bad_input_messages(grounder, scene, kw, words):
    expression = kw.pop("expression", "the red cup")
    with pytest.raises(InputError, match=words):
        grounder.ground(request(scene, expression, **kw))


def test_accents_are_folded(grounder, scene):
    assert grounder.ground(request(scene, "the rèd cüp")).expression_used == "the red cup"


def test_no_objects_found(grounder):
    r = grounder.ground(GroundingRequest(np.full((100, 120, 3), 90, np.uint8), "the red cup"))
    assert r.referred_idx == -1 and r.message == "no objects found"


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.sets(st.integers(0, 5), max_size=5))
def test_excluded_objects_are_never_returned(grounder, scene, excluded):
    r = grounder.ground(request(scene, "the cup", excluded_idxs=sorted(excluded)))
    assert r.referred_idx not in excluded
    assert not set(r.candidate_idxs) & excluded


def test_candidates_restrict_the_answer(grounder, scene):
    r = grounder.ground(request(scene, "the object", candidate_idxs=[2, 4]))
    assert r.referred_idx in (2, 4) and set(r.candidate_idxs) <= {2, 4}


def test_all_excluded(grounder, scene):
    r = grounder.ground(request(scene, "the cup", excluded_idxs=list(range(6))))
    assert r.referred_idx == -1 and "excluded" in r.message


def test_perspective_words_and_depth(grounder, scene):
    assert perspective.detect("the apple on my left", config.load("grounding")["perspective"]) == \
        ("user_view", "the apple on the left")
    assert perspective.detect("the cup on your right", config.load("grounding")["perspective"])[0] == "robot_view"
    assert perspective.detect("the cup on the left", config.load("grounding")["perspective"])[0] == "camera"
    with pytest.raises(InputError, match="needs depth"):
        grounder.ground(request(scene, "the cup on my left", depth=None))
    r = grounder.ground(request(scene, "the cup on my left"))
    assert r.viewpoint == "user_view" and r.expression_used == "the cup on the left"


def test_user_view_mirrors_left_and_right(scene):
    """The person stands across the table: what is left in the camera image is on their right."""
    f, boxes, truth, views = scene
    pcfg = config.load("grounding")["perspective"]
    moved = perspective.apply("user_view", boxes, f.depth, f.K, views, pcfg)
    cam_x, user_x = (boxes[:, 0] + boxes[:, 2]) / 2, (moved[:, 0] + moved[:, 2]) / 2
    order_cam, order_user = np.argsort(cam_x), np.argsort(user_x)
    assert list(order_user) == list(order_cam[::-1])


def test_nms_and_iou():
    b = np.array([[0, 0, 10, 10], [1, 1, 10, 10], [20, 20, 30, 30]], np.float32)
    keep = proposals.nms(b, np.array([0.9, 0.8, 0.7]), 0.7, 0.05)
    assert list(keep) == [0, 2]
    assert list(proposals.nms(b, np.array([0.9, 0.01, 0.7]), 0.7, 0.05)) == [0, 2]
    assert proposals.iou(b[0], b[2:])[0] == 0


def test_rgbd_proposals_find_the_objects(scene):
    f, boxes, _, _ = scene
    found = proposals.from_rgbd(f.depth, f.K, config.load("grounding")["proposals"])
    best = [proposals.iou(g, found).max() for g in boxes]
    assert np.mean(np.array(best) > 0.5) >= 0.8, best


def test_rgb_only_proposals_find_most_objects(scene):
    f, boxes, _, _ = scene
    found = proposals.from_rgb(f.rgb, config.load("grounding")["proposals"])
    best = [proposals.iou(g, found).max() if len(found) else 0 for g in boxes]
    assert np.mean(np.array(best) > 0.5) >= 0.5, best


def test_relevancy_clustering():
    cel = np.array([0.5, 0.6, 3.0, 3.2, 2.9])
    met = np.array([0.9, 0.8, 0.1, 0.0, 0.1])
    assert relevancy_clustering.relevant(cel, met, 1.0, 1.0, 0.35) == [0, 1]
    close = relevancy_clustering.relevant(np.array([1.0, 1.05, 1.1]), np.array([0.5, 0.5, 0.5]), 1.0, 1.0, 0.35)
    assert sorted(close) == [0, 1, 2]  # too close to separate: all stay relevant


def test_two_means_is_never_worse_than_kmeans_with_restarts():
    """The hand-written 2-means against sklearn's KMeans (4 k-means++ restarts) on random 2-D sets like
    (CEL, METEOR): its within-cluster sum of squares is never higher, and two clear groups come out as they are."""
    from sklearn.cluster import KMeans
    rng = np.random.default_rng(1)
    sse = lambda X, lab: sum(((X[lab == j] - X[lab == j].mean(0)) ** 2).sum() for j in (0, 1) if (lab == j).any())
    for t in range(150):
        n = int(rng.integers(3, 60))
        X = np.c_[rng.normal(3, 1, n), rng.uniform(0, 1, n)] if t % 2 else np.c_[rng.exponential(2, n),
                                                                                 rng.beta(.5, .5, n)]
        km = KMeans(n_clusters=2, n_init=4, random_state=0).fit(X)
        assert sse(X, relevancy_clustering.two_means(X)) <= sse(X, km.labels_) + 1e-9
    X = np.r_[rng.normal([1, .8], .1, (7, 2)), rng.normal([4, .1], .3, (20, 2))]
    lab = relevancy_clustering.two_means(X)
    assert len(set(lab[:7])) == len(set(lab[7:])) == 1 and lab[0] != lab[7]


def test_questions_prefer_informative_captions():
    cfg = config.load("grounding")["questions"]
    q, idx, kind = questions.ask([3, 5], ["the red cup", "the blue bottle"], lambda r: "unused", cfg)
    assert kind == "self" and q in ("Do you mean the red cup?", "Do you mean the blue bottle?") and idx in (3, 5)
    q, idx, kind = questions.ask([3, 5], ["the red cup", "the red cup"], lambda r: f"the cup left of {r}", cfg)
    assert (q, idx, kind) == ("Do you mean the cup left of 3?", 3, "relational")


@pytest.mark.parametrize("key, texts", [
    ("self_weight_no_landmark", ("the leftmost object", "the one on the table", "the rightmost thing",
                                 "the thing at the front", "the small thing on the left", "the object at the far end")),
    ("self_weight_plain", ("the thing", "the object", "the item", "the small thing", "the big object", "the toy"))])
def test_s_lstm_weight_of_each_kind_of_expression(grounder, scene, key, texts):
    """relational_stage.self_weight_no_landmark weighs the S-LSTM for expressions with a relation but no landmark
    phrase, self_weight_plain for plain self-referential ones: made huge, each orders its expressions' R' by S-LSTM CEL
    (for some the R-LSTM alone prefers another object) and leaves a landmark expression alone."""
    rc = grounder.cfg["relational_stage"]
    keep = rc[key]
    _, _, truth, _ = scene
    landmark = f"the object left of the {truth[0].category}"
    try:
        before = grounder.ground(request(scene, landmark)).candidate_idxs
        rc[key] = 0.0
        r_lstm_only = [grounder.ground(request(scene, t)).referred_idx for t in texts]
        rc[key] = 1000.0
        changed = 0
        for t, alone in zip(texts, r_lstm_only):
            r = grounder.ground(request(scene, t))
            best_s_lstm = min(r.relevant_idxs, key=lambda i: r.cel[i])
            assert r.referred_idx == best_s_lstm, t
            changed += best_s_lstm != alone
        assert changed >= 1  # the weight decided at least one of them
        assert grounder.ground(request(scene, landmark)).candidate_idxs == before
    finally:
        rc[key] = keep


def test_contexts_far_behind_on_the_landmark_prior_are_not_paired(grounder, scene):
    """relational_stage.landmark_margin: of the context regions, those whose S-LSTM loss of the landmark phrase is
    more than the margin behind the best region's are dropped; the named landmark stays; without a landmark phrase
    every region stays. The prior of a region is the S-LSTM's loss of the landmark phrase on it."""
    f, boxes, truth, _ = scene
    H, W = f.rgb.shape[:2]
    crops = RF.crops(f.rgb, boxes, depth=f.depth, mask_height_m=grounder.slstm.mask_height_m)  # as the pipeline
    feats = grounder.slstm.features(torch.from_numpy(RF.normalise_crops(crops)),
                                    torch.from_numpy(RF.geometry(boxes, W, H, f.depth, f.K.fx, f.K.fy)))
    whole = grounder._whole(f.rgb, W, H)
    everyone = list(range(len(boxes)))
    cats = [o.category for o in truth]
    landmark = next(i for i, c in enumerate(cats) if cats.count(c) == 1)
    expr = f"the object left of the {cats[landmark]}"
    prior = grounder._context_priors(feats, whole, [expr])[0]
    phrase = landmark_phrases(expr, grounder.rlstm.landmark_markers)[0]
    assert torch.allclose(prior[:-1], grounder.slstm.cel(feats, phrase), atol=1e-5)
    for margin in (0.3, 1.0, 3.0):
        assert landmark in likely_landmarks(everyone, prior, margin)
    assert len(likely_landmarks(everyone, prior, 0.3)) < len(everyone)
    assert likely_landmarks(everyone, prior, 0.0) == everyone
    plain = grounder._context_priors(feats, whole, ["the leftmost object"])[0]
    assert likely_landmarks(everyone, plain, 0.3) == everyone and float(plain[-1]) == 0.0


def test_referent_phrase_is_the_words_before_the_relation():
    stops = config.load("grounding")["referent_phrase"]["stop_words"]
    assert referent_phrase.head("the red cup left of the bowl", stops) == "the red cup"
    assert referent_phrase.head("the toy bear that is to the right of the tumbler", stops) == "the toy bear"
    assert referent_phrase.head("the water bottle with the polar label next to the bowl", stops) == \
        "the water bottle with the polar label"
    assert referent_phrase.head("the second jar from the right", stops) == "the jar"  # leading relation words go
    # after a count: singular
    assert referent_phrase.head("the closest of the two paper cups", stops) == "the paper cup"
    assert referent_phrase.head("the middle one of the five boxes", stops) == "the box"
    for whole in ("counting from the right, the third ball", "the red cup", "the closest of the two"):
        assert referent_phrase.head(whole, stops) == whole  # no "the" first, no relation, or no words left
    assert referent_phrase.leads_with_relation("the farthest apple", stops)
    words = stops + config.load("grounding")["referent_phrase"]["position_words"]
    assert referent_phrase.names_a_relation("the leftmost cup", words)
    assert referent_phrase.names_a_relation("the cup that is red", words)
    assert not referent_phrase.names_a_relation("the small red plastic cup", words)
    assert not referent_phrase.leads_with_relation("the red cup left of the bowl", stops)


def test_both_stages_score_the_referent_phrase_of_a_landmark_expression(grounder, scene):
    """With a landmark phrase the S-LSTM scores only the referent's words, so the first stage's R' holds the objects
    those words fit; without one (or with referent_phrase.use: none) the whole expression."""
    f, boxes, truth, _ = scene
    H, W = f.rgb.shape[:2]
    crops = RF.crops(f.rgb, boxes, depth=f.depth, mask_height_m=grounder.slstm.mask_height_m)  # as the pipeline
    feats = grounder.slstm.features(torch.from_numpy(RF.normalise_crops(crops)),
                                    torch.from_numpy(RF.geometry(boxes, W, H, f.depth, f.K.fx, f.K.fy)))
    s_cel = lambda text: grounder.slstm.cel(feats, text).detach().numpy()
    expr = f"the {truth[0].colour} {truth[0].category} left of the {truth[1].category}"
    head = expr.split(" left of ")[0]
    r = grounder.ground(request(scene, expr))
    assert np.allclose(r.cel, s_cel(head), atol=1e-5)
    plain = f"the {truth[0].colour} {truth[0].category} on the left"  # no landmark phrase
    assert np.allclose(grounder.ground(request(scene, plain)).cel, s_cel(plain), atol=1e-5)
    rp = grounder.cfg["referent_phrase"]
    try:
        rp["use"] = "none"
        assert np.allclose(grounder.ground(request(scene, expr)).cel, s_cel(expr), atol=1e-5)
    finally:
        rp["use"] = "landmark"


def test_word_lists_in_config_are_words():
    """YAML reads a bare on / off / yes / no as a boolean: a word list with one silently loses that word (the
    referent phrase's stop words lost "on" this way)."""
    import glob
    import yaml

    def lists(x):
        if isinstance(x, dict):
            for v in x.values():
                yield from lists(v)
        elif isinstance(x, list):
            yield x
            for v in x:
                yield from lists(v)
    paths = glob.glob(str(config.CONFIG_DIR / "*.yaml"))
    assert len(paths) >= 5
    for path in paths:
        for items in lists(yaml.safe_load(open(path))):
            assert not any(isinstance(v, bool) for v in items), (path, items)
    assert "on" in config.load("grounding")["referent_phrase"]["stop_words"]
