"""calibrate --write-config replaces only the number of decision.ask_below, with or without a comment after it."""
from ingress_ros1.cli.calibrate import write_threshold


def test_a_line_without_comment_keeps_its_line_break(tmp_path):
    p = tmp_path / "grounding.yaml"
    p.write_text("decision:\n  ask_below: 0.8272\n  max_wrong_share: 0.02  # risk\n")
    write_threshold(p, 0.84881)
    assert p.read_text() == "decision:\n  ask_below: 0.8488\n  max_wrong_share: 0.02  # risk\n"


def test_a_comment_stays_in_its_column(tmp_path):
    p = tmp_path / "grounding.yaml"
    p.write_text("decision:\n  ask_below: 0.5       # ask under this\n  x: 1\n")
    write_threshold(p, 0.75)
    assert p.read_text() == "decision:\n  ask_below: 0.7500    # ask under this\n  x: 1\n"
