"""Grounding fuzz cases and their figures (ROS-free): good requests on rendered scenes with 20 boxes, whose answers
alone are known, mixed with hostile or careless ones (NaN intrinsics, absurd depth, repeated indices, bad boxes,
odd text). A backend (in-process Grounder, or the ROS service in ros/fuzz_client.py) runs them."""
from __future__ import annotations

import math
from pathlib import Path
from dataclasses import dataclass, field, replace
from typing import Any, Dict, List, Optional

import numpy as np

from ..geometry import Intrinsics

BOXES = 20  # boxes in every good request
REFUSED, ANSWERED, EITHER = "refused", "answered", "either"


@dataclass
class Case:
    """One request: the GroundingRequest fields, what must come back, and (ROS only) a message-level mutation."""
    kind: str
    rgb: np.ndarray
    expression: str
    depth: Optional[np.ndarray] = None
    camera: Optional[Intrinsics] = None
    boxes: Optional[np.ndarray] = None
    candidate_idxs: List[int] = field(default_factory=list)
    excluded_idxs: List[int] = field(default_factory=list)
    method: str = "ingress"
    expect: str = REFUSED
    template: int = -1  # good requests: the template whose lone answer they must repeat
    target: int = -1    # good requests: the box the expression names (ground truth), for accuracy
    ros: str = ""       # ROS-only mutation of the messages (ros/fuzz_client.py), "" for none


def scene_templates(seeds=(11, 12), objects: int = 8, per_scene: int = 4) -> List[Case]:
    """Good requests: rendered scenes, their visible objects' boxes padded with random ones to BOXES, and
    "the <colour> <category>" for objects no other one shares both with; each with and without depth."""
    from .. import config
    from ..world.scene import sample_scene
    from ..world.sim_world import SimWorld
    wcfg = config.load("world")
    out: List[Case] = []
    w = SimWorld(wcfg)
    try:
        for seed in seeds:
            w.load(sample_scene(seed, objects, wcfg))
            f = w.render()
            truth = [o for o in w.ground_truth(f) if o.visible_pixels > 0]
            boxes = [list(map(float, o.box)) for o in truth]
            rng = np.random.default_rng(seed)
            while len(boxes) < BOXES:
                s = rng.integers(30, 80, 2)
                x, y = rng.integers(0, f.K.width - s[0]), rng.integers(0, f.K.height - s[1])
                boxes.append([float(x), float(y), float(x + s[0]), float(y + s[1])])
            keys = [(o.colour, o.category) for o in truth]
            named = [i for i, k in enumerate(keys) if keys.count(k) == 1][:per_scene]
            for i in named:
                expr = f"the {truth[i].colour} {truth[i].category.replace('_', ' ')}"
                for depth in (True, False):
                    out.append(Case("good", f.rgb, expr, f.depth if depth else None, f.K if depth else None,
                                    np.array(boxes[:BOXES], np.float32), expect=ANSWERED, target=i))
    finally:
        w.close()
    for k, c in enumerate(out):
        c.template = k
    return out


def _k(K: Intrinsics, **kw) -> Intrinsics:
    return replace(K, **kw)


def mutate(rng: np.random.Generator, t: Case, ros: bool = False) -> Case:
    """A hostile or careless variant of template `t` (one with depth), with the outcome it must have."""
    kinds = list(_MUTATIONS) + (list(_ROS_ONLY) if ros else [])
    kind = kinds[int(rng.integers(len(kinds)))]
    c = replace(t, kind=kind, boxes=None if t.boxes is None else t.boxes.copy(), expect=REFUSED, template=-1)
    c.target_template = t.template
    if kind in _ROS_ONLY:
        c.ros, c.expect = kind, _ROS_ONLY[kind]
        return c
    _MUTATIONS[kind](rng, c)
    return c


def _set(**kw):
    def f(rng, c):
        for k, v in kw.items():
            setattr(c, k, v(rng, c) if callable(v) else v)
    return f


def _depth(v):
    return lambda rng, c: np.full_like(c.depth, v)


