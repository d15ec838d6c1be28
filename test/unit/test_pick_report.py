"""The generated MICO section of BENCHMARKS.md: goals judged from the figures, other sections kept."""
from ingress_ros1.evaluation import pick_report


def _figs(rate, err, p50):
    return {"scenes": 4, "picked": int(4 * rate), "success_rate": rate, "placed": 3, "place_error_mean_cm": err,
            "place_error_p95_cm": 2.0, "planning_ms_p50": p50, "planning_ms_p95": 300.0,
            "duration_vs_baseline_mean": 0.7, "grasps": {"pad": 3}, "failures": {"no reachable grasp": 1},
            "wall_s": 12.0}


ROWS = [{"seed": 0, "what": "small cup", "picked": True}, {"seed": 1, "what": "large plate", "picked": False},
        {"seed": 2, "what": "medium cup", "picked": True}, {"seed": 3, "what": "small plate", "picked": True}]


def _run(figs, rows=ROWS, command="ingress bench-pick --scenes 4"):
    return {"figures": figs, "rows": rows, "command": command}


def test_goals_are_judged_from_the_figures():
    text = pick_report.section([_run(_figs(0.75, 0.8, 150.0))])
    lines = {l.split("|")[1].strip(): l for l in text.splitlines() if l.startswith("| ") and l.count("|") == 4}
    assert "**missed**" in lines["pick success"] and "75.0 % (3/4)" in lines["pick success"]
    assert lines["PutIt placement error"].rstrip(" |").endswith("met")
    assert "**missed**" in lines["planning time per pick (perception + IK + toppra + checks)"]
    assert "| cup | 2/2 |" in text and "| plate | 1/2 |" in text and "| no reachable grasp | 1 |" in text
    assert "| *large plate* | 0/1 |" in text


def test_two_seed_ranges_side_by_side_with_refusals_per_category_and_grasp():
    fresh_rows = [{"seed": 9000, "what": "large book", "picked": False, "refused": True},
                  {"seed": 9001, "what": "small cup", "picked": True}]
    f2 = dict(_figs(0.5, 0.8, 50.0), scenes=2, picked=1, refused=1, per_grasp={"pad": {"tried": 1, "picked": 1}})
    text = pick_report.section([_run(_figs(1.0, 0.5, 50.0)), _run(f2, fresh_rows, "cmd2")])
    assert "| figure | goal | seeds 0-3 | seeds 9000-9001 (fresh) |" in text
    assert "| *large book* | 0/0 | 0/1 (1 refused) |" in text
    assert "| refused before the arm moves (too large, out of reach) | counted as failures | 0 | 1 |" in text
    assert "| pad | - | 1/1 |" in text
    success = [l for l in text.splitlines() if l.startswith("| pick success")][0]
    assert success.count("**missed**") == 1  # the fresh range at 50 %; the usual one at 100 % met its 98 %


def test_only_the_marked_section_is_replaced(tmp_path):
    p = tmp_path / "BENCHMARKS.md"
    p.write_text("# Benchmarks\n\nkept above\n")
    pick_report.write(p, [_run(_figs(1.0, 0.5, 50.0))])
    pick_report.write(p, [_run(_figs(0.5, 0.5, 50.0))])  # a second run replaces, never appends
    s = p.read_text()
    assert s.count(pick_report.BEGIN) == 1 and "kept above" in s and "50.0 % (2/4)" in s


def test_put_failures_are_listed_by_reason():
    rows = ROWS + [{"seed": 4, "what": "small marker", "picked": True, "placed": False,
                    "place_message": "the object slipped out of the hand on the way to the target: nothing was put "
                    "down there"},
                   {"seed": 5, "what": "small plate", "picked": True, "placed": False,
                    "place_message": "mico_joint_2 stopped 0.070 rad short of the goal: the arm is blocked"}]
    text = pick_report.section([_run(_figs(0.75, 0.8, 50.0), rows)])
    line = [l for l in text.splitlines() if l.startswith("PutIt failures")][0]
    assert "mico_joint_# stopped # rad short of the goal: the arm is blocked: 1" in line and "slipped out" in line
    assert "PutIt failures" not in pick_report.section([_run(_figs(0.75, 0.8, 50.0))])  # rows without 'placed'


def test_a_pick_lost_in_the_hold_check_is_told_by_its_flag_not_its_message():
    done = {"picked": False, "hold_failed": True, "message": "picked with a pad grasp"}
    failed = {"picked": False, "hold_failed": False, "message": "no reachable grasp (pad grasp: IK 12.5 mm off)"}
    assert pick_report.pick_failure(done) == "lifted, then dropped (or not lifted 5 cm) within the hold check"
    assert pick_report.pick_failure(failed) == "no reachable grasp"
    assert pick_report.pick_failure(dict(done, hold_failed=False)) == "picked with a pad grasp"
