"""bench-pick --from-json A+B: runs of adjacent seeds made in parallel are reported as one range."""
import json

import pytest

from ingress_ros1.cli.bench_pick import _read, summarise
from ingress_ros1.errors import InputError


def _write(path, rows):
    figs = dict(summarise(rows), wall_s=10.0, commit="abc1234")
    path.write_text(json.dumps({"figures": figs, "rows": rows, "command": "ingress bench-pick"}))


def _row(seed, picked, refused=False):
    return {"seed": seed, "what": "large book", "picked": picked, "refused": refused,
            "grasp": None if refused else "tip pinch",
            "planning_ms": 50.0, "planning_cpu_ms": 40.0, "duration": 1.0, "baseline": 2.0, "visible": True,
            "message": "refused" if refused else "picked with a tip pinch grasp"}


def test_joined_runs_are_one_range_with_figures_over_all_rows(tmp_path):
    _write(tmp_path / "a.json", [_row(0, True), _row(1, True)])
    _write(tmp_path / "b.json", [_row(2, False, True), _row(3, True)])
    run = _read(f"{tmp_path / 'b.json'}+{tmp_path / 'a.json'}")
    f = run["figures"]
    assert [r["seed"] for r in run["rows"]] == [0, 1, 2, 3]
    assert (f["scenes"], f["picked"], f["refused"], f["wall_s"]) == (4, 3, 1, 20.0)
    assert run["command"].startswith("ingress bench-pick --scenes 4")
    with pytest.raises(InputError):
        _read(f"{tmp_path / 'a.json'}+{tmp_path / 'a.json'}")  # the same seeds twice