def _half_far(rng, c):
    d = c.depth.copy()
    d[: d.shape[0] // 2] = 3e38
    c.depth, c.expect = d, EITHER


def _repeat(rng, c):  # the same candidates, each repeated: must be answered as the plain list would be
    c.candidate_idxs = [int(i) for i in rng.permutation(BOXES)[:6]] * 1000


def _repeat_few(rng, c):  # every box 4 times is no restriction at all: the template's own answer
    c.candidate_idxs, c.expect, c.template = list(range(BOXES)) * 4, ANSWERED, c.target_template


_WORDS: List[str] = []


def _wordlist() -> List[str]:
    """Every single-word lemma of WordNet (read from its index files once): fuel for random expressions."""
    if not _WORDS:
        import nltk
        root = Path(nltk.data.find("corpora/wordnet"))
        for pos in ("noun", "verb", "adj", "adv"):
            for line in (root / f"index.{pos}").read_text().splitlines():
                w = line.split(" ", 1)[0]
                if not line.startswith(" ") and w.isalpha():
                    _WORDS.append(w)
    return _WORDS


def _random_words(rng, c):  # words the networks mostly do not know: any answer or refusal, but no error
    words = _wordlist()
    c.expression = "the " + " ".join(words[int(i)] for i in rng.integers(0, len(words), int(rng.integers(1, 7))))
    c.expect = EITHER


def _box(i, v):
    def f(rng, c):
        c.boxes[int(rng.integers(len(c.boxes))), i] = v
    return f


def _boxes(n):
    def f(rng, c):
        m = int(rng.integers(*n)) if isinstance(n, tuple) else n
        s = rng.integers(20, 60, (m, 2))
        xy = rng.integers(0, 400, (m, 2))
        c.boxes = np.c_[xy, xy + s].astype(np.float32)
    return f


_MUTATIONS: Dict[str, Any] = {
    "fx_nan": _set(camera=lambda r, c: _k(c.camera, fx=math.nan)),
    "fy_inf": _set(camera=lambda r, c: _k(c.camera, fy=math.inf)),
    "fx_zero": _set(camera=lambda r, c: _k(c.camera, fx=0.0)),
    "fy_negative": _set(camera=lambda r, c: _k(c.camera, fy=-540.0)),
    "fx_huge": _set(camera=lambda r, c: _k(c.camera, fx=1e30)),
    "cx_nan": _set(camera=lambda r, c: _k(c.camera, cx=math.nan)),
    "cy_outside": _set(camera=lambda r, c: _k(c.camera, cy=-1e6)),
    "depth_3e38": _set(depth=_depth(3e38)),
    "depth_inf": _set(depth=_depth(math.inf)),
    "depth_nan": _set(depth=_depth(math.nan)),
    "depth_negative": _set(depth=_depth(-1.0)),
    "depth_zero": _set(depth=_depth(0.0)),
    "depth_half_far": _half_far,
    "depth_no_camera": _set(camera=None),
    "depth_wrong_size": _set(depth=lambda r, c: c.depth[:-3]),
    "box_nan": _box(0, math.nan),
    "box_inf": _box(2, math.inf),
    "box_negative_size": _box(2, -5.0),
    "box_outside": _box(3, 1e9),
    "boxes_over_limit": _boxes((101, 400)),
    "boxes_three_numbers": _set(boxes=lambda r, c: c.boxes[:, :3]),
    "candidates_repeated_1000x": _repeat,
    "candidates_every_box_4x": _repeat_few,
    "candidate_out_of_range": _set(candidate_idxs=lambda r, c: [int(r.integers(BOXES, 10 ** 6))]),
    "candidate_negative": _set(candidate_idxs=[-1]),
    "excluded_out_of_range": _set(excluded_idxs=[BOXES + 7]),
    "excluded_all": _set(excluded_idxs=list(range(BOXES)), expect=EITHER),
    "excluded_repeated": _set(excluded_idxs=[0] * 5000),
    "expression_empty": _set(expression=""),
    "expression_spaces": _set(expression=" \t\n "),
    "expression_long": _set(expression="the red cup " * 40),
    "expression_non_latin": _set(expression="\u7ea2\u8272\u7684\u676f\u5b50"),
    "expression_unknown_words": _set(expression="xyzzy plugh frobnicate"),
    "expression_digits": _set(expression="12345 678"),
    "expression_control": _set(expression="the red\x00 cup\x1b[2J", expect=EITHER),
    "expression_emoji": _set(expression="the \U0001F600 cup", expect=EITHER),
    "expression_viewpoint_no_depth": _set(expression="the cup on my left", depth=None, camera=None),
    "expression_random_words": _random_words,
    "expression_random_words_2": _random_words,
    "method_unknown": _set(method="magic"),
    "image_tiny": _set(rgb=np.zeros((4, 4, 3), np.uint8), depth=None, camera=None, boxes=None),
    # mono8 over ROS
    "image_gray": _set(rgb=lambda r, c: c.rgb[:, :, 0].copy(), depth=None, camera=None, expect=EITHER),
}
# ROS-only: mutations of the messages themselves -> the outcome they must have
_ROS_ONLY = {"ros_image_truncated": REFUSED, "ros_image_encoding": REFUSED, "ros_depth_encoding": REFUSED,
             "ros_info_k_nan": REFUSED, "ros_info_zero": REFUSED, "ros_depth_16u_far": REFUSED,
             "ros_boxes_not_multiple_of_4": REFUSED}


def schedule(templates: List[Case], n: int, seed: int = 0, good_share: float = 0.3, ros: bool = False) -> List[Case]:
    """`n` cases: about good_share good ones (templates in turn), the rest mutations of templates with depth."""
    rng = np.random.default_rng(seed)
    deep = [t for t in templates if t.depth is not None]
    out = []
    for i in range(n):
        if rng.random() < good_share:
            out.append(templates[int(rng.integers(len(templates)))])
        else:
            out.append(mutate(rng, deep[int(rng.integers(len(deep)))], ros))
    return out


@dataclass
class Outcome:
    """What one request got: success, message, referred box, ambiguity and candidates, and the round trip."""
    success: bool
    message: str
    referred: int = -1
    ambiguous: bool = False
    candidates: List[int] = field(default_factory=list)
    ms: float = 0.0
    crashed: bool = False  # the call itself failed (exception, service gone): the request got no answer

    @property
    def internal(self) -> bool:
        return self.message.startswith("internal error")

    def answer(self) -> tuple:
        return (self.success, self.referred, self.ambiguous, tuple(self.candidates))


def judge(case: Case, out: Outcome, alone: Dict[int, Outcome]) -> str:
    """"" if the outcome is right for the case, else what is wrong (one line)."""
    if out.crashed:
        return f"no answer: {out.message}"
    if out.internal:
        return out.message
    if case.expect == REFUSED and (out.success or not out.message):
        return "answered, but must be refused with a message"
    if case.expect == ANSWERED and not out.success:
        return f"refused: {out.message}"
    if case.template >= 0 and out.answer() != alone[case.template].answer():
        return f"answer {out.answer()} differs from the same request alone {alone[case.template].answer()}"
    return ""


def run_grounder(grounder, case: Case) -> Outcome:
    """The case through an in-process Grounder, answered the way grounding_server answers it."""
    import time

    from ..errors import InputError
    from ..grounding.types import GroundingRequest
    req = GroundingRequest(case.rgb, case.expression, case.depth, case.camera,
                           None if case.boxes is None else case.boxes.copy(), list(case.candidate_idxs),
                           list(case.excluded_idxs))
    t0 = time.perf_counter()
    try:
        r = grounder.ground(req, case.method)
        out = Outcome(True, r.message, r.referred_idx, r.is_ambiguous, list(r.candidate_idxs))
    except InputError as e:
        out = Outcome(False, str(e))
    except Exception as e:  # noqa: BLE001 - what the node would answer as an internal error
        out = Outcome(False, f"internal error: {e!r}")
    out.ms = 1000 * (time.perf_counter() - t0)
    return out
