from ingress_ros1.evaluation.report import cost_split_table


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
