"""docs/ARCHITECTURE.md's interface tables are those scripts/interfaces_doc.py makes from srv/ and action/ now: a
changed field, comment or file fails this test until the script is run again."""
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "interfaces_doc.py"
spec = importlib.util.spec_from_file_location("interfaces_doc", SCRIPT)
doc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(doc)


def test_the_tables_are_up_to_date():
    out = subprocess.run([sys.executable, str(SCRIPT), "--check"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stdout + out.stderr


def test_every_interface_file_has_a_table_with_every_field():
    text = (ROOT / "docs" / "ARCHITECTURE.md").read_text()
    paths = doc.files()
    assert {p.suffix for p in paths} >= {".srv", ".action"}
    for p in paths:
        assert f"#### `ingress_ros1/{p.stem}` ({p.parent.name}/{p.name})" in text
        for part, field, tp, _ in doc.parse(p)[1]:
            assert f"| {part} | `{field}` | `{tp}` |" in text, (p.name, field)


def test_servers_are_read_from_the_nodes():
    where = doc.served()
    assert ("ingress/ground", "grounding_server") in where["Ground"]
    assert ("mico/pick_up", "mico_executor") in where["PickUp"]
    assert ("sim/reset_scene", "kinect2_sim") in where["ResetScene"]


def test_parse_reads_parts_comments_constants_and_arrays(tmp_path):
    f = tmp_path / "Try.action"
    f.write_text("# Do a thing.\n# In two lines.\nint32[] box   # pixels\nuint8 FAST=1\n---\nbool ok\n---\n"
                 "string phase  # a | b\n")
    header, rows = doc.parse(f)
    assert header == "Do a thing. In two lines."
    assert rows == [("goal", "box", "int32[]", "pixels"), ("goal", "FAST = 1", "uint8", ""),
                    ("result", "ok", "bool", ""), ("feedback", "phase", "string", "a | b")]
    assert "| feedback | `phase` | `string` | a \\| b |" in doc.table(f, {})


def test_a_changed_interface_makes_the_doc_stale():
    text = (ROOT / "docs" / "ARCHITECTURE.md").read_text()
    stale = text.replace("| request | `expression` | `string` |", "| request | `phrase` | `string` |")
    assert stale != text and doc.render(stale) == text


@pytest.mark.parametrize("bad", ["int32 a\n---\nint32 b\n---\nint32 c\n", "int32\n", "a b c d\n"])
def test_an_unreadable_file_is_an_error_naming_it(tmp_path, bad):
    f = tmp_path / "Bad.srv"
    f.write_text(bad)
    with pytest.raises(ValueError, match="Bad.srv"):
        doc.parse(f)
