"""The generated MICO section of BENCHMARKS.md: goals judged from the figures, other sections kept."""
from ingress_ros1.evaluation import pick_report


def _figs(rate, err, p50):
    return {"scenes": 4, "picked": int(4 * rate), "success_rate": rate, "placed": 3, "place_error_mean_cm": err,
            "place_error_p95_cm": 2.0, "planning_ms_p50": p50, "planning_ms_p95": 300.0,
            "duration_vs_baseline_mean": 0.7, "grasps": {"pad": 3}, "failures": {"no reachable grasp": 1},
            "wall_s": 12.0}


ROWS = [{"what": "small cup", "picked": True}, {"what": "large plate", "picked": False},
        {"what": "medium cup", "picked": True}, {"what": "small plate", "picked": True}]


def test_goals_are_judged_from_the_figures():
    text = pick_report.section(_figs(0.75, 0.8, 150.0), ROWS, "ingress bench-pick --scenes 4")
    lines = {l.split("|")[1].strip(): l for l in text.splitlines() if l.startswith("| ") and l.count("|") == 5}
    assert "**missed**" in lines["pick success, 4 scenes"]
    assert lines["PutIt placement error"].rstrip(" |").endswith("met")
    assert "**missed**" in lines["planning time per pick (perception + IK + toppra + checks)"]
    assert "cup 2/2" in text and "plate 1/2" in text and "| no reachable grasp | 1 |" in text


def test_only_the_marked_section_is_replaced(tmp_path):
    p = tmp_path / "BENCHMARKS.md"
    p.write_text("# Benchmarks\n\nkept above\n")
    pick_report.write(p, _figs(1.0, 0.5, 50.0), ROWS, "cmd")
    pick_report.write(p, _figs(0.5, 0.5, 50.0), ROWS, "cmd")  # a second run replaces, never appends
    s = p.read_text()
    assert s.count(pick_report.BEGIN) == 1 and "kept above" in s and "50.0 % (2/4)" in s


def test_put_failures_are_listed_by_reason():
    rows = ROWS + [{"what": "small marker", "picked": True, "placed": False,
                    "place_message": "the object slipped out of the hand on the way to the target: nothing was put down there"},
                   {"what": "small plate", "picked": True, "placed": False,
                    "place_message": "mico_joint_2 stopped 0.070 rad short of the goal: the arm is blocked"}]
    text = pick_report.section(_figs(0.75, 0.8, 50.0), rows, "cmd")
    line = [l for l in text.splitlines() if l.startswith("PutIt failures")][0]
    assert "mico_joint_# stopped # rad short of the goal: the arm is blocked: 1" in line and "slipped out" in line
    assert "PutIt failures" not in pick_report.section(_figs(0.75, 0.8, 50.0), ROWS, "cmd")  # rows without 'placed'
