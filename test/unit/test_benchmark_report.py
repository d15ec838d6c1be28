import json
import os

import pytest

from ingress_ros1.cli.__main__ import main
from ingress_ros1.cli.benchmarks import ensure_set
from ingress_ros1.corpus import manifest
from ingress_ros1.evaluation.report import cost_split_table, heldout_gaps, heldout_rows, latency_table


def _row(**stages):
    return {"ingress": {"stages_ms": stages}}


def test_cost_split_has_a_column_for_every_stage_that_ran_at_any_size():
    # 5 objects: unique after the first stage, no question; 10 objects: a question
    offline = {"10": _row(self_stage=14.0, question=5.5, total=20.0), "5": _row(self_stage=8.5, total=9.0)}
    rows = cost_split_table(offline)
    assert rows[0] == "| objects | self_stage | question | total |"
    assert rows[1] == "|---|---|---|---|"
    assert rows[2] == "| 5 | 8.5 | - | 9.0 |"
    assert rows[3] == "| 10 | 14.0 | 5.5 | 20.0 |"
    assert all(r.count("|") == rows[0].count("|") for r in rows)  # every row as wide as the header


def test_latency_table_gives_both_ros_round_trips_and_what_ros_adds_to_each():
    o = lambda p50: {"ingress": {"p50": p50, "p95": p50 + 2}, "exhaustive": {"p50": 2 * p50}, "speedup_p50": 2.0}
    lat = {"offline": {"20": o(25.0), "5": o(6.0)},
           "ros": {"20": {"p50": 40.0, "server_p50": 30.0, "frame_p50": 33.5, "frame_server_p50": 31.0},
                   "5": {"p50": 12.0, "server_p50": 7.0}}}  # an older run without the camera-frame calls
    rows = latency_table(lat)
    assert rows[2] == "| 5 | 6.0 ms | 8.0 ms | 12.0 ms | 2.0x | - | - | 12.0 ms | +5.0 ms |"
    assert rows[3] == "| 20 | 25.0 ms | 27.0 ms | 50.0 ms | 2.0x | 33.5 ms | +2.5 ms | 40.0 ms | +10.0 ms |"
    assert all(r.count("|") == rows[0].count("|") for r in rows)
    assert latency_table({"offline": {"5": o(6.0)}})[2].endswith("| - | - | - | - |")  # run with --no-ros


def _res(**pct):
    return {"accuracy": {k.replace("_", "/"): {"accuracy": v / 100, "count": 10} for k, v in pct.items()},
            "time_ms": {"p50": 5.0}}


def test_heldout_rows_sit_beside_the_standard_look_and_the_gaps_are_the_points_lost():
    full = _res(testA_all=96, testB_all=94, all_self=97, all_relational=93, all_all=95)
    auto = _res(testA_all=93, testB_all=92, all_self=94, all_relational=91, all_all=92.5)
    held = {"given boxes": _res(testA_all=90, testB_all=86, all_self=91, all_relational=85, all_all=88),
            "auto proposals": _res(testA_all=86, testB_all=84, all_self=88, all_relational=82, all_all=85)}
    rows = heldout_rows(held, {"ingress (given boxes)": full, "ingress (auto proposals)": auto}, "data/bench_heldout")
    assert "`data/bench_heldout`" in rows[0]
    assert rows[4] == "| ingress (given boxes) | standard | 96.0 % (10) | 94.0 % (10) | 97.0 % (10) | 93.0 % (10) | " \
                      "95.0 % (10) |"
    assert rows[5].startswith("| ingress (given boxes) | held-out | 90.0 % (10) | 86.0 % (10) | 91.0 % (10) |")
    assert rows[6].startswith("| ingress (auto proposals) | standard |") and rows[7].endswith("| 85.0 % (10) |")
    gaps = heldout_gaps(held, full)
    assert gaps == {"look": pytest.approx(7.0), "auto": pytest.approx(3.0)}
    assert heldout_gaps({"given boxes": held["given boxes"]}, full).keys() == {"look"}


def test_a_look_config_does_not_define_is_a_one_line_error_before_anything_renders(tmp_path, capsys):
    code = main(["benchmarks", "--data", str(tmp_path / "b"), "--heldout-data", str(tmp_path / "h"),
                 "--heldout-look", "shiny"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and "\n" not in err and "unknown look 'shiny'" in err
    assert not (tmp_path / "b").exists() and not (tmp_path / "h").exists()


def test_the_heldout_set_is_rendered_in_its_look_once(tmp_path):
    out = tmp_path / "held"
    cmd = ensure_set(out, 2, 17, "heldout")  # seed 17: scene 0 is testA, scene 1 testB
    assert "--look heldout" in cmd and "--splits testA,testB" in cmd
    info = json.loads((out / "info.json").read_text())
    assert info["look"] == "heldout" and info["scenes"] == 2
    recs = manifest.read(str(out / "manifest.jsonl"), check_files=True)
    assert {r.split for r in recs} == {"testA", "testB"}
    looks = {json.loads((out / os.path.dirname(r.image) / "scene.json").read_text())["look"]["name"] for r in recs}
    assert looks == {"heldout"}
    stamp = (out / "manifest.jsonl").stat().st_mtime_ns
    ensure_set(out, 2, 17, "heldout")
    assert (out / "manifest.jsonl").stat().st_mtime_ns == stamp  # present: not rendered again
