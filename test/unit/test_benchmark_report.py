from ingress_ros1.evaluation.report import cost_split_table, latency_table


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
