"""The fuzz suite's own parts: every mutation applies to a rendered template, the judge calls a wrong outcome
wrong, and the Reliability section replaces only its own part of BENCHMARKS.md."""
import numpy as np
import pytest

from ingress_ros1.evaluation import reliability as R
from ingress_ros1.evaluation import reliability_report as RR


@pytest.fixture(scope="module")
def templates():
    return R.scene_templates(seeds=(11,), per_scene=2)


def test_templates_are_good_20_box_requests_with_and_without_depth(templates):
    assert templates and all(t.boxes.shape == (R.BOXES, 4) and t.expect == R.ANSWERED for t in templates)
    assert {t.depth is None for t in templates} == {True, False}


def test_every_mutation_applies(templates):
    deep = [t for t in templates if t.depth is not None][0]
    rng = np.random.default_rng(0)
    seen = set()
    for _ in range(2000):
        c = R.mutate(rng, deep, ros=True)
        seen.add(c.kind)
        assert c.kind != "good" and c.expect in (R.REFUSED, R.ANSWERED, R.EITHER)
    assert seen == set(R._MUTATIONS) | set(R._ROS_ONLY)
    assert deep.boxes.shape == (R.BOXES, 4) and np.isfinite(deep.camera.fx)  # the template is never changed


def test_the_judge(templates):
    t = templates[0]
    alone = {t.template: R.Outcome(True, "", 3)}
    assert R.judge(t, R.Outcome(True, "", 3), alone) == ""
    assert "differs" in R.judge(t, R.Outcome(True, "", 4), alone)
    bad = R.mutate(np.random.default_rng(1), t)
    assert "internal error" in R.judge(bad, R.Outcome(False, "internal error: ValueError()"), alone)
    assert "no answer" in R.judge(bad, R.Outcome(False, "gone", crashed=True), alone)
    if bad.expect == R.REFUSED:
        assert "must be refused" in R.judge(bad, R.Outcome(True, "", 1), alone)


def test_the_section_replaces_only_its_own_part(tmp_path):
    p = tmp_path / "B.md"
    p.write_text("# Benchmarks\n\n<!-- grounding-benchmarks:begin -->\nG\n<!-- grounding-benchmarks:end -->\n\ntail\n")
    f = {"requests": 10, "warmup": 1, "seconds": 1.0, "crashes": 0, "internal_errors": 0, "wrong": 0,
         "wrong_by_kind": {}, "wrong_examples": {}, "kinds": 5, "good": 2, "good_same_as_alone": 2, "good_correct": 1,
         "templates_correct": 1, "templates": 2, "boxes": 20, "good_ms": {"p50": 1, "p95": 2, "max": 3},
         "all_ms": {"p50": 1, "p95": 2, "max": 3}, "over_2s": 0, "rss_start_mb": 1.0, "rss_end_mb": 2.0,
         "rss_growth_mb": 1.0, "rss_series_mb": [1.0, 2.0]}
    RR.write(p, RR.section(f, "make soak"))
    RR.write(p, RR.section(dict(f, crashes=1), "make soak"))
    text = p.read_text()
    assert text.count(RR.BEGIN) == 1 and "| crashes (no answer) | 1 | 0 | missed |" in text
    assert "<!-- grounding-benchmarks:begin -->\nG\n<!-- grounding-benchmarks:end -->" in text and "tail" in text
    assert "internal errors 0" in RR.summary(f)
